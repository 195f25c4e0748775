// SPDX-License-Identifier: MIT
#include "app/sweep_command.hpp"

#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <thread>

#include "app/child_process.hpp"
#include "app/mpi_work_queue.hpp"
#include "dem/parallel.hpp"
#include "study/study_spec.hpp"
#include "study/study_table.hpp"

namespace chutewear::app {
namespace {

std::atomic<bool> g_stop{false};  // set by SIGINT/SIGTERM

extern "C" void on_stop_signal(int) {
  g_stop.store(true);
}

// Handlers without SA_RESTART, so a blocking waitpid returns and the loop sees the flag.
void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// One case's `chutewear run` command line.
std::vector<std::string> run_arguments(const std::string& exe, const std::string& study_dir,
                                       const StudyCase& c, int threads, bool resume) {
  std::vector<std::string> args{exe,
                                "run",
                                study_case_file(study_dir, c),
                                "--out",
                                study_case_results(study_dir, c),
                                "--quiet",
                                "--threads",
                                std::to_string(threads),
                                "--no-report"};
  if (resume) args.push_back("--resume");
  return args;
}

// Runs the cases handed out by `next` with at most `slots` children at a time. Returns how
// many failed; sets `interrupted` when a stop signal came.
struct Progress {
  std::size_t done = 0, total = 0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
};

std::size_t run_cases(const Study& study, const std::string& dir, int threads, int slots,
                      const std::function<std::optional<std::size_t>()>& next, Progress& progress,
                      bool quiet, const std::string& who, bool& interrupted) {
  const std::string exe = own_executable();
  std::map<pid_t, std::size_t> running;
  std::map<pid_t, std::chrono::steady_clock::time_point> started;
  std::size_t failed = 0;
  bool exhausted = false;
  for (;;) {
    while (!g_stop.load() && !exhausted && static_cast<int>(running.size()) < slots) {
      const std::optional<std::size_t> i = next();
      if (!i) {
        exhausted = true;
        break;
      }
      const StudyCase& c = study.cases[*i];
      const CaseStatus status = case_status(dir, c);
      if (status == CaseStatus::completed) continue;
      clear_failed(dir, c);
      const pid_t pid =
          start_child(run_arguments(exe, dir, c, threads, status == CaseStatus::resumable),
                      dir + "/" + c.name + "/run.log");
      running[pid] = *i;
      started[pid] = std::chrono::steady_clock::now();
    }
    if (running.empty()) break;
    if (g_stop.load())
      for (const auto& [pid, i] : running) kill(pid, SIGINT);  // they checkpoint and stop
    const auto [pid, code] = wait_child(-1);
    if (pid <= 0) continue;  // a signal: look at the flag again
    const StudyCase& c = study.cases[running.at(pid)];
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started[pid]).count();
    running.erase(pid);
    started.erase(pid);
    if (code == 130) {
      interrupted = true;
      continue;
    }
    if (code != 0) {
      ++failed;
      mark_failed(dir, c, "chutewear run exited with " + std::to_string(code) + "; see run.log");
    }
    ++progress.done;
    if (!quiet) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - progress.start).count();
      std::fprintf(stderr, "%s[%zu/%zu] %s %s in %.0f s (elapsed %.0f s)\n", who.c_str(),
                   progress.done, progress.total, c.name.c_str(),
                   code == 0 ? "completed" : "FAILED", seconds, elapsed);
    }
  }
  if (g_stop.load()) interrupted = true;
  return failed;
}

}  // namespace

int run_sweep_command(const SweepArgs& args) {
  const Study study = read_study(args.study_path);
  const std::string dir = args.out_dir.empty() ? "results/" + study.name : args.out_dir;
  const int threads =
      args.threads_per_case > 0 ? args.threads_per_case : study.run.threads_per_case;
  const int cores = available_cores();
  int slots = args.parallel_cases > 0 ? args.parallel_cases : study.run.parallel_cases;
  if (slots == 0) slots = std::max(1, cores / threads);
  validate_cases(study, dir);
  install_stop_handlers();

  bool interrupted = false;
  std::size_t failed = 0;
  Progress progress;
  if (launched_by_mpi()) {
    MpiWorkQueue queue(study.cases.size());
    if (queue.rank() == 0) {
      write_case_files(study, dir);
      write_study_tables(study, dir);
    }
    queue.barrier();
    progress.total = study.cases.size();
    const std::string who = "rank " + std::to_string(queue.rank()) + ": ";
    failed = run_cases(
        study, dir, threads, 1, [&queue] { return queue.next(); }, progress, args.quiet, who,
        interrupted);
    queue.barrier();
    if (queue.rank() == 0) write_study_tables(study, dir);
    if (queue.rank() != 0) return interrupted ? 130 : failed > 0 ? 1 : 0;
  } else {
    write_case_files(study, dir);
    write_study_tables(study, dir);
    std::size_t todo = 0;
    for (const StudyCase& c : study.cases) todo += case_status(dir, c) != CaseStatus::completed;
    progress.total = todo;
    if (!args.quiet)
      std::fprintf(stderr,
                   "chutewear sweep: %s, %zu cases (%zu to run), %d at a time x %d "
                   "thread(s) -> %s\n",
                   args.study_path.c_str(), study.cases.size(), todo, slots, threads, dir.c_str());
    std::size_t index = 0;
    failed = run_cases(
        study, dir, threads, slots,
        [&]() -> std::optional<std::size_t> {
          if (index >= study.cases.size()) return std::nullopt;
          return index++;
        },
        progress, args.quiet, "", interrupted);
    write_study_tables(study, dir);
  }
  if (!args.quiet)
    std::fprintf(stderr, "%s: %s/study.csv%s\n", interrupted ? "interrupted" : "done", dir.c_str(),
                 interrupted ? "; run the same command again to continue" : "");
  if (interrupted) return 130;
  return failed > 0 ? 1 : 0;
}

}  // namespace chutewear::app
