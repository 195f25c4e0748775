// SPDX-License-Identifier: MIT
// Checkpoints of a decomposed run (docs/mpi.md, "Checkpoints"): a set of one file per rank, each
// with the spheres the rank owns and all their contact state, and a manifest that rank 0 writes
// once every rank's file is complete. Every file is written atomically and the sets alternate
// between two slots, so a run killed at any moment (kill -9 of one rank included) leaves the set
// that the manifest names complete. A set is resumed on any number of ranks.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dem/domain.hpp"
#include "dem/rank_comm.hpp"
#include "dem/solver.hpp"
#include "io/case.hpp"
#include "io/checkpoint.hpp"
#include "io/vtk_writer.hpp"

namespace chutewear {

/// What a decomposed run checkpoints besides the solver (the serial checkpoint's counterparts).
struct DecomposedRunState {
  const Particles& local;      ///< this rank's spheres (their next_id is the run's)
  const Bodies& local_bodies;  ///< and clumps (likewise)
  const SourcesState& sources;
  std::uint64_t frames_written = 0, rows_written = 0;
  const PvdSeries::Frames& pvd_frames;  ///< rank 0's listing (empty elsewhere)
  Domain& domain;  ///< this rank's owned spheres, the grid, the load, the global count
  const CouplingState& coupling;  ///< the coupled chute's (every rank holds it alike)
};

/// A checkpoint set held in memory: this rank's file and the manifest, on every rank (what all
/// ranks share; the .pvd listing is rank 0's). A coupled chute's interval start: it is what the
/// run checkpoints, and every rank goes back to it when the interval is rerun.
struct DecomposedSnapshot {
  RankCheckpoint mine;
  CheckpointManifest manifest;
};

/// This rank's part of the run's state now, as a checkpoint set (collective: the contact counts
/// and the load are summed over the ranks).
DecomposedSnapshot take_decomposed_snapshot(RankComm& comm, const Case& c, Solver& solver,
                                            const DecomposedRunState& run);

/// Writes `snapshot` as checkpoint `sequence` into `dir`: this rank's file and, once every
/// rank's is complete, rank 0 the manifest naming the set (with the grid's cuts and every
/// rank's load); returns when the manifest is written on every rank (collective). A failed
/// write throws RunError (the caller ends every rank).
void write_decomposed_snapshot(RankComm& comm, const std::string& dir, DecomposedSnapshot& snapshot,
                               std::uint64_t sequence);

/// Takes and writes a checkpoint of the run's state now (collective).
void write_decomposed_checkpoint(RankComm& comm, const std::string& dir, const Case& c,
                                 Solver& solver, const DecomposedRunState& run,
                                 std::uint64_t sequence);

/// A decomposed run's checkpoint as every rank reads it.
struct DecomposedResume {
  CheckpointManifest manifest;
  std::vector<std::vector<char>> records;  ///< every rank file's, in the writers' rank order
};

/// Reads the checkpoint set of `dir` (collective): rank 0 reads the manifest, checks it against
/// the case (fingerprint, time step, sphere count) and sends it to every rank; every rank then
/// reads the set's rank files. A folder that holds a serial run's checkpoint instead is read as
/// a set written by one rank (serial_as_set). Throws InputError on every rank, the reason (naming
/// the file) on rank 0, when the manifest is missing, damaged or of another case, or a rank file of
/// the set is missing, damaged or of another set.
DecomposedResume load_decomposed_checkpoint(RankComm& comm, const std::string& dir, const Case& c,
                                            double dt);

/// The set of a snapshot as every rank reads it for a resume (collective: every rank's spheres
/// go to every rank, which keeps those it owns or holds as a ghost).
DecomposedResume snapshot_as_resume(RankComm& comm, const DecomposedSnapshot& snapshot);

/// A serial run's checkpoint as a set written by one rank: every sphere's record with the keys
/// 0, 1, … of its storage order (the serial order is the decomposition's key order).
DecomposedResume serial_as_set(const Checkpoint& ck, const Case& c);

/// The checkpoint set of `dir` as a serial run's checkpoint, every sphere in key order (the
/// serial storage order), for a serial --resume; throws InputError as the set's reading does.
Checkpoint set_as_serial(const std::string& dir, const Case& c, double dt);

}  // namespace chutewear
