// SPDX-License-Identifier: MIT
// When a chute with a steady_error (docs/coupling.md, "The answer") looks at its wear rate: on a
// fixed grid of simulated times, so that a resumed run, and every rank of a decomposed one,
// checks at the same times.
#pragma once

#include <cstdint>

#include "io/case.hpp"

namespace chutewear {

/// The schedule of the steady-wear-rate checks of a run (none without chute.steady_error).
class SteadyWearCheck {
 public:
  /// `dt` [s]: the time step (a check is due to half a step).
  SteadyWearCheck(const Case& c, double dt);
  /// Whether a check is due at `time` [s] (at the end of an accepted coupling interval or after
  /// a timeseries row); books it, so the next one is due a check interval later.
  bool due(double time);

 private:
  bool enabled_;
  double first_ = 0.0, dt_;
  std::uint64_t done_ = 0;
};

}  // namespace chutewear
