// SPDX-License-Identifier: MIT
#include "app/run_command.hpp"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "app/mpi_rank_comm.hpp"
#include "app/report_command.hpp"
#include "core/diagnostics.hpp"
#include "core/error.hpp"
#include "run/case_runner.hpp"
#include "run/chute_coupling.hpp"
#include "run/decomposed_run.hpp"
#include "scenarios/case_file.hpp"

namespace chutewear::app {
namespace {

std::atomic<bool> g_stop_requested{false};  // set by SIGINT/SIGTERM, read by the time loop

extern "C" void request_stop(int) {
  g_stop_requested.store(true);
}

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

// "[#####.....]  52%  t = 0.26/0.5 s  elapsed 00:00:12  ETA 00:00:11"
void show_progress(const RunProgress& p, bool tty) {
  const double frac = p.total_steps ? static_cast<double>(p.step) / p.total_steps : 1.0;
  const double eta = frac > 0.0 ? p.wall_seconds * (1.0 - frac) / frac : 0.0;
  const int width = 30, filled = static_cast<int>(frac * width);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(width, '.');
  std::fprintf(stderr, "%s[%s] %3.0f%%  t = %.4g/%.4g s  elapsed %s  ETA %s%s", tty ? "\r" : "",
               bar.c_str(), 100.0 * frac, p.time, p.end_time, clock_text(p.wall_seconds).c_str(),
               clock_text(eta).c_str(), tty ? "" : "\n");
  if (tty && p.step == p.total_steps) std::fputc('\n', stderr);
  std::fflush(stderr);
}

RunOptions options_of(const RunArgs& args, const Case& c) {
  RunOptions options;
  options.out_dir = args.out_dir.empty() ? "results/" + c.name : args.out_dir;
  options.threads = args.threads;
  options.stop = &g_stop_requested;
  options.resume = args.resume;
  options.checkpoint_wall_seconds = args.checkpoint_seconds;
  return options;
}

// `mpirun -np N chutewear run` with N > 1: one case decomposed over the ranks (docs/mpi.md).
// Bad input is refused alike on every rank (the checks depend on the case only), rank 0 says
// why; a failure during the run ends every rank, since the others may wait for the failed one.
int run_decomposed_command(const RunArgs& args) {
  MpiRankComm comm;
  const bool root = comm.rank() == 0;
  try {
    Case c = read_case(args.case_path);
    RunOptions options = options_of(args, c);
    const std::string& out_dir = options.out_dir;
    Diagnostics diag(root);  // every rank warns alike: rank 0 says it
    const bool tty = isatty(STDERR_FILENO) != 0;
    if (root && !args.quiet) {
      std::fprintf(stderr, "chutewear: %s, %zu particles, %d MPI ranks x %d thread(s) -> %s\n",
                   args.case_path.c_str(), c.world.particles.size(), comm.size(), args.threads,
                   out_dir.c_str());
      options.on_progress = [tty](const RunProgress& p) { show_progress(p, tty); };
    }
    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);
    const nlohmann::json summary = run_decomposed(c, options, diag, comm);
    if (root && !args.quiet)
      std::fprintf(stderr, "%s: %llu steps, %.3g s wall; %s/\n",
                   summary["status"] == "interrupted" ? "interrupted" : "done",
                   static_cast<unsigned long long>(summary["steps"].get<std::uint64_t>()),
                   summary["wall_time"]["value"].get<double>(), out_dir.c_str());
    if (g_stop_requested.load()) return 130;
    // The chute's report, as after a serial run: rank 0 alone writes it.
    if (root && c.chute && !args.no_report) return run_report_command(out_dir, "", args.quiet);
    return 0;
  } catch (const InputError& e) {
    if (root) std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error (MPI rank " << comm.rank() << "): " << e.what() << '\n';
    comm.abort(1);
  }
}

}  // namespace

int run_command(const RunArgs& args) {
  if (mpi_ranks_from_environment() > 1) return run_decomposed_command(args);
  Case c = read_case(args.case_path);
  RunOptions options = options_of(args, c);
  const std::string out_dir = options.out_dir;
  Diagnostics diag;
  const bool tty = isatty(STDERR_FILENO) != 0;
  if (!args.quiet) {
    std::fprintf(stderr, "chutewear: %s, %zu particles, %d thread(s) -> %s\n",
                 args.case_path.c_str(), c.world.particles.size(), args.threads, out_dir.c_str());
    double next_line = 0.0;  // without a terminal, print a line per 10 %
    options.on_progress = [tty, next_line](const RunProgress& p) mutable {
      const double frac = p.total_steps ? static_cast<double>(p.step) / p.total_steps : 1.0;
      if (tty || frac >= next_line) {
        show_progress(p, tty);
        next_line = frac + 0.1;
      }
    };
  }
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const nlohmann::json summary = run_case(c, options, diag);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const bool interrupted = summary["status"] == "interrupted";
  if (!args.quiet) {
    std::fprintf(stderr, "%s: %llu steps of %.3g s, %.3g s wall, %.3g particle-steps/s; %s/\n",
                 interrupted ? "interrupted" : "done",
                 static_cast<unsigned long long>(summary["steps"].get<std::uint64_t>()),
                 summary["time_step"]["value"].get<double>(),
                 summary["wall_time"]["value"].get<double>(),
                 summary["particle_steps_per_second"].get<double>(), out_dir.c_str());
  }
  if (interrupted)
    std::fprintf(stderr, "resume with: chutewear run %s --out %s --resume\n",
                 args.case_path.c_str(), out_dir.c_str());
  if (interrupted) return 130;
  if (c.chute && !args.no_report) return run_report_command(out_dir, "", args.quiet);
  return 0;
}

int check_command(const std::string& case_path, bool expanded) {
  const Case c = read_case(case_path);
  Diagnostics diag;
  const TimeStepChoice ts = choose_time_step(c, diag);
  // The chute's plate FEM, built as a run builds it: refuses a moving or curved chute and a
  // plate whose stiffness matrix is singular.
  if (c.chute) ChuteCoupling(c, ts.dt, "");
  if (expanded) {
    if (c.expanded.empty())
      std::cout << std::ifstream(case_path).rdbuf();
    else
      std::cout << c.expanded;
    return 0;
  }
  std::cout << case_path << ": valid. " << c.world.particles.size() << " particles, "
            << c.world.bodies.size() << " clumps, " << c.world.walls.size() << " planes, "
            << c.world.meshes.size() << " meshes, " << c.factories.size() << " factories, "
            << c.world.materials.size() << " materials; time step " << ts.dt << " s ("
            << ts.dt / ts.report.rayleigh << " of the Rayleigh time " << ts.report.rayleigh
            << " s), " << std::max(1LL, std::llround(c.end_time / ts.dt)) << " steps to "
            << c.end_time << " s\n";
  return 0;
}

}  // namespace chutewear::app
