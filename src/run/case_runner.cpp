// SPDX-License-Identifier: MIT
#include "run/case_runner.hpp"

#include <malloc.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "dem/overlap_check.hpp"
#include "dem/solver.hpp"
#include "io/checkpoint.hpp"
#include "io/output_folder.hpp"
#include "io/run_outputs.hpp"
#include "run/chute_answer.hpp"
#include "run/chute_coupling.hpp"
#include "run/decomposed_checkpoint.hpp"
#include "run/liner_life.hpp"
#include "run/particle_sources.hpp"
#include "run/phase_clock.hpp"
#include "run/run_summary.hpp"
#include "run/steady_wear_check.hpp"

namespace chutewear {

TimeStepChoice choose_time_step(const Case& c, Diagnostics& diag) {
  TimeStepChoice choice;
  // Particles that factories will insert count as if they existed already.
  const World probe = c.factories.empty() ? World{} : with_factory_samples(c);
  const World& world = c.factories.empty() ? c.world : probe;
  const double v = c.time_step.impact_velocity.value_or(default_impact_velocity(world));
  choice.report = estimate_time_steps(world, v);
  choice.dt = c.time_step.value ? *c.time_step.value
                                : *c.time_step.rayleigh_fraction * choice.report.rayleigh;
  const double steps_per_contact = choice.report.contact_time / choice.dt;
  if (steps_per_contact < 10.0) {
    std::ostringstream msg;
    msg << c.file << ": time step " << choice.dt << " s resolves the shortest Hertz contact ("
        << choice.report.shortest_pair << ", " << choice.report.contact_time << " s at " << v
        << " m/s) with only " << steps_per_contact
        << " steps; 10 or more are needed for accurate forces (Rayleigh time "
        << choice.report.rayleigh << " s)";
    diag.warn(msg.str());
  }
  return choice;
}

void check_resumable(const std::string& path, std::uint64_t fingerprint, double checkpoint_dt,
                     std::uint64_t particles, const Case& c, double dt) {
  if (fingerprint != c.fingerprint)
    throw InputError(path + ": written for a different version of " + c.file +
                     " or of a file it names (a material file); a changed case cannot be "
                     "resumed, run it afresh");
  const bool count_fixed = c.factories.empty() && c.outflows.empty();
  if (checkpoint_dt != dt || (count_fixed && particles != c.world.particles.size()))
    throw InputError(path + ": time step or particle count differ from " + c.file);
}

namespace {

// Particles whose sphere reaches into a mesh triangle at t = 0 (candidates with zero skin).
std::size_t particles_touching_meshes(const World& world) {
  if (world.meshes.empty() || world.particles.size() == 0) return 0;
  MeshCandidates near;
  build_mesh_candidates(world.meshes, 0.0, world.particles.x, world.particles.radius, 0.0, near);
  std::size_t n = 0;
  for (std::size_t i = 0; i + 1 < near.row_start.size(); ++i)
    n += near.row_start[i + 1] > near.row_start[i];
  return n;
}

}  // namespace

void warn_of_start_overlaps(const Case& c, Diagnostics& diag) {
  const OverlapReport overlaps = find_overlaps(c.world.particles);
  if (overlaps.pairs > 0) {
    std::ostringstream msg;
    msg << c.file << ": " << overlaps.pairs << " pairs of particles overlap at the start (deepest "
        << 100.0 * overlaps.max_relative
        << " % of the smaller radius); they will push apart at the first step";
    diag.warn(msg.str());
  }
  if (const std::size_t n = particles_touching_meshes(c.world); n > 0)
    diag.warn(c.file + ": " + std::to_string(n) +
              " particles overlap a mesh wall at the start; they will be pushed out at the "
              "first step");
}

namespace {

// Reads the checkpoint of `dir` after checking it belongs to this case.
Checkpoint load_for_resume(const std::string& dir, Case& c, double dt) {
  // A run decomposed over MPI ranks left a set: read as the serial checkpoint it amounts to.
  if (!std::filesystem::exists(checkpoint_path(dir)) && std::filesystem::exists(manifest_path(dir)))
    return set_as_serial(dir, c, dt);
  Checkpoint ck = read_checkpoint(checkpoint_path(dir));
  check_resumable(checkpoint_path(dir), ck.case_fingerprint, ck.dt, ck.particles.size(), c, dt);
  return ck;
}

}  // namespace

namespace {

// The DEM state of a run that a snapshot restores: solver, outputs and particle sources.
struct RunState {
  std::optional<RunOutputs> out;
  std::optional<Solver> solver;
  std::uint64_t frames_written = 1, rows_written = 1;
};

// Restores `ck` (a checkpoint read from disk or an interval's snapshot) into the world and the
// run state: particles, bodies, solver, sources; CSV rows written after it are dropped.
void restore(const Checkpoint& ck, Case& c, const std::string& dir, double dt, RunState& run,
             ParticleSources& sources) {
  c.world.particles = ck.particles;
  c.world.bodies = ck.bodies;
  run.solver.reset();
  run.out.reset();
  run.out.emplace(dir, c, ck);
  run.solver.emplace(c.world, SolverSettings{dt, c.skin, c.max_skin}, ck.solver,
                     ck.neighbor_positions);
  sources.restore(ck.sources);
  run.frames_written = ck.frames_written;
  run.rows_written = ck.rows_written;
}

// The run proper, once the case is checked and its output folder locked: `coupling` is the
// chute's (built and checked before anything was written), without its files opened.
nlohmann::json run_in_folder(Case& c, const RunOptions& options, Diagnostics& diag,
                             const TimeStepChoice& ts, std::optional<ChuteCoupling>& coupling,
                             PhaseClock& phases) {
  const double dt = ts.dt;
  c.world.wear.options.window_steps = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(c.wear.averaging_window / dt)));
  // The run ends within half a step of end_time.
  const std::uint64_t total_steps =
      std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(c.end_time / dt)));
  // Frames, rows and checkpoints are due when the time reaches the next multiple of their
  // interval (to half a step); the counters say how many are done, the initial state included.
  const std::uint64_t trace_every = c.outputs.trace_every_steps;
  std::uint64_t checkpoints_written = 1;
  auto due = [dt](double time, double interval, std::uint64_t written) {
    return time >= static_cast<double>(written) * interval - 0.5 * dt;
  };

  std::optional<Checkpoint> resumed;
  if (options.resume) resumed = load_for_resume(options.out_dir, c, dt);
  if (!resumed) warn_of_start_overlaps(c, diag);
  RunState run;
  ParticleSources sources(c);
  if (resumed) {
    restore(*resumed, c, options.out_dir, dt, run, sources);
    // The next checkpoint is the first one due after the resumed time.
    checkpoints_written = 1 + static_cast<std::uint64_t>(std::floor(
                                  (run.solver->time() + 0.5 * dt) / c.outputs.checkpoint_interval));
  } else {
    run.out.emplace(options.out_dir, c);
    run.solver.emplace(c.world, SolverSettings{dt, c.skin, c.max_skin});
  }
  // The coupled chute: every interval starts from a snapshot it can be rerun from.
  const bool coupled = c.chute && c.chute->mode != CouplingMode::none;
  if (coupling)
    coupling->open_outputs(resumed ? resumed->coupling : CouplingState{}, resumed.has_value());
  // A wear-evolving chute (docs/liner-life.md): epochs close at accepted interval ends.
  std::optional<LinerLife> life;
  if (c.chute && c.chute->wear_evolution)
    life.emplace(c, options.out_dir, *coupling, c.world, resumed.has_value(), true);
  std::optional<Checkpoint> snapshot;
  const std::uint64_t first_step = run.solver->step_count();
  if (!resumed) {
    run.out->write_frame(*run.solver, c.world);
    run.out->write_timeseries_row(*run.solver, c.world, sources.state());
    run.out->write_trace(*run.solver, c.world);
    if (coupled) coupling->begin_interval(*run.solver);
  }
  auto take_snapshot = [&] {
    snapshot = run.out->snapshot(*run.solver, c.world, sources.state(), run.frames_written,
                                 run.rows_written, coupling ? coupling->state() : CouplingState{});
  };
  if (coupled) {
    take_snapshot();
    coupling->start_pass(*run.solver, c.world);
  }
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last_report = start, last_checkpoint = start;
  // Writes the resumable state: an uncoupled run's current one, a coupled run's latest
  // interval start (a pass in progress is rerun after a resume).
  auto checkpoint = [&](Clock::time_point now) {
    run.out->flush();
    if (coupled) {
      coupling->flush();
      run.out->write_checkpoint(*snapshot);
    } else {
      // A chute without intervals (mode none) keeps its pressure window's start.
      run.out->write_checkpoint(*run.solver, c.world, sources.state(), run.frames_written,
                                run.rows_written, coupling ? coupling->state() : CouplingState{});
    }
    last_checkpoint = now;
  };
  if (!resumed) checkpoint(start);
  const auto wall_interval = std::chrono::duration<double>(options.checkpoint_wall_seconds);

  bool interrupted = false;
  // A chute with a steady_error stops once its wear rate is steady: checked on a fixed grid of
  // times from steady_from + kMinSteadyWindow (the same checks after a resume), at the end of
  // an accepted coupling interval or after a timeseries row.
  bool stopped_steady = false, stopped_worn_through = false;
  SteadyWearCheck steady_check(c, dt);
  auto steady_now = [&](double time) {
    if (!steady_check.due(time)) return false;
    run.out->flush();
    return fit_chute_wear_rate(c, options.out_dir).steady;
  };
  bool mid_step = false;  // stopped inside an insertion event: keep the last checkpoint
  const StopTest stop_requested = [&options] { return options.stop && options.stop->load(); };
  auto progress = [&](Clock::time_point now) {
    if (!options.on_progress) return;
    options.on_progress({run.solver->step_count() - first_step, total_steps - first_step,
                         run.solver->time(), c.end_time,
                         std::chrono::duration<double>(now - start).count()});
  };
  double particle_steps = 0.0;  // Σ particles over the steps run (the count may change)
  phases.restart();
  while (run.solver->step_count() < total_steps) {
    if (options.stop && options.stop->load()) {
      interrupted = true;
      break;
    }
    Solver& solver = *run.solver;
    RunOutputs& out = *run.out;
    if (!sources.empty() && !sources.apply(solver, c.world, diag, stop_requested)) {
      interrupted = mid_step = true;
      break;
    }
    phases.charge(phases.sources);
    particle_steps += static_cast<double>(c.world.particles.size());
    solver.step();
    phases.charge(phases.dem);
    const std::uint64_t s = solver.step_count();
    if (s % trace_every == 0) out.write_trace(solver, c.world);
    bool row_written = false;
    if (due(solver.time(), c.outputs.timeseries_interval, run.rows_written)) {
      out.write_timeseries_row(solver, c.world, sources.state());
      ++run.rows_written;
      row_written = true;
    }
    if (due(solver.time(), c.outputs.frame_interval, run.frames_written)) {
      out.write_frame(solver, c.world);
      ++run.frames_written;
    }
    phases.charge(phases.output);
    const auto now = Clock::now();
    if (coupled && coupling->pass_ends(solver, total_steps)) {
      const bool accepted = coupling->end_pass(solver, diag, solver.step_count() == total_steps);
      phases.charge(phases.fem);
      if (!accepted) {
        // Rerun the interval from its start with the relaxed displacement guess.
        restore(*snapshot, c, options.out_dir, dt, run, sources);
        coupling->next_iteration();
        snapshot->coupling = coupling->state();
        coupling->start_pass(*run.solver, c.world);
        phases.charge(phases.restore);
        continue;
      }
      const bool worn_through = life && life->after_interval(solver, c.world, diag);
      coupling->begin_interval(solver);
      take_snapshot();
      coupling->start_pass(solver, c.world);
      if (worn_through) {
        stopped_worn_through = true;
        break;
      }
      if (steady_now(solver.time())) {
        stopped_steady = true;
        break;
      }
    }
    if (c.chute && !coupled) coupling->mark_window_start(solver, 0.5 * dt);
    if (!coupled && row_written && steady_now(solver.time())) {
      stopped_steady = true;
      break;
    }
    // A coupled run checkpoints only at an interval start (its snapshot is then current).
    const bool at_snapshot = !coupled || snapshot->solver.steps == solver.step_count();
    if (at_snapshot && (due(solver.time(), c.outputs.checkpoint_interval, checkpoints_written) ||
                        now - last_checkpoint > wall_interval)) {
      checkpoints_written = 1 + static_cast<std::uint64_t>(std::floor(
                                    (solver.time() + 0.5 * dt) / c.outputs.checkpoint_interval));
      checkpoint(now);
    }
    if (now - last_report > std::chrono::milliseconds(500)) {
      progress(now);
      last_report = now;
    }
    phases.charge(phases.output);
  }
  Solver& solver = *run.solver;
  RunOutputs& out = *run.out;
  const auto end = Clock::now();
  const double wall = std::chrono::duration<double>(end - start).count();
  if (!interrupted) {
    // A last frame and row when end_time is not a multiple of their intervals.
    const double last_frame =
        static_cast<double>(run.frames_written - 1) * c.outputs.frame_interval;
    const double last_row =
        static_cast<double>(run.rows_written - 1) * c.outputs.timeseries_interval;
    if (solver.time() > last_frame + 0.5 * dt) out.write_frame(solver, c.world);
    if (solver.time() > last_row + 0.5 * dt)
      out.write_timeseries_row(solver, c.world, sources.state());
    if (c.chute && !coupled) coupling->solve_run_average(solver);
  }
  // An interrupted run stops between scheduled outputs: its checkpoint is taken here (a coupled
  // run's: the start of the interval in progress), so a resumed run writes exactly the rows and
  // frames an uninterrupted one would have.
  if (coupled && !interrupted) take_snapshot();
  if (mid_step)
    run.out->flush();
  else
    checkpoint(end);
  progress(end);

  if (c.chute) out.flush();
  const RunTally tally(interrupted, stopped_steady, stopped_worn_through, first_step, wall,
                       particle_steps, phases);
  const nlohmann::json summary =
      run_summary(c, options, ts, tally, solver, c.world, sources, coupling, life, diag);
  out.write_summary(summary);
  return summary;
}

// After a run failed (a full disk, a failed FEM solve): removes the temporary files it left and
// says in summary.json why it stopped; when even that cannot be written, the RunError says so.
void record_failure(const Case& c, const std::string& dir, const std::string& error) {
  remove_temporaries(dir);
  const nlohmann::json summary =
      failure_summary(c, error, std::filesystem::exists(checkpoint_path(dir)));
  try {
    write_file_atomically(dir + "/summary.json", summary.dump(2) + "\n");
  } catch (const std::exception& e) {
    remove_temporaries(dir);
    throw RunError(error + " (and summary.json could not record it: " + e.what() + ")");
  }
}

}  // namespace

nlohmann::json failure_summary(const Case& c, const std::string& error, bool resumable) {
  return {{"status", "failed"}, {"case_file", c.file}, {"error", error}, {"resumable", resumable}};
}

nlohmann::json run_case(Case& c, const RunOptions& options, Diagnostics& diag) {
  omp_set_num_threads(options.threads);
  // Each rebuild allocates the new lists and their contact state and frees the old ones.
  // glibc serves blocks above 128 kB by mmap and unmaps them when freed, so every rebuild
  // faulted the new ones in page by page, mostly on the first thread (page faults were 8.7 % of
  // the default chute's samples on 2 threads): freed blocks stay in the heap instead, as in a
  // decomposed run (docs/performance.md, "The second core on flowing cases").
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
  // Everything that can refuse the case runs before the output folder is touched.
  const TimeStepChoice ts = choose_time_step(c, diag);
  std::optional<ChuteCoupling> coupling;
  PhaseClock phases;
  if (c.chute) coupling.emplace(c, ts.dt, options.out_dir);
  phases.charge(phases.fem_setup);
  const OutputFolderLock lock(options.out_dir);
  try {
    return run_in_folder(c, options, diag, ts, coupling, phases);
  } catch (const InputError&) {
    throw;  // a checkpoint that does not fit the case: the folder stays as it was
  } catch (const std::exception& e) {
    record_failure(c, options.out_dir, e.what());
    throw;
  }
}

}  // namespace chutewear
