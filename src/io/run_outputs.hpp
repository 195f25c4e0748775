// SPDX-License-Identifier: MIT
// The files of one run's output folder: particle frames + .pvd, timeseries.csv, trace.csv,
// summary.json. Opened only after the case validated, so bad input writes nothing.
#pragma once

#include <nlohmann/json.hpp>

#include <fstream>
#include <optional>
#include <string>
#include <unordered_map>

#include "dem/solver.hpp"
#include "io/case.hpp"
#include "io/checkpoint.hpp"
#include "io/vtk_writer.hpp"

namespace chutewear {

/// Scalar figures of the current state (timeseries.csv columns).
struct StateTotals {
  double kinetic_translational = 0.0;  ///< J
  double kinetic_rotational = 0.0;     ///< J
  double potential = 0.0;              ///< J, −Σ m g·x
  double max_speed = 0.0;              ///< m/s
  double mass = 0.0;                   ///< kg in the domain (free spheres and clumps)
};

/// Sums in particle order (serial), so the figures do not depend on the thread count.
StateTotals compute_totals(const World& world);

/// Owns the open output files of a run.
class RunOutputs {
 public:
  /// Creates `dir` (and parents), opens the CSV files, writing their headers, and writes each
  /// mesh wall as mesh_NAME.stl (what the case built, at t = 0).
  RunOutputs(const std::string& dir, const Case& c);
  /// Continues the outputs of a stopped run from its checkpoint: CSV rows written after the
  /// checkpoint are dropped, the .pvd listing and frame numbering are restored.
  RunOutputs(const std::string& dir, const Case& c, const Checkpoint& resume);

  /// Appends particles_NNNNN.vtp and lists it in particles.pvd, and likewise
  /// mesh_NAME_NNNNN.vtp in mesh_NAME.pvd for every mesh wall.
  void write_frame(const Solver& solver, const World& world);
  /// One row of timeseries.csv; `sources` gives the fed and removed mass.
  void write_timeseries_row(const Solver& solver, const World& world, const SourcesState& sources);
  /// Appends the state of the traced particles (no-op if the case traces none).
  void write_trace(const Solver& solver, const World& world);
  /// Flushes the CSV files so they are complete up to the last row.
  void flush();
  /// Writes summary.json atomically.
  void write_summary(const nlohmann::json& summary);
  /// Writes checkpoint.bin atomically; `frames_written`/`rows_written` are the schedule's
  /// counters, stored so a resumed run keeps the same output times.
  void write_checkpoint(const Solver& solver, const World& world, const SourcesState& sources,
                        std::uint64_t frames_written, std::uint64_t rows_written,
                        const CouplingState& coupling);
  /// The same state as an owned checkpoint (the in-memory snapshot of a coupling interval).
  Checkpoint snapshot(const Solver& solver, const World& world, const SourcesState& sources,
                      std::uint64_t frames_written, std::uint64_t rows_written,
                      const CouplingState& coupling) const;
  /// Writes a snapshot as the checkpoint, atomically.
  void write_checkpoint(const Checkpoint& snapshot);
  /// The particle frames listed so far.
  const PvdSeries::Frames& frames() const { return pvd_.frames(); }

  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  const Case& case_;
  PvdSeries pvd_;
  std::vector<PvdSeries> mesh_pvd_;      // one per world mesh
  std::optional<PvdSeries> bodies_pvd_;  // when the case has clump templates
  std::size_t frame_ = 0;
  std::ofstream timeseries_;
  std::ofstream trace_file_;
  bool trace_ = false;  // whether the case traces particles
  std::string timeseries_header() const;
  // After a checkpoint: a decomposed run's set that this run resumed from is older, and a later
  // resume must not take it.
  void drop_manifest();
};

/// The clump templates as clumps.json writes them: sub-spheres [x, y, z, r] in the principal
/// frame (where the bodies file's orientation starts from) and the mass properties.
nlohmann::json clump_templates_json(const World& world);

/// The per-mesh figures of summary.json: totals of the per-triangle fields, with units.
nlohmann::json mesh_summary(const Solver& solver, const World& world);

/// Opens one of a run's CSV files for appending rows. A new run (`resume_after` empty) starts it
/// with `header`; a resumed one keeps the header and the rows whose second column (the step) is
/// at most `*resume_after`, dropping what was written after the checkpoint, and appends after
/// them (InputError when the file is missing). RunError when it cannot be written.
void open_run_csv(std::ofstream& file, const std::string& path, const std::string& header,
                  std::optional<std::uint64_t> resume_after);

/// Path of the checkpoint in an output folder.
std::string checkpoint_path(const std::string& dir);
/// A decomposed run's checkpoint (docs/mpi.md): the manifest, and rank `rank`'s file of the
/// set `sequence` (two slots, by the sequence's parity, so the set being written never
/// replaces the one the manifest names).
std::string manifest_path(const std::string& dir);
std::string rank_checkpoint_path(const std::string& dir, std::uint64_t sequence, int rank);

}  // namespace chutewear
