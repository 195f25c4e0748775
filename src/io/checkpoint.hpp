// SPDX-License-Identifier: MIT
// Checkpoints: the complete state of a run, so a stopped run resumes exactly where it was
// (bitwise the same results as a run that never stopped).
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "dem/bodies.hpp"
#include "dem/domain_grid.hpp"
#include "dem/factory.hpp"
#include "dem/outflow.hpp"
#include "dem/particles.hpp"
#include "dem/solver.hpp"

namespace chutewear {

/// The state of a run's particle sources: factories, outflows and the mass balance.
struct SourcesState {
  std::vector<FactoryState> factories;
  std::vector<OutflowState> outflows;
  std::uint64_t fed_count = 0;
  double fed_mass = 0.0;  ///< kg
  std::uint64_t removed_count = 0;
  double removed_mass = 0.0;             ///< kg
  std::uint64_t next_outflow_check = 1;  ///< k of the next check at k · outflow interval
};

/// The state of the chute coupling (run/chute_coupling.hpp) at the start of an interval.
/// The worn chute of a wear-evolving run (docs/liner-life.md, run/liner_life.hpp); empty without.
struct LinerLifeState {
  std::uint8_t open = 0, worn_through = 0;    ///< the first epoch opened; the liner wore through
  std::uint64_t epochs = 0;                   ///< epochs closed
  double epoch_start = 0.0;                   ///< s, simulated
  std::vector<double> volume_at_start;        ///< Archard volume per triangle then [m³]
  std::vector<double> depth;                  ///< accelerated worn depth per triangle [m]
  double operating = 0.0;                     ///< operating seconds stood for
  double initial_rate = 0.0;                  ///< first epoch's deepest depth rate [m/s]
  double min_factor = 0.0, max_factor = 0.0;  ///< acceleration factors used
  std::uint32_t deepest = 0;                  ///< triangle of the deepest point
  std::vector<std::pair<double, std::string>> frames;  ///< the liner.pvd listing so far
};

struct CouplingState {
  std::uint64_t interval = 0;   ///< intervals accepted so far
  std::uint64_t iteration = 1;  ///< pass of the current interval, from 1
  std::uint64_t interval_start_step = 0;
  std::vector<Vec3> ramp_from, ramp_to;  ///< chute vertex displacements of the pass [m]
  double ramp_t0 = 0.0, ramp_t1 = 0.0;   ///< s
  std::vector<Vec3> impulse_at_start;    ///< chute per-triangle ∫F dt at the interval start [N s]
  /// The same at the start of the wear rate's window (ChuteCoupling::mark_window_start), and
  /// when it was taken [s]; −1 until then.
  std::vector<Vec3> impulse_at_window_start;
  double window_start_time = -1.0;
  std::uint64_t passes = 0;       ///< DEM passes run in all (≥ intervals)
  std::uint64_t unconverged = 0;  ///< intervals accepted without converging
  double max_displacement = 0.0;  ///< largest max |u| of the accepted intervals [m]
  double max_von_mises = 0.0;     ///< largest max von Mises of them [Pa]
  std::vector<std::pair<double, std::string>> fem_frames;  ///< the fem.pvd listing so far
  LinerLifeState liner;                                    ///< the worn chute (wear_evolution only)
};

/// What a checkpoint holds.
struct Checkpoint {
  std::uint64_t case_fingerprint = 0;  ///< of the case text; a resume must use the same case
  double dt = 0.0;                     ///< s
  Particles particles;
  Bodies bodies;
  SolverState solver;
  std::vector<Vec3> neighbor_positions;
  SourcesState sources;
  std::uint64_t frames_written = 0;  ///< output schedule counters
  std::uint64_t rows_written = 0;
  std::vector<std::pair<double, std::string>> pvd_frames;  ///< the .pvd listing so far
  CouplingState coupling;                                  ///< empty without a coupled chute
};

/// The same content by reference, so a running solver's state is written without a copy.
struct CheckpointView {
  std::uint64_t case_fingerprint = 0;
  double dt = 0.0;
  const Particles& particles;
  const Bodies& bodies;
  const SolverState& solver;
  const std::vector<Vec3>& neighbor_positions;
  const SourcesState& sources;
  std::uint64_t frames_written = 0;
  std::uint64_t rows_written = 0;
  const std::vector<std::pair<double, std::string>>& pvd_frames;
  const CouplingState& coupling;
};

/// A decomposed run's checkpoint (docs/mpi.md, "Checkpoints") is a set: one file per rank with
/// the spheres it owns (RankCheckpoint) and this manifest, written by rank 0 once every rank's
/// file is complete, which names the set and holds what all ranks share.
struct CheckpointManifest {
  std::uint32_t ranks = 0;      ///< the ranks that wrote the set, one file each
  std::uint64_t sequence = 0;   ///< 1, 2, … over a run (the files' slot is sequence % 2)
  std::uint64_t particles = 0;  ///< spheres in all the rank files
  DomainGrid grid;              ///< the boxes' cuts at the last rebuild (load balance)
  std::vector<std::uint64_t> owned_sphere_steps;  ///< per rank, the load so far
  /// Without per-sphere arrays: the solver's time, steps, rebuilds, skins, counts and mesh
  /// fields (the same on every rank), particles.next_id, the sources, the output schedule.
  Checkpoint shared;
};

/// One rank's file of a decomposed run's checkpoint.
struct RankCheckpoint {
  std::uint64_t case_fingerprint = 0;
  std::uint32_t ranks = 0, rank = 0;
  std::uint64_t sequence = 0;
  std::uint64_t particles = 0;  ///< spheres in `records`
  std::vector<char> records;    ///< Solver::owned_records()
};

/// Writes a checkpoint atomically (temporary file, then rename), streaming it to the file.
void write_checkpoint(const std::string& path, const CheckpointView& c);
/// Convenience for an owned checkpoint (tests).
void write_checkpoint(const std::string& path, const Checkpoint& c);

/// Reads a checkpoint. Throws InputError naming the file if it is missing, truncated or of
/// another format version.
Checkpoint read_checkpoint(const std::string& path);

/// Writes a manifest or a rank's file atomically (a killed write leaves the previous file).
void write_checkpoint_manifest(const std::string& path, const CheckpointManifest& m);
void write_rank_checkpoint(const std::string& path, const RankCheckpoint& r);
/// A rank's records made block by block, so that they are never all in memory at once:
/// `bytes` in all; each call of `next` points its argument at the next block (valid until the
/// next call) and returns false once there is none left.
struct RecordBlocks {
  std::uint64_t bytes = 0;
  std::function<bool(std::span<const char>&)> next;
};
/// The file write_rank_checkpoint writes, byte for byte, its records (not r.records) made by
/// `blocks`.
void write_rank_checkpoint(const std::string& path, const RankCheckpoint& r,
                           const RecordBlocks& blocks);

/// The bytes of a file (a manifest that rank 0 reads and sends to the others). Throws
/// InputError naming it when it cannot be read ("no checkpoint to resume from").
std::string read_checkpoint_bytes(const std::string& path);
/// A manifest from its bytes (read from `path`), and a rank's file. Throw InputError naming
/// the file if it is not one, truncated, damaged or of another format version.
CheckpointManifest parse_checkpoint_manifest(std::string bytes, const std::string& path);
RankCheckpoint read_rank_checkpoint(const std::string& path);

/// FNV-1a 64-bit hash (stable across platforms and runs).
std::uint64_t fingerprint(const std::string& text);

}  // namespace chutewear
