// SPDX-License-Identifier: MIT
// Load balance of a decomposed run (docs/mpi.md, "Load balance"): the cuts of the DomainGrid
// along an axis move to the quantiles of the work along that axis, so that each slab of boxes
// holds about the same work while the flow moves (a transfer chute's spheres are anything but
// uniform in space). A pure function of the work histogram, which every rank holds alike.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace chutewear {

/// Bins of the work histogram along an axis.
inline constexpr std::size_t kBalanceBins = 1024;

/// The `boxes` − 1 cuts that split the work of `histogram` (equal bins over [lo, hi]) into
/// `boxes` equal parts, each found within its bin by linear interpolation, then pushed up so
/// that every inner box is at least `min_width` wide (the halo: a box narrower than it would
/// ghost beyond its neighbours for no gain). Empty histogram: equal widths of [lo, hi].
std::vector<double> balanced_cuts(std::span<const std::uint64_t> histogram, double lo, double hi,
                                  int boxes, double min_width);

}  // namespace chutewear
