// SPDX-License-Identifier: MIT
// Storage order of the spheres along a space-filling curve (Morton / Z order of a cell grid),
// so that spheres near each other in space are near each other in memory: the contact loop
// then finds a sphere's partners in the cache lines it has just read. Clumps move as one unit:
// a body's sub-spheres stay one contiguous run, in their template order.
#pragma once

#include <cstdint>
#include <vector>

#include "dem/bodies.hpp"
#include "dem/particles.hpp"

namespace chutewear {

/// A renumbering of the spheres and bodies: new sphere s is old sphere old_of_new[s], old
/// sphere i is new sphere new_of_old[i]; likewise for the bodies.
struct SphereOrder {
  std::vector<std::uint32_t> old_of_new;
  std::vector<std::uint32_t> new_of_old;
  std::vector<std::uint32_t> old_body_of_new;
  std::vector<std::uint32_t> new_body_of_old;
};

/// The Morton order of the units (free spheres; clumps at their centre of mass) on a grid of
/// cubic cells of size `cell` [m] over their bounding box, ties kept in the old order. The
/// result depends only on the positions and the old order (not on the thread count).
SphereOrder morton_order(const Particles& particles, const Bodies& bodies, double cell);

/// The cells of a Morton order over the box [lo, hi]: cubes of `cell` [m], larger when the box
/// is wider than 2²¹ of them (escaped spheres).
struct MortonCells {
  Vec3 lo;
  double inv_cell = 0.0;
  /// The Z-order index of the cell holding x (clamped to the box).
  std::uint64_t code(const Vec3& x) const;
};
MortonCells morton_cells(const Vec3& lo, const Vec3& hi, double cell);

/// Moves every per-sphere and per-body array into the new order, with the sphere → body and
/// body → first-sphere maps renumbered. Ids travel with their sphere or body.
void apply_order(const SphereOrder& order, Particles& particles, Bodies& bodies);

/// Interleaves the low 21 bits of x, y and z (x in bit 0): the Z-order index of a cell.
std::uint64_t morton_code(std::uint32_t x, std::uint32_t y, std::uint32_t z);

}  // namespace chutewear
