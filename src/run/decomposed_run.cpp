// SPDX-License-Identifier: MIT
#include "run/decomposed_run.hpp"

#include <malloc.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "dem/domain.hpp"
#include "dem/insertion_region.hpp"
#include "dem/size_distribution.hpp"
#include "dem/solver.hpp"
#include "io/output_folder.hpp"
#include "io/run_outputs.hpp"
#include "run/case_runner.hpp"
#include "run/chute_answer.hpp"
#include "run/chute_coupling.hpp"
#include "run/decomposed_checkpoint.hpp"
#include "run/liner_life.hpp"
#include "run/particle_sources.hpp"
#include "run/phase_clock.hpp"
#include "run/run_summary.hpp"
#include "run/steady_wear_check.hpp"

namespace chutewear {
namespace {

// The extent the grid cuts: the box of the spheres' centres at the start and of the factories'
// regions.
void centre_box(const Case& c, Vec3& lo, Vec3& hi) {
  constexpr double big = std::numeric_limits<double>::max();
  lo = {big, big, big};
  hi = -lo;
  const auto take = [&](const Vec3& x) {
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], x[d]);
      hi[d] = std::max(hi[d], x[d]);
    }
  };
  for (const Vec3& x : c.world.particles.x) take(x);
  for (const FactorySpec& f : c.factories) {
    const Box b = region_bounds(f.region);
    take(b.min);
    take(b.max);
  }
}

// Every partner of an owned sphere in the neighbour list is local: the halo holds the largest
// diameter (of the spheres at the start and of those the factories insert) plus the largest
// skin, plus the farthest a clump's sub-sphere lies from its first one (whose box owns it).
double halo_of(const Case& c) {
  double r_max = 0.0, reach = 0.0;
  for (const double r : c.world.particles.radius) r_max = std::max(r_max, r);
  for (const FactorySpec& f : c.factories)
    r_max = std::max(r_max, SizeSampler(f.sizes, f.density, f.name).max_radius());
  for (const ClumpTemplate& t : c.world.clump_templates)
    for (const SubSphere& s : t.spheres)
      reach = std::max(reach, norm(s.centre - t.spheres.front().centre));
  return 2.0 * r_max + std::max(c.skin, c.max_skin) + reach;
}

DomainGrid grid_of(const Case& c, const int dims[3]) {
  Vec3 lo, hi;
  centre_box(c, lo, hi);
  return make_domain_grid(lo, hi, {dims[0], dims[1], dims[2]});
}

// How evenly the ranks shared the work: each rank's owned sphere-steps, and the largest over
// the mean (1 is perfect balance; the run goes at the pace of the most loaded rank).
nlohmann::json load_summary(const std::vector<std::uint64_t>& owned_sphere_steps) {
  double total = 0.0, largest = 0.0;
  for (const std::uint64_t s : owned_sphere_steps) {
    total += static_cast<double>(s);
    largest = std::max(largest, static_cast<double>(s));
  }
  const double mean = total / static_cast<double>(owned_sphere_steps.size());
  return {{"owned_sphere_steps", owned_sphere_steps},
          {"imbalance", mean > 0.0 ? nlohmann::json(largest / mean) : nlohmann::json(nullptr)}};
}

// The spheres a run will hold at most, when the case says: those at the start and the
// factories' counts; none when a factory inserts by mass rate alone.
std::optional<std::size_t> spheres_to_hold(const Case& c) {
  std::size_t n = c.world.particles.size();
  for (const FactorySpec& f : c.factories) {
    if (!f.count || f.mass_rate) return std::nullopt;
    n += *f.count;
  }
  return n;
}

// After a failure on this rank (a full disk, a failed FEM solve), before it ends every rank:
// says in summary.json why the run stopped, as a serial run does (failure_summary), with the
// rank that failed. Several ranks may fail at once: each writes a file of its own and renames
// it over summary.json (atomic), so that the one renamed last stands whole. The other ranks'
// writes in progress leave temporaries, which the next run in the folder removes.
void record_failure(const Case& c, const std::string& dir, const std::string& error, int rank) {
  remove_temporaries(dir);
  nlohmann::json summary = failure_summary(c, error, std::filesystem::exists(manifest_path(dir)));
  summary["mpi_rank"] = rank;
  const std::string mine = dir + "/summary.json.rank" + std::to_string(rank);
  try {
    write_file_atomically(mine, summary.dump(2) + "\n");
    std::filesystem::rename(mine, dir + "/summary.json");
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(mine, ec);
    remove_temporaries(dir);
    throw RunError(error + " (and summary.json could not record it: " + e.what() + ")");
  }
}

}  // namespace

void check_decomposable(const Case& c, int ranks, const int dims[3]) {
  const std::optional<std::size_t> n = spheres_to_hold(c);
  if (n && *n < kMinSpheresPerRank * static_cast<std::size_t>(ranks)) {
    std::ostringstream msg;
    msg << c.file << ": particles: " << *n << " spheres over " << ranks << " MPI ranks is fewer "
        << "than " << kMinSpheresPerRank << " per rank; use at most "
        << std::max<std::size_t>(1, *n / kMinSpheresPerRank) << " rank(s)";
    throw InputError(msg.str());
  }
  Vec3 lo, hi;
  centre_box(c, lo, hi);
  const DomainGrid grid = grid_of(c, dims);
  const double halo = halo_of(c);
  static const char* const axis_name[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d)
    if (const double width = (hi[d] - lo[d]) / grid.n[d]; grid.n[d] > 1 && width < halo) {
      std::ostringstream msg;
      msg << c.file << ": particles: the spheres span " << hi[d] - lo[d] << " m along "
          << axis_name[d] << ", cut into " << grid.n[d] << " boxes of " << width << " m for "
          << ranks << " MPI ranks: narrower than the halo of " << halo
          << " m (largest diameter + skin + clump reach); use fewer ranks";
      throw InputError(msg.str());
    }
}

namespace {

// The run once rank 0 holds the output folder (run_decomposed).
nlohmann::json run_in_folder(Case& c, const RunOptions& options, Diagnostics& diag, RankComm& comm,
                             const TimeStepChoice& ts, std::optional<ChuteCoupling>& coupling,
                             PhaseClock& phases, const int dims[3]) {
  const double dt = ts.dt;
  const bool coupled = c.chute && c.chute->mode != CouplingMode::none;
  const std::uint64_t total_steps =
      std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(c.end_time / dt)));
  const bool root = comm.rank() == 0;
  // Rank 0 alone reads the manifest: every rank resumes the set it names.
  std::optional<DecomposedResume> resumed;
  if (options.resume) resumed = load_decomposed_checkpoint(comm, options.out_dir, c, dt);
  if (root) remove_temporaries(options.out_dir);  // of writes a killed run left
  if (root && !resumed) warn_of_start_overlaps(c, diag);

  // Every rank read the whole case: the grid comes from it alike. A fresh run's ranks each keep
  // their box's part of it (owned and ghosts) and the solver's first rebuild moves the spheres
  // the load balance moves; a resumed run's ranks take theirs from the checkpoint, on the cuts
  // it was written with when the rank count is the same (on another grid any cuts give the same
  // results: its first rebuild moves them).
  const std::uint64_t particles = c.world.particles.size();
  const bool same_ranks =
      resumed && resumed->manifest.ranks == static_cast<std::uint32_t>(comm.size());
  // A coupled run's restore makes the domain and the solver anew in place: the references to them
  // stay valid (C++20 [basic.life]/8).
  std::optional<Domain> domain_storage;
  domain_storage.emplace(comm, same_ranks ? resumed->manifest.grid : grid_of(c, dims), halo_of(c),
                         SolverSettings{}.sort_every, resumed ? 0 : particles,
                         resumed ? resumed->manifest.particles : particles);
  Domain& domain = *domain_storage;
  if (!resumed) domain.keep_own_part(c.world.particles, c.world.bodies);
  World gathered;  // on rank 0: every sphere in the serial order, for the outputs
  std::optional<RunOutputs> out;
  // Rank 0's gathered world: the case's but its spheres, which come at each output (gather) and
  // go after it (release), so that they are not held through the rebuilds between outputs.
  const auto release = [&] {
    Particles none;
    none.next_id = gathered.particles.next_id;
    gathered.particles = std::move(none);
    Bodies no_bodies;
    no_bodies.next_id = gathered.bodies.next_id;
    gathered.bodies = std::move(no_bodies);
  };
  if (root) {
    Particles mine = std::move(c.world.particles);
    Bodies my_bodies = std::move(c.world.bodies);
    gathered = c.world;
    c.world.particles = std::move(mine);
    c.world.bodies = std::move(my_bodies);
    release();
    if (resumed)
      out.emplace(options.out_dir, c, resumed->manifest.shared);
    else
      out.emplace(options.out_dir, c);
  }
  if (resumed) {
    const std::uint64_t next_id = c.world.particles.next_id;  // factories number on alike
    const std::uint64_t next_body_id = c.world.bodies.next_id;
    c.world.particles = Particles{};
    c.world.particles.next_id = next_id;
    c.world.bodies = Bodies{};
    c.world.bodies.next_id = next_body_id;
  }
  // The decomposition sorts by the global order at the serial run's rebuilds, not the solver.
  SolverSettings settings{dt, c.skin, c.max_skin};
  settings.sort_every = 0;
  std::optional<Solver> solver_storage;
  ParticleSources sources(c);
  std::uint64_t frames_written = 1, rows_written = 1, sequence = 0;
  // Takes up a set (read from the folder, or a coupling interval's start held in memory): this
  // rank's spheres, the state all ranks share and, on rank 0, the outputs continued from it.
  // `load`: this rank's owned sphere-steps so far.
  const auto take_up = [&](const DecomposedResume& set, std::uint64_t load) {
    const Checkpoint& shared = set.manifest.shared;
    c.world.particles.next_id = shared.particles.next_id;
    c.world.bodies.next_id = shared.bodies.next_id;
    RankResume mine = resume_rank(c.world, domain, shared.solver, set.records);
    domain.resume_load(load, shared.solver.steps);
    solver_storage.emplace(c.world, settings, std::move(mine.state), mine.neighbor_positions,
                           &domain);
    sources.restore(shared.sources);
    frames_written = shared.frames_written;
    rows_written = shared.rows_written;
  };
  if (resumed) {
    // The load so far, unless it was shared among other ranks.
    take_up(*resumed,
            same_ranks ? resumed->manifest.owned_sphere_steps[static_cast<std::size_t>(comm.rank())]
                       : 0);
    sequence = resumed->manifest.sequence;
  } else {
    solver_storage.emplace(c.world, settings, &domain);
    // The initial forces of the ghosts are their owners' (the owner has all their partners).
    domain.exchange_ghosts(c.world.particles, c.world.bodies);
  }
  if (coupling) {
    const CouplingState state = resumed ? resumed->manifest.shared.coupling : CouplingState{};
    if (root)
      coupling->open_outputs(state, resumed.has_value());
    else
      coupling->continue_from(state);
  }
  // A wear-evolving chute (docs/liner-life.md): every rank wears its chute mesh and thins its
  // FEM liner alike, from the same reduced per-triangle wear; rank 0 writes the files.
  std::optional<LinerLife> life;
  if (c.chute && c.chute->wear_evolution)
    life.emplace(c, options.out_dir, *coupling, c.world, resumed.has_value(), root);
  resumed.reset();
  Solver& solver = *solver_storage;
  const std::uint64_t first_step = solver.step_count();
  // Every output goes through here: the spheres to rank 0, and the contact counts.
  const auto gather = [&]() -> const World& {
    solver.count_owned_contacts();
    domain.gather_particles(c.world.particles, c.world.bodies, gathered.particles, gathered.bodies);
    if (root && coupled) gathered.meshes = c.world.meshes;  // the chute as it is deformed now
    return gathered;
  };
  // The traced spheres from their owners to rank 0's trace.csv (collective).
  std::vector<ParticleId> traced = c.outputs.trace_ids;
  std::sort(traced.begin(), traced.end());
  const auto trace = [&] {
    if (traced.empty()) return;
    const Particles& p = c.world.particles;
    const std::vector<SphereState> spheres = domain.all_owned(
        p, c.world.bodies,
        [&](std::size_t i) { return std::binary_search(traced.begin(), traced.end(), p.id[i]); });
    if (!root) return;
    gathered.particles = Particles{};
    // As free spheres: a row holds the sphere's own state only.
    for (const SphereState& sphere : spheres) append_sphere(gathered.particles, sphere, kFreeBody);
    out->write_trace(solver, gathered);
  };
  const auto due = [dt](double time, double interval, std::uint64_t written) {
    return time >= static_cast<double>(written) * interval - 0.5 * dt;
  };
  // The next checkpoint is the first one due after the start (the resumed time).
  std::uint64_t checkpoints_written =
      1 + static_cast<std::uint64_t>(
              std::floor((solver.time() + 0.5 * dt) / c.outputs.checkpoint_interval));
  const PvdSeries::Frames no_frames;
  const CouplingState no_coupling;
  const auto state_now = [&]() -> DecomposedRunState {
    return {c.world.particles,
            c.world.bodies,
            sources.state(),
            frames_written,
            rows_written,
            root ? out->frames() : no_frames,
            domain,
            coupling ? coupling->state() : no_coupling};
  };
  // A coupled run goes back to its interval's start when a pass is rejected, and checkpoints
  // that start (a pass in progress is rerun after a resume), as the serial run does.
  std::optional<DecomposedSnapshot> snapshot;
  const auto take_snapshot = [&] {
    snapshot = take_decomposed_snapshot(comm, c, solver, state_now());
  };
  const auto checkpoint = [&] {
    if (root) out->flush();
    if (coupling) coupling->flush();
    if (coupled)
      write_decomposed_snapshot(comm, options.out_dir, *snapshot, ++sequence);
    else
      write_decomposed_checkpoint(comm, options.out_dir, c, solver, state_now(), ++sequence);
  };
  // Back to the start of the interval, on the grid it had then, the load done since kept.
  const auto restore = [&] {
    const std::uint64_t load =
        domain.owned_sphere_steps(solver.step_count())[static_cast<std::size_t>(comm.rank())];
    const DecomposedResume set = snapshot_as_resume(comm, *snapshot);
    solver_storage.reset();
    domain_storage.emplace(comm, set.manifest.grid, halo_of(c), SolverSettings{}.sort_every, 0,
                           set.manifest.particles);
    take_up(set, load);
    if (root) {
      out.reset();
      out.emplace(options.out_dir, c, set.manifest.shared);
    }
  };
  if (!options.resume) {
    const World& w = gather();
    if (root) {
      out->write_frame(solver, w);
      out->write_timeseries_row(solver, w, sources.state());
    }
    release();
    trace();
    if (coupled) coupling->begin_interval(solver);
  }
  if (coupled) {
    take_snapshot();
    coupling->start_pass(solver, c.world);
  }
  if (!options.resume) checkpoint();
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last_report = start, last_checkpoint = start;
  const auto wall_interval = std::chrono::duration<double>(options.checkpoint_wall_seconds);
  bool interrupted = false, stopped_steady = false, stopped_worn_through = false;
  // A chute with a steady_error stops once its wear rate is steady: rank 0 fits it from the
  // timeseries it wrote and every rank takes its word, at the same checks.
  SteadyWearCheck steady_check(c, dt);
  const auto steady_now = [&](double time) {
    if (!steady_check.due(time)) return false;
    bool steady = false;
    if (root) {
      out->flush();
      steady = fit_chute_wear_rate(c, options.out_dir).steady;
    }
    return comm.any(steady);
  };
  double particle_steps = 0.0;  // Σ particles over the steps run (the count may change)
  // A stop asked on some rank, and rank 0's wall clock asking for a checkpoint: summed over the
  // ranks in each step's own reduction (Solver::step), the stop acted on before the next step;
  // once here before the first.
  const auto local_flags = [&]() -> std::array<std::uint64_t, 2> {
    return {options.stop && options.stop->load() ? 1u : 0u,
            root && Clock::now() - last_checkpoint > wall_interval ? 1u : 0u};
  };
  std::array<std::uint64_t, 2> flags = local_flags();
  comm.sum(flags);
  phases.restart();
  while (solver.step_count() < total_steps) {
    if (flags[0] > 0) {
      interrupted = true;
      break;
    }
    flags = local_flags();
    if (!sources.empty()) sources.apply(solver, c.world, diag, {}, &domain);
    phases.charge(phases.sources);
    particle_steps += static_cast<double>(domain.global_particles());
    solver.step(flags);
    domain.exchange_ghosts(c.world.particles, c.world.bodies);
    phases.charge(phases.dem);
    if (solver.step_count() % c.outputs.trace_every_steps == 0) trace();
    bool row_written = false;
    if (due(solver.time(), c.outputs.timeseries_interval, rows_written)) {
      const World& w = gather();
      if (root) out->write_timeseries_row(solver, w, sources.state());
      ++rows_written;
      row_written = true;
    }
    if (due(solver.time(), c.outputs.frame_interval, frames_written)) {
      const World& w = gather();
      if (root) out->write_frame(solver, w);
      ++frames_written;
    }
    if (!gathered.particles.x.empty()) release();
    phases.charge(phases.output);
    const auto now = Clock::now();
    if (coupled && coupling->pass_ends(solver, total_steps)) {
      // Every rank solves the FEM under the same reduced loads: they accept or rerun alike.
      const bool accepted = coupling->end_pass(solver, diag, solver.step_count() == total_steps);
      phases.charge(phases.fem);
      if (!accepted) {
        restore();
        coupling->next_iteration();
        snapshot->manifest.shared.coupling = coupling->state();
        coupling->start_pass(solver, c.world);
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
    const bool at_snapshot =
        !coupled || snapshot->manifest.shared.solver.steps == solver.step_count();
    if (at_snapshot &&
        (due(solver.time(), c.outputs.checkpoint_interval, checkpoints_written) || flags[1] > 0)) {
      checkpoints_written = 1 + static_cast<std::uint64_t>(std::floor(
                                    (solver.time() + 0.5 * dt) / c.outputs.checkpoint_interval));
      checkpoint();
      last_checkpoint = now;
    }
    if (root && options.on_progress && now - last_report > std::chrono::milliseconds(500)) {
      options.on_progress({solver.step_count(), total_steps, solver.time(), c.end_time,
                           std::chrono::duration<double>(now - start).count()});
      last_report = now;
    }
    phases.charge(phases.output);
  }
  // The loop's wall time, as the serial run's: the last outputs and checkpoint come after.
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  if (!interrupted) {
    // A last frame and row when end_time is not a multiple of their intervals.
    const double last_frame = static_cast<double>(frames_written - 1) * c.outputs.frame_interval;
    const double last_row = static_cast<double>(rows_written - 1) * c.outputs.timeseries_interval;
    const bool frame = solver.time() > last_frame + 0.5 * dt;
    const bool row = solver.time() > last_row + 0.5 * dt;
    if (frame || row) {
      const World& w = gather();
      if (root && frame) out->write_frame(solver, w);
      if (root && row) out->write_timeseries_row(solver, w, sources.state());
    }
    if (root && c.chute && !coupled) coupling->solve_run_average(solver);
  }
  // An interrupted run stops between scheduled outputs: its checkpoint is taken here (a coupled
  // run's: the start of the interval in progress), so a resumed run writes exactly the rows and
  // frames an uninterrupted one would have.
  if (coupled && !interrupted) take_snapshot();
  checkpoint();
  const World& w = gather();
  const std::vector<std::uint64_t> owned_sphere_steps =
      domain.owned_sphere_steps(solver.step_count());
  if (!root) return {};
  out->flush();
  if (options.on_progress)
    options.on_progress({solver.step_count(), total_steps, solver.time(), c.end_time, wall});
  const RunTally tally(interrupted, stopped_steady, stopped_worn_through, first_step, wall,
                       particle_steps, phases);
  nlohmann::json summary =
      run_summary(c, options, ts, tally, solver, w, sources, coupling, life, diag);
  // What only a decomposed run has (docs/mpi.md, "The summary").
  summary["mpi_ranks"] = comm.size();
  summary["mpi_grid"] = {domain.grid().n[0], domain.grid().n[1], domain.grid().n[2]};
  summary["mpi_load"] = load_summary(owned_sphere_steps);
  summary["checkpoint"] = {
      {"manifest", "checkpoint_mpi.bin"}, {"sequence", sequence}, {"rank_files", comm.size()}};
  out->write_summary(summary);
  return summary;
}

}  // namespace

nlohmann::json run_decomposed(Case& c, const RunOptions& options, Diagnostics& diag,
                              RankComm& comm) {
  omp_set_num_threads(options.threads);
  // Each rebuild builds, sends and parses every owned sphere's record (tens of MB per rank at
  // 10⁵ spheres). glibc serves blocks that large by mmap and unmaps them when freed, so every
  // rebuild faulted all those pages in anew: keeping them in the heap made a 2-rank rebuild of
  // the 200k settle ~4× faster (docs/performance.md, "The idle machine after this round").
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
  int dims[3];
  comm.grid_shape(dims);
  check_decomposable(c, comm.size(), dims);
  const TimeStepChoice ts = choose_time_step(c, diag);
  const double dt = ts.dt;
  // The chute FEM on every rank (docs/mpi.md, "The coupled chute"): built and checked before
  // anything is written, as in a serial run; every rank refuses a bad chute alike.
  std::optional<ChuteCoupling> coupling;
  PhaseClock phases;  // rank 0's is the summary's (docs/mpi.md)
  if (c.chute) coupling.emplace(c, dt, options.out_dir);
  phases.charge(phases.fem_setup);
  c.world.wear.options.window_steps = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(c.wear.averaging_window / dt)));
  const bool root = comm.rank() == 0;
  // Rank 0 alone holds the folder; when it cannot, every rank stops.
  std::optional<OutputFolderLock> lock;
  std::string lock_error;
  if (root) try {
      lock.emplace(options.out_dir);
    } catch (const std::exception& e) {
      lock_error = e.what();
    }
  if (comm.any(!lock_error.empty()))
    throw InputError(root ? lock_error : std::string("the output folder was refused on rank 0"));

  try {
    return run_in_folder(c, options, diag, comm, ts, coupling, phases, dims);
  } catch (const InputError&) {
    throw;  // a checkpoint that does not fit the case: the folder stays as it was
  } catch (const std::exception& e) {
    record_failure(c, options.out_dir, e.what(), comm.rank());
    throw;
  }
}

}  // namespace chutewear
