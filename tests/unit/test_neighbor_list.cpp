// SPDX-License-Identifier: MIT
// The cell-grid neighbour list must equal the O(N²) reference on random configurations.
#include <gtest/gtest.h>
#include <omp.h>

#include <set>

#include "dem/fill.hpp"
#include "dem/neighbor_list.hpp"

namespace chutewear {
namespace {

struct Cloud {
  std::vector<Vec3> x;
  std::vector<double> r;
};

// Random (possibly overlapping) spheres; a few far outliers stress the grid sizing.
Cloud random_cloud(std::size_t n, double r_min, double r_max, std::uint64_t seed, double size) {
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    c.x.push_back({size * uniform01(seed), size * uniform01(seed), 0.3 * size * uniform01(seed)});
    c.r.push_back(r_min + (r_max - r_min) * uniform01(seed));
  }
  c.x[n / 2] = {50.0 * size, -20.0 * size, 7.0 * size};
  return c;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> as_pairs(const NeighborList& l) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::uint32_t i = 0; i + 1 < l.row_start.size(); ++i)
    for (std::uint32_t k = l.row_start[i]; k < l.row_start[i + 1]; ++k)
      out.emplace_back(i, l.partner[k]);
  return out;
}

TEST(NeighborList, EqualsBruteForceOnRandomConfigurations) {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const Cloud c = random_cloud(1500, 0.001, seed % 2 ? 0.001 : 0.004, seed, 0.1);
    for (double skin : {0.0, 0.0005, 0.002}) {
      NeighborList l;
      build_neighbor_list(c.x, c.r, skin, l);
      const auto expected = brute_force_pairs(c.x, c.r, skin);
      ASSERT_GT(expected.size(), 100u);
      EXPECT_EQ(as_pairs(l), expected) << "seed " << seed << " skin " << skin;
    }
  }
}

TEST(NeighborList, TransposeListsEveryPairOnceInOrder) {
  const Cloud c = random_cloud(800, 0.001, 0.003, 9, 0.05);
  NeighborList l;
  build_neighbor_list(c.x, c.r, 0.001, l);
  std::set<std::uint32_t> seen;
  for (std::uint32_t j = 0; j + 1 < l.in_start.size(); ++j) {
    std::uint32_t previous_i = 0;
    for (std::uint32_t s = l.in_start[j]; s < l.in_start[j + 1]; ++s) {
      const std::uint32_t k = l.in_pair[s];
      EXPECT_EQ(l.partner[k], j);
      const auto row = std::upper_bound(l.row_start.begin(), l.row_start.end(), k) - 1;
      const std::uint32_t i = static_cast<std::uint32_t>(row - l.row_start.begin());
      EXPECT_GE(i, previous_i);
      previous_i = i;
      EXPECT_TRUE(seen.insert(k).second);
    }
  }
  EXPECT_EQ(seen.size(), l.pair_count());
}

TEST(NeighborList, SameListForOneAndTwoThreads) {
  const Cloud c = random_cloud(3000, 0.001, 0.002, 5, 0.12);
  NeighborList one, two;
  omp_set_num_threads(1);
  build_neighbor_list(c.x, c.r, 0.001, one);
  omp_set_num_threads(2);
  build_neighbor_list(c.x, c.r, 0.001, two);
  EXPECT_EQ(one.partner, two.partner);
  EXPECT_EQ(one.row_start, two.row_start);
  EXPECT_EQ(one.in_pair, two.in_pair);
}

TEST(NeighborList, OutdatedOnlyAfterHalfTheSkin) {
  const Cloud c = random_cloud(100, 0.001, 0.001, 7, 0.05);
  NeighborList l;
  build_neighbor_list(c.x, c.r, 0.002, l);
  std::vector<Vec3> moved = c.x;
  moved[3].x += 0.00099;  // just under skin/2
  EXPECT_FALSE(neighbor_list_outdated(moved, l));
  moved[3].x += 0.00002;
  EXPECT_TRUE(neighbor_list_outdated(moved, l));
}

}  // namespace
}  // namespace chutewear
