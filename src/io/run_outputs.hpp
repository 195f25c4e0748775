// SPDX-License-Identifier: MIT
// The files of one run's output folder: particle frames + .pvd, timeseries.csv, trace.csv,
// summary.json. Opened only after the case validated, so bad input writes nothing.
#pragma once

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>
#include <unordered_map>

#include "dem/solver.hpp"
#include "io/case.hpp"
#include "io/vtk_writer.hpp"

namespace chutewear {

/// Scalar figures of the current state (timeseries.csv columns).
struct StateTotals {
  double kinetic_translational = 0.0;  ///< J
  double kinetic_rotational = 0.0;     ///< J
  double potential = 0.0;              ///< J, −Σ m g·x
  double max_speed = 0.0;              ///< m/s
};

/// Sums in particle order (serial), so the figures do not depend on the thread count.
StateTotals compute_totals(const World& world);

/// Owns the open output files of a run.
class RunOutputs {
 public:
  /// Creates `dir` (and parents) and opens the CSV files, writing their headers.
  RunOutputs(const std::string& dir, const Case& c);

  /// Appends particles_NNNNN.vtp and lists it in particles.pvd.
  void write_frame(const Solver& solver, const World& world);
  void write_timeseries_row(const Solver& solver, const World& world);
  /// Appends the state of the traced particles (no-op if the case traces none).
  void write_trace(const Solver& solver, const World& world);
  /// Flushes the CSV files so they are complete up to the last row.
  void flush();
  /// Writes summary.json atomically.
  void write_summary(const nlohmann::json& summary);

  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  const Case& case_;
  PvdSeries pvd_;
  std::size_t frame_ = 0;
  std::ofstream timeseries_;
  std::ofstream trace_;
  std::vector<std::size_t> trace_slots_;  // storage index of each traced id
};

}  // namespace chutewear
