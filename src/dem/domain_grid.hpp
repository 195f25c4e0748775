// SPDX-License-Identifier: MIT
// The Cartesian grid of sub-domains of a decomposed DEM run: which rank owns a sphere (the box
// its centre lies in) and which ranks hold it as a ghost (their box lies within the halo). A
// pure function of the position and the cuts, so every rank answers alike.
#pragma once

#include <array>
#include <vector>

#include "core/vec3.hpp"

namespace chutewear {

/// n[0] × n[1] × n[2] boxes, cut along each axis at n[axis] − 1 ascending planes; the outer
/// boxes reach to infinity, so a sphere that leaves the extent still has an owner. Rank of box
/// (a, b, c) is (a · n[1] + b) · n[2] + c. The cuts start at equal widths of the spheres'
/// extent and move with the flow (domain_balance.hpp).
struct DomainGrid {
  std::array<int, 3> n{1, 1, 1};            ///< boxes per axis
  std::array<std::vector<double>, 3> cuts;  ///< per axis: n[axis] − 1 planes [m], ascending

  int ranks() const { return n[0] * n[1] * n[2]; }
  /// The rank whose box holds x.
  int owner(const Vec3& x) const;
  /// The ranks other than owner(x) whose box comes within `halo` of x in every axis (a cube
  /// around x), ascending.
  std::vector<int> ghost_ranks(const Vec3& x, double halo) const;
  /// Appends to `out` every rank whose box comes within `halo` of x in every axis, owner(x)
  /// included, ascending.
  void ranks_near(const Vec3& x, double halo, std::vector<int>& out) const;

 private:
  int box(int axis, double coordinate) const;
  int rank_of(int a, int b, int c) const { return (a * n[1] + b) * n[2] + c; }
};

/// Grid of `dims` boxes (any order; the largest count goes to the longest axis of the extent
/// [lo, hi]), cut at equal widths of the extent.
DomainGrid make_domain_grid(const Vec3& lo, const Vec3& hi, std::array<int, 3> dims);

}  // namespace chutewear
