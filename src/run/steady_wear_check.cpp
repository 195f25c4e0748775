// SPDX-License-Identifier: MIT
#include "run/steady_wear_check.hpp"

#include <cmath>

#include "run/chute_answer.hpp"

namespace chutewear {
namespace {

// A steady wear rate needs at least this much of the window [s] (kMinBatches batches of a few
// timeseries rows), and is checked for this often [s] after that.
constexpr double kMinSteadyWindow = 0.3;
constexpr double kSteadyCheckEvery = 0.1;

}  // namespace

SteadyWearCheck::SteadyWearCheck(const Case& c, double dt)
    : enabled_(c.chute && c.chute->steady_error > 0.0), dt_(dt) {
  if (enabled_) first_ = wear_fit_start(c) + kMinSteadyWindow;
}

bool SteadyWearCheck::due(double time) {
  if (!enabled_) return false;
  const double next = first_ + static_cast<double>(done_) * kSteadyCheckEvery;
  if (time < next - 0.5 * dt_) return false;
  done_ =
      1 + static_cast<std::uint64_t>(std::floor((time + 0.5 * dt_ - first_) / kSteadyCheckEvery));
  return true;
}

}  // namespace chutewear
