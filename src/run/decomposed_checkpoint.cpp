// SPDX-License-Identifier: MIT
#include "run/decomposed_checkpoint.hpp"

#include <algorithm>
#include <filesystem>
#include <utility>

#include "core/error.hpp"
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
  if (!std::filesystem::exists(path) && std::filesystem::exists(checkpoint_path(dir)))
    throw InputError(checkpoint_path(dir) +
                     ": written by a run on one rank; resume it without mpirun (a run over "
                     "several MPI ranks resumes only their own checkpoint_mpi.bin)");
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

}  // namespace

void write_decomposed_checkpoint(RankComm& comm, const std::string& dir, const Case& c,
                                 const Solver& solver, const DecomposedRunState& run,
                                 std::uint64_t sequence) {
  Domain& domain = run.domain;
  const RankCheckpoint mine{
      c.fingerprint,
      static_cast<std::uint32_t>(comm.size()),
      static_cast<std::uint32_t>(comm.rank()),
      sequence,
      static_cast<std::uint64_t>(std::count(domain.owned.begin(), domain.owned.end(), 1)),
      solver.owned_records()};
  write_rank_checkpoint(
      rank_checkpoint_path(dir, sequence, comm.rank()),
      mine);  // Every rank's file is complete once all of them reach this reduction.
  const std::vector<std::uint64_t> load = domain.owned_sphere_steps(solver.step_count());
  if (comm.rank() == 0) {
    Particles ids;
    ids.next_id = run.local.next_id;
    const Checkpoint shared{c.fingerprint,
                            solver.settings().dt,
                            std::move(ids),
                            Bodies{},
                            shared_state(solver.state()),
                            {},
                            run.sources,
                            run.frames_written,
                            run.rows_written,
                            run.pvd_frames,
                            CouplingState{}};
    write_checkpoint_manifest(
        manifest_path(dir),
        CheckpointManifest{static_cast<std::uint32_t>(comm.size()), sequence,
                           domain.global_particles(), domain.grid(), load, shared});
  }
  // No rank writes the next set (into the other slot) before the manifest names this one.
  comm.any(false);
}

DecomposedResume load_decomposed_checkpoint(RankComm& comm, const std::string& dir, const Case& c,
                                            double dt) {
  const bool root = comm.rank() == 0;
  std::string bytes, error;
  if (root) try {
      bytes = read_manifest(dir, c, dt);
    } catch (const InputError& e) {
      error = e.what();
    }
  if (comm.any(!error.empty()))
    throw InputError(root ? error : std::string("the checkpoint was refused (see rank 0)"));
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
