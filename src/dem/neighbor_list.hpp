// SPDX-License-Identifier: MIT
// Verlet neighbour list of sphere pairs built on a uniform cell grid, with a skin (STYLE.md §7.7).
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/ids.hpp"
#include "core/vec3.hpp"

namespace chutewear {

/// Half list of candidate pairs (i < j) whose surfaces are closer than the skin, in CSR form:
/// the partners of i are partner[row_start[i] .. row_start[i+1]), sorted ascending. The
/// transpose (pairs in which j is the partner) is kept too, so per-particle sums can run in a
/// fixed order whatever the thread count: pair k is entry share_slot[k] of the transpose, whose
/// row of j is in_start[j] .. in_start[j+1], i ascending.
struct NeighborList {
  std::vector<std::uint32_t> row_start;   ///< size n + 1
  std::vector<std::uint32_t> partner;     ///< j of each pair, j > i
  std::vector<std::uint32_t> in_start;    ///< size n + 1, rows of the transpose
  std::vector<std::uint32_t> share_slot;  ///< position of each pair k in the transpose
  std::vector<Vec3> x_at_build;           ///< positions when the list was built
  double skin = 0.0;                      ///< m

  std::size_t pair_count() const { return partner.size(); }
  std::size_t particle_count() const { return x_at_build.size(); }
};

/// Builds the list of all pairs with |xi − xj| < ri + rj + skin on a cell grid of cell size
/// 2·r_max + skin (larger when the particles spread far), in parallel. body is empty or holds each
/// sphere's body index: pairs of two sub-spheres of the same clump (equal index other than
/// kFreeBody) are left out, since they never touch. Deterministic: the result does not depend on
/// the number of threads.
void build_neighbor_list(const std::vector<Vec3>& x, const std::vector<double>& radius, double skin,
                         NeighborList& out, std::span<const std::uint32_t> body = {});

/// True when the sphere that moved farthest since the list was built (`largest_moved2`, the
/// square of its displacement) moved more than skin/2, so a pair may have come into contact
/// unseen (the classic Verlet criterion). The solver measures the displacement in its drift.
bool neighbor_list_outdated(double largest_moved2, const NeighborList& list);

/// Reference O(N²) search with the same criterion and body rule, pairs (i < j) in lexicographic
/// order.
std::vector<std::pair<std::uint32_t, std::uint32_t>> brute_force_pairs(
    const std::vector<Vec3>& x, const std::vector<double>& radius, double skin,
    std::span<const std::uint32_t> body = {});

}  // namespace chutewear
