// SPDX-License-Identifier: MIT
#include "run/decomposed_checkpoint.hpp"

#include <algorithm>
#include <filesystem>
#include <utility>

#include "core/error.hpp"
#include "dem/solo_comm.hpp"
#include "io/run_outputs.hpp"
#include "run/case_runner.hpp"

namespace chutewear {
namespace {

// The part of the solver state that every rank holds alike (no per-sphere arrays).
SolverState shared_state(const SolverState& s) {
  SolverState out;
  out.time = s.time;
  out.steps = s.steps;
  out.rebuilds = s.rebuilds;
  out.skin = s.skin;
  out.mesh_skin = s.mesh_skin;
  out.counts = s.counts;
  out.mesh_build_time = s.mesh_build_time;
  out.mesh_fields = s.mesh_fields;
  return out;
}

// Rank 0's part of a resume: the manifest's bytes, checked against the case.
std::string read_manifest(const std::string& dir, const Case& c, double dt) {
  const std::string path = manifest_path(dir);
  std::string bytes = read_checkpoint_bytes(path);
  const CheckpointManifest m = parse_checkpoint_manifest(bytes, path);
  check_resumable(path, m.shared.case_fingerprint, m.shared.dt, m.particles, c, dt);
  return bytes;
}

// Rank r's file of the set `m` names, checked to belong to it.
RankCheckpoint read_rank_file(const std::string& dir, const CheckpointManifest& m, int r) {
  const std::string path = rank_checkpoint_path(dir, m.sequence, r);
  const std::string set = "checkpoint " + std::to_string(m.sequence) + " of " +
                          std::to_string(m.ranks) + " MPI ranks that " + manifest_path(dir) +
                          " names";
  if (!std::filesystem::exists(path))
    throw InputError(path + ": missing: rank " + std::to_string(r) + "'s file of " + set +
                     "; it cannot be resumed, run the case afresh");
  RankCheckpoint f = read_rank_checkpoint(path);
  if (f.case_fingerprint != m.shared.case_fingerprint || f.ranks != m.ranks ||
      f.rank != static_cast<std::uint32_t>(r) || f.sequence != m.sequence)
    throw InputError(path + ": rank " + std::to_string(f.rank) + "'s file of checkpoint " +
                     std::to_string(f.sequence) + " of " + std::to_string(f.ranks) +
                     " MPI ranks, not of " + set + "; it cannot be resumed, run the case afresh");
  return f;
}

// Throws InputError on every rank when some rank has an `error`, rank 0's message the first
// rank's (collective).
void refuse_if_any(RankComm& comm, const std::string& error) {
  std::vector<char> mine(error.begin(), error.end());
  mine.push_back('\0');
  const std::vector<char> all = comm.gather(mine);
  if (!comm.any(!error.empty())) return;
  std::string first;
  for (auto at = all.begin(); at != all.end() && first.empty(); ++at) {
    const auto end = std::find(at, all.end(), '\0');
    first.assign(at, end);
    at = end;
  }
  throw InputError(comm.rank() == 0 ? first : "the checkpoint was refused (see rank 0)");
}

// The snapshot of the run now, with this rank's records or, for a checkpoint that writes them
// block by block, without.
DecomposedSnapshot snapshot_of(RankComm& comm, const Case& c, Solver& solver,
                               const DecomposedRunState& run, bool with_records) {
  solver.count_owned_contacts();
  Domain& domain = run.domain;
  DecomposedSnapshot out;
  out.mine = RankCheckpoint{
      c.fingerprint,
      static_cast<std::uint32_t>(comm.size()),
      static_cast<std::uint32_t>(comm.rank()),
      0,
      static_cast<std::uint64_t>(std::count(domain.owned.begin(), domain.owned.end(), 1)),
      with_records ? solver.owned_records() : std::vector<char>{}};
  Particles ids;
  ids.next_id = run.local.next_id;
  Bodies body_ids;
  body_ids.next_id = run.local_bodies.next_id;
  out.manifest = CheckpointManifest{static_cast<std::uint32_t>(comm.size()),
                                    0,
                                    domain.global_particles(),
                                    domain.grid(),
                                    domain.owned_sphere_steps(solver.step_count()),
                                    Checkpoint{c.fingerprint,
                                               solver.settings().dt,
                                               std::move(ids),
                                               std::move(body_ids),
                                               shared_state(solver.state()),
                                               {},
                                               run.sources,
                                               run.frames_written,
                                               run.rows_written,
                                               run.pvd_frames,
                                               run.coupling}};
  return out;
}

// write_decomposed_snapshot, this rank's records from `blocks` when given.
void write_set(RankComm& comm, const std::string& dir, DecomposedSnapshot& snapshot,
               std::uint64_t sequence, const RecordBlocks* blocks) {
  snapshot.mine.sequence = snapshot.manifest.sequence = sequence;
  const std::string path = rank_checkpoint_path(dir, sequence, comm.rank());
  if (blocks)
    write_rank_checkpoint(path, snapshot.mine, *blocks);
  else
    write_rank_checkpoint(path, snapshot.mine);
  // Every rank's file is complete once all of them reach this reduction.
  comm.any(false);
  if (comm.rank() == 0) {
    write_checkpoint_manifest(manifest_path(dir), snapshot.manifest);
    // A serial checkpoint that this run resumed from is older: a later resume takes the set.
    std::error_code ec;
    std::filesystem::remove(checkpoint_path(dir), ec);
  }
  // No rank writes the next set (into the other slot) before the manifest names this one.
  comm.any(false);
}

}  // namespace

DecomposedSnapshot take_decomposed_snapshot(RankComm& comm, const Case& c, Solver& solver,
                                            const DecomposedRunState& run) {
  return snapshot_of(comm, c, solver, run, true);
}

void write_decomposed_snapshot(RankComm& comm, const std::string& dir, DecomposedSnapshot& snapshot,
                               std::uint64_t sequence) {
  write_set(comm, dir, snapshot, sequence, nullptr);
}

void write_decomposed_checkpoint(RankComm& comm, const std::string& dir, const Case& c,
                                 Solver& solver, const DecomposedRunState& run,
                                 std::uint64_t sequence) {
  DecomposedSnapshot now = snapshot_of(comm, c, solver, run, false);
  // The records made twice, block by block (once to count their bytes, which the file puts
  // first): a rank never holds them all, about 1 kB a sphere (docs/mpi.md, "Memory").
  constexpr std::size_t kBlock = 4096;
  const std::size_t n = run.local.size();
  std::vector<char> block;
  RecordBlocks blocks;
  for (std::size_t first = 0; first < n; first += kBlock) {
    block.clear();
    solver.owned_records(first, std::min(n, first + kBlock), block);
    blocks.bytes += block.size();
  }
  std::size_t next = 0;
  blocks.next = [&](std::span<const char>& out) {
    if (next >= n) return false;
    block.clear();
    solver.owned_records(next, std::min(n, next + kBlock), block);
    next += kBlock;
    out = block;
    return true;
  };
  write_set(comm, dir, now, sequence, &blocks);
}

DecomposedResume snapshot_as_resume(RankComm& comm, const DecomposedSnapshot& snapshot) {
  DecomposedResume out;
  out.manifest = snapshot.manifest;
  out.records.push_back(comm.all_gather(snapshot.mine.records));
  return out;
}

DecomposedResume serial_as_set(const Checkpoint& ck, const Case& c) {
  World world = c.world;
  world.particles = ck.particles;
  world.bodies = ck.bodies;
  const std::size_t n = ck.particles.size();
  // One box holding every sphere, keys 0, 1, … in storage order, all owned.
  SoloComm solo;
  Domain all(solo, DomainGrid{}, 0.0, 0, n, n);
  const Solver solver(world, SolverSettings{ck.dt, c.skin, c.max_skin}, ck.solver,
                      ck.neighbor_positions, &all);
  DecomposedResume out;
  out.manifest.ranks = 1;
  out.manifest.particles = n;
  out.manifest.shared = Checkpoint{ck.case_fingerprint,
                                   ck.dt,
                                   {},
                                   {},
                                   shared_state(ck.solver),
                                   {},
                                   ck.sources,
                                   ck.frames_written,
                                   ck.rows_written,
                                   ck.pvd_frames,
                                   ck.coupling};
  out.manifest.shared.particles.next_id = ck.particles.next_id;
  out.manifest.shared.bodies.next_id = ck.bodies.next_id;
  out.records.push_back(solver.owned_records());
  return out;
}

Checkpoint set_as_serial(const std::string& dir, const Case& c, double dt) {
  SoloComm solo;
  DecomposedResume set = load_decomposed_checkpoint(solo, dir, c, dt);
  Checkpoint ck = std::move(set.manifest.shared);
  World world = c.world;
  world.particles = Particles{};
  world.particles.next_id = ck.particles.next_id;
  world.bodies = Bodies{};
  world.bodies.next_id = ck.bodies.next_id;
  Domain all(solo, DomainGrid{}, 0.0, 0, 0, set.manifest.particles);
  RankResume mine = resume_rank(world, all, ck.solver, set.records);
  ck.particles = std::move(world.particles);
  ck.bodies = std::move(world.bodies);
  ck.solver = std::move(mine.state);
  ck.neighbor_positions = std::move(mine.neighbor_positions);
  return ck;
}

DecomposedResume load_decomposed_checkpoint(RankComm& comm, const std::string& dir, const Case& c,
                                            double dt) {
  const bool root = comm.rank() == 0;
  // A serial run's checkpoint: every rank reads it (rank 0 checks it first).
  const bool serial =
      !std::filesystem::exists(manifest_path(dir)) && std::filesystem::exists(checkpoint_path(dir));
  std::string bytes, error;
  if (root) try {
      if (serial) {
        const Checkpoint ck = read_checkpoint(checkpoint_path(dir));
        check_resumable(checkpoint_path(dir), ck.case_fingerprint, ck.dt, ck.particles.size(), c,
                        dt);
      } else {
        bytes = read_manifest(dir, c, dt);
      }
    } catch (const InputError& e) {
      error = e.what();
    }
  if (comm.any(!error.empty()))
    throw InputError(root ? error : std::string("the checkpoint was refused (see rank 0)"));
  if (comm.any(root && serial)) return serial_as_set(read_checkpoint(checkpoint_path(dir)), c);
  // Rank 0's manifest on every rank: all resume the same set.
  const std::vector<char> sent = comm.all_gather(std::vector<char>(bytes.begin(), bytes.end()));
  DecomposedResume out;
  out.manifest =
      parse_checkpoint_manifest(std::string(sent.begin(), sent.end()), manifest_path(dir));
  try {
    std::uint64_t spheres = 0;
    for (std::uint32_t r = 0; r < out.manifest.ranks; ++r) {
      RankCheckpoint f = read_rank_file(dir, out.manifest, static_cast<int>(r));
      spheres += f.particles;
      out.records.push_back(std::move(f.records));
    }
    if (spheres != out.manifest.particles)
      throw InputError(manifest_path(dir) + ": its rank files hold " + std::to_string(spheres) +
                       " spheres, it names " + std::to_string(out.manifest.particles));
  } catch (const InputError& e) {
    error = e.what();
  }
  refuse_if_any(comm, error);
  return out;
}

}  // namespace chutewear
