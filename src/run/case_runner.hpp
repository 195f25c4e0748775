// SPDX-License-Identifier: MIT
// Runs a validated case: picks the time step, steps the solver, writes the outputs.
#pragma once

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "core/diagnostics.hpp"
#include "dem/time_step.hpp"
#include "io/case.hpp"

namespace chutewear {

/// Where a run stands, for a progress display.
struct RunProgress {
  std::uint64_t step = 0, total_steps = 0;
  double time = 0.0, end_time = 0.0;  ///< simulated s
  double wall_seconds = 0.0;          ///< since the loop started
};

/// How to run (not part of the physics).
struct RunOptions {
  std::string out_dir;
  int threads = 1;
  /// Called about twice a second of wall time and at the end (may be empty).
  std::function<void(const RunProgress&)> on_progress;
  /// When it turns true the run stops after the current step and closes its files cleanly.
  const std::atomic<bool>* stop = nullptr;
  /// Continue the run whose checkpoint is in out_dir (same case file, unchanged).
  bool resume = false;
  /// Wall-clock seconds between checkpoints (besides the case's simulated-time schedule), so
  /// a killed run loses at most this much work.
  double checkpoint_wall_seconds = 60.0;
};

/// The chosen time step with the figures it was chosen from.
struct TimeStepChoice {
  double dt = 0.0;
  TimeStepReport report;
};

/// Resolves the case's time step (value or fraction of the Rayleigh time) and warns, naming
/// the numbers, when it leaves fewer than 10 steps per Hertz contact (PHYSICS.md A6).
TimeStepChoice choose_time_step(const Case& c, Diagnostics& diag);

/// Throws InputError naming the checkpoint `path` when it was written for another case (its
/// `fingerprint`), another time step or (without particle sources) another sphere count.
void check_resumable(const std::string& path, std::uint64_t fingerprint, double checkpoint_dt,
                     std::uint64_t particles, const Case& c, double dt);

/// Warns, naming the case file, of the particles of a fresh run that overlap each other or a
/// mesh wall at the start.
void warn_of_start_overlaps(const Case& c, Diagnostics& diag);

/// The summary.json of a run that failed with `error`: its status, case file, error and
/// whether a checkpoint is there to resume from.
nlohmann::json failure_summary(const Case& c, const std::string& error, bool resumable);
/// Runs the case to its end time (or until stopped) and returns the summary it wrote.
nlohmann::json run_case(Case& c, const RunOptions& options, Diagnostics& diag);

}  // namespace chutewear
