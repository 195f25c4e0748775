// SPDX-License-Identifier: MIT
// Wall time of each phase of a run (summary.json "wall_time_shares"), serial or decomposed.
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>

#include "io/json_units.hpp"

namespace chutewear {

/// The seconds a run spent in each phase, on the clock of the process that keeps it (a
/// decomposed run reports rank 0's, docs/mpi.md). `fem_setup` is the chute's FEM built before
/// the time loop; the others are charged in the loop, from `restart`.
class PhaseClock {
 public:
  double fem_setup = 0, sources = 0, dem = 0, output = 0, fem = 0, restore = 0;
  /// Adds the time since the last call (or `restart`, or construction) to `phase`.
  void charge(double& phase) {
    const auto now = std::chrono::steady_clock::now();
    phase += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  /// Charges the time since the last call to no phase.
  void restart() { last_ = std::chrono::steady_clock::now(); }
  nlohmann::json json() const {
    auto sec = [](double v) { return with_unit(v, "s"); };
    return {{"dem_steps", sec(dem)},
            {"particle_sources", sec(sources)},
            {"outputs_and_checkpoints", sec(output)},
            {"fem_setup", sec(fem_setup)},
            {"fem_solves", sec(fem)},
            {"coupling_restores", sec(restore)}};
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace chutewear
