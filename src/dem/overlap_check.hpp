// SPDX-License-Identifier: MIT
// Overlapping spheres in an initial state: they push apart violently at the first step, which a
// user should hear about before trusting the results.
#pragma once

#include <cstddef>

#include "dem/particles.hpp"

namespace chutewear {

/// Pairs of spheres that overlap, and the deepest overlap relative to the smaller radius.
struct OverlapReport {
  std::size_t pairs = 0;
  double max_relative = 0.0;  ///< δ / min(Ri, Rj)
};

/// Finds every overlapping pair with the neighbour grid (no skin).
OverlapReport find_overlaps(const Particles& particles);

}  // namespace chutewear
