// SPDX-License-Identifier: MIT
// The cell-grid neighbour list must equal the O(N²) reference on random configurations.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <set>

#include "core/error.hpp"
#include "dem/fill.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/solver.hpp"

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

// Rigid clumps of 2–5 overlapping spheres (one body index each) mixed with free spheres.
struct ClumpCloud {
  Cloud cloud;
  std::vector<std::uint32_t> body;
};

ClumpCloud random_clumps(std::size_t n_items, std::uint64_t seed, double size) {
  ClumpCloud c;
  std::uint32_t bodies = 0;
  for (std::size_t item = 0; item < n_items; ++item) {
    const Vec3 centre{size * uniform01(seed), size * uniform01(seed), 0.3 * size * uniform01(seed)};
    const bool clump = uniform01(seed) < 0.6;
    const std::size_t spheres = clump ? 2 + static_cast<std::size_t>(4.0 * uniform01(seed)) : 1;
    for (std::size_t k = 0; k < spheres; ++k) {
      const double r = 0.001 + 0.001 * uniform01(seed);
      const Vec3 offset{uniform01(seed) - 0.5, uniform01(seed) - 0.5, uniform01(seed) - 0.5};
      c.cloud.x.push_back(centre + r * offset);
      c.cloud.r.push_back(r);
      c.body.push_back(clump ? bodies : kFreeBody);
    }
    if (clump) ++bodies;
  }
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

TEST(NeighborList, LeavesOutPairsOfOneClumpAndEqualsBruteForce) {
  for (std::uint64_t seed : {11u, 12u}) {
    const ClumpCloud c = random_clumps(600, seed, 0.06);
    ASSERT_GT(c.body.size(), 1024u);  // large enough for the parallel build
    for (double skin : {0.0, 0.001}) {
      NeighborList with, without;
      build_neighbor_list(c.cloud.x, c.cloud.r, skin, with, c.body);
      build_neighbor_list(c.cloud.x, c.cloud.r, skin, without);
      const auto expected = brute_force_pairs(c.cloud.x, c.cloud.r, skin, c.body);
      EXPECT_EQ(as_pairs(with), expected) << "seed " << seed << " skin " << skin;
      EXPECT_EQ(as_pairs(without), brute_force_pairs(c.cloud.x, c.cloud.r, skin));
      std::size_t same_body = 0, free_pairs = 0;
      for (const auto& [i, j] : as_pairs(without)) {
        if (c.body[i] != kFreeBody && c.body[i] == c.body[j]) ++same_body;
        if (c.body[i] == kFreeBody && c.body[j] == kFreeBody) ++free_pairs;
      }
      ASSERT_GT(same_body, 500u);  // every clump's spheres overlap
      ASSERT_GT(free_pairs, 10u);  // and free spheres still pair with each other
      EXPECT_EQ(with.pair_count() + same_body, without.pair_count());
    }
  }
}

// The scan tests a dense neighbourhood from candidates gathered into contiguous arrays and a
// sparse one in place (neighbor_list.cpp, kGatherFrom): a packed heap of clumps beside a thin
// cloud of free spheres takes both ways, and both must give the reference's pairs, the clump
// rule included.
TEST(NeighborList, DenseHeapBesideSparseCloudEqualsBruteForce) {
  ClumpCloud c = random_clumps(500, 21, 0.015);  // ~1 400 spheres in 15 × 15 × 4.5 mm
  const std::size_t dense = c.body.size();
  std::uint64_t seed = 22;
  for (int k = 0; k < 400; ++k) {
    c.cloud.x.push_back(
        {0.02 + 0.1 * uniform01(seed), 0.1 * uniform01(seed), 0.03 * uniform01(seed)});
    c.cloud.r.push_back(0.001 + 0.001 * uniform01(seed));
    c.body.push_back(kFreeBody);
  }
  for (double skin : {0.0, 0.001}) {
    NeighborList l;
    build_neighbor_list(c.cloud.x, c.cloud.r, skin, l, c.body);
    const auto expected = brute_force_pairs(c.cloud.x, c.cloud.r, skin, c.body);
    EXPECT_EQ(as_pairs(l), expected) << "skin " << skin;
    std::size_t in_heap = 0, in_cloud = 0;
    for (const auto& [i, j] : expected) (j < dense ? in_heap : in_cloud) += 1;
    // Far more than kGatherFrom candidates around a heap sphere, a few around a cloud one.
    ASSERT_GT(in_heap, 20 * dense);
    ASSERT_GT(in_cloud, 10u);
    ASSERT_LT(in_cloud, c.body.size() - dense);
  }
}

TEST(NeighborList, TransposeListsEveryPairOnceInOrder) {
  const Cloud c = random_cloud(800, 0.001, 0.003, 9, 0.05);
  NeighborList l;
  build_neighbor_list(c.x, c.r, 0.001, l);
  ASSERT_EQ(l.share_slot.size(), l.pair_count());
  // Invert the slots: every position of the transpose holds exactly one pair.
  std::vector<std::int64_t> pair_at(l.pair_count(), -1);
  for (std::uint32_t k = 0; k < l.pair_count(); ++k) {
    ASSERT_LT(l.share_slot[k], l.pair_count());
    EXPECT_EQ(pair_at[l.share_slot[k]], -1);
    pair_at[l.share_slot[k]] = k;
  }
  for (std::uint32_t j = 0; j + 1 < l.in_start.size(); ++j) {
    std::uint32_t previous_i = 0;
    for (std::uint32_t s = l.in_start[j]; s < l.in_start[j + 1]; ++s) {
      const auto k = static_cast<std::uint32_t>(pair_at[s]);
      EXPECT_EQ(l.partner[k], j);
      const auto row = std::upper_bound(l.row_start.begin(), l.row_start.end(), k) - 1;
      const std::uint32_t i = static_cast<std::uint32_t>(row - l.row_start.begin());
      EXPECT_GE(i, previous_i);
      previous_i = i;
    }
  }
  EXPECT_EQ(l.in_start.back(), l.pair_count());
}

TEST(NeighborList, SameListForAnyThreadCount) {
  const int threads = omp_get_max_threads();
  const Cloud c = random_cloud(3000, 0.001, 0.002, 5, 0.12);
  NeighborList one, two;
  omp_set_num_threads(1);
  build_neighbor_list(c.x, c.r, 0.001, one);
  omp_set_num_threads(2);
  build_neighbor_list(c.x, c.r, 0.001, two);
  EXPECT_EQ(one.partner, two.partner);
  EXPECT_EQ(one.row_start, two.row_start);
  EXPECT_EQ(one.in_start, two.in_start);
  EXPECT_EQ(one.share_slot, two.share_slot);
  const ClumpCloud clumps = random_clumps(1500, 6, 0.08);
  NeighborList clumps_one, clumps_three;
  omp_set_num_threads(1);
  build_neighbor_list(clumps.cloud.x, clumps.cloud.r, 0.001, clumps_one, clumps.body);
  omp_set_num_threads(3);
  build_neighbor_list(clumps.cloud.x, clumps.cloud.r, 0.001, clumps_three, clumps.body);
  EXPECT_EQ(clumps_one.partner, clumps_three.partner);
  EXPECT_EQ(clumps_one.row_start, clumps_three.row_start);
  EXPECT_EQ(clumps_one.in_start, clumps_three.in_start);
  EXPECT_EQ(clumps_one.share_slot, clumps_three.share_slot);
  omp_set_num_threads(threads);
}

// A sphere that escapes far (a failed wall, a fast ejection with no outflow) must neither
// overflow the grid's int cell counts (1e9 m is 2.5e11 cells of 4 mm: the count wrapped negative
// and the grid asked for 2⁶⁴ cells) nor make it huge, nor hang its sizing (±1.5e308 m: the
// extent itself overflows a double): the list is still exactly the O(N²) one, with the pair of
// the two escaped spheres that touch each other.
TEST(NeighborList, SpheresEscapedFarAwayStillGiveTheExactList) {
  const std::vector<Vec3> far = {{1e9, 0.0, 0.0},    {0.0, -1e15, 0.02},  {0.0, 0.0, 1e300},
                                 {-3e12, 4e11, 0.0}, {1.5e308, 0.0, 0.0}, {-1.5e308, 0.0, 0.0}};
  for (std::size_t e = 0; e < far.size(); ++e) {
    // Odd cases above kMinParallel spheres: the parallel bounding box and sort too.
    Cloud c = random_cloud(e % 2 ? 1500 : 400, 0.001, 0.002, 21 + e, 0.05);
    c.x.push_back(far[e]);
    c.r.push_back(0.001);
    c.x.push_back(far[e] + Vec3{0.0, 0.0015, 0.0});  // touches the one before at up to 1e9 m
    c.r.push_back(0.001);
    if (e + 1 == far.size()) {  // both extremes at once
      c.x.push_back(far[e - 1]);
      c.r.push_back(0.001);
    }
    NeighborList l;
    build_neighbor_list(c.x, c.r, 0.0005, l);
    const auto expected = brute_force_pairs(c.x, c.r, 0.0005);
    EXPECT_EQ(as_pairs(l), expected)
        << "escaped to " << far[e].x << ", " << far[e].y << ", " << far[e].z;
  }
}

// A position that is not finite (a run that became unstable) cannot be placed in any cell:
// the build stops with a RunError naming the sphere and its position.
TEST(NeighborList, ANonFinitePositionIsARunErrorNamingTheSphere) {
  for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    Cloud c = random_cloud(std::isnan(bad) ? 300 : 1500, 0.001, 0.002, 31, 0.05);
    c.x[17].y = bad;
    NeighborList l;
    try {
      build_neighbor_list(c.x, c.r, 0.0005, l);
      ADD_FAILURE() << "no error for a position " << bad;
    } catch (const RunError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("sphere 17"), std::string::npos) << what;
      EXPECT_NE(what.find("not finite"), std::string::npos) << what;
    }
  }
}

TEST(NeighborList, OutdatedOnlyAfterHalfTheSkin) {
  const Cloud c = random_cloud(100, 0.001, 0.001, 7, 0.05);
  NeighborList l;
  build_neighbor_list(c.x, c.r, 0.002, l);
  const double just_under = 0.00099, just_over = 0.00101;  // skin/2 = 0.001
  EXPECT_FALSE(neighbor_list_outdated(just_under * just_under, l));
  EXPECT_TRUE(neighbor_list_outdated(just_over * just_over, l));
  EXPECT_FALSE(neighbor_list_outdated(0.0, l));
}

// The adaptive skin: the fastest sphere takes ~10 steps to cross half of it, in levels of √2
// from the smallest skin, within [skin, max_skin]; a fixed skin never moves.
TEST(AdaptiveSkin, FollowsTheFastestSphereInLevelsWithinItsBounds) {
  const SolverSettings s{1e-5, 0.001, 0.004};
  EXPECT_DOUBLE_EQ(adaptive_skin(s, 0.0), 0.001);  // at rest: the smallest
  EXPECT_DOUBLE_EQ(adaptive_skin(s, 1.0), 0.001);  // 2·10·1·1e-5 = 2e-4 < 1e-3
  // 6 m/s wants 1.2e-3: the next level up, √2 mm, so it moves ≤ skin/2 in ≥ 10 steps.
  const double fast = adaptive_skin(s, 6.0);
  EXPECT_NEAR(fast, 0.001 * std::sqrt(2.0), 1e-15);
  EXPECT_GE(0.5 * fast / (6.0 * s.dt), kStepsPerRebuild);
  EXPECT_DOUBLE_EQ(adaptive_skin(s, 1000.0), 0.004);                     // capped
  EXPECT_DOUBLE_EQ(adaptive_skin({1e-5, 0.001, 0.001}, 1000.0), 0.001);  // fixed
  EXPECT_DOUBLE_EQ(adaptive_skin({1e-5, 0.001, 0.0}, 1000.0), 0.001);    // fixed
}

}  // namespace
}  // namespace chutewear
