// SPDX-License-Identifier: MIT
// The Morton storage order (dem/spatial_order.hpp): the bit interleave, a permutation that keeps
// clumps whole and in template order, and the arrays and maps carried through it.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <span>
#include <vector>

#include "dem/bodies.hpp"
#include "dem/clump_template.hpp"
#include "dem/permute_in_place.hpp"
#include "dem/spatial_order.hpp"

namespace chutewear {
namespace {

TEST(SpatialOrder, MortonCodeInterleavesXYZFromTheLowestBit) {
  EXPECT_EQ(morton_code(1, 0, 0), 1u);
  EXPECT_EQ(morton_code(0, 1, 0), 2u);
  EXPECT_EQ(morton_code(0, 0, 1), 4u);
  EXPECT_EQ(morton_code(2, 0, 0), 8u);
  // x = 011, y = 101, z = 001: per level (z y x) from the top 010, 001, 111.
  EXPECT_EQ(morton_code(3, 5, 1), 0b010'001'111u);
  const std::uint32_t all = (1u << 21) - 1;
  EXPECT_EQ(morton_code(all, all, all), (1ull << 63) - 1);
}

// Spheres along x in reverse order, a dumbbell clump among them: the new order runs along x,
// the clump's two spheres stay together in their template order, every array moves along.
TEST(SpatialOrder, SortsAlongTheCurveKeepingClumpsWholeAndCarryingEveryArray) {
  Particles p;
  Bodies b;
  const double cell = 0.125;  // binary fractions: the cells of the centres are exact
  for (int k = 5; k >= 0; --k)
    p.add(ParticleSpec{{(k + 0.5) * cell, 0.0, 0.0}, {1.0 * k, 0, 0}, {}, 0.002, MaterialId(0)},
          1000.0);
  const SubSphere halves[] = {{{0.0, 0.0, -0.002}, 0.002}, {{0.0, 0.0, 0.002}, 0.002}};
  const ClumpTemplate dumbbell = make_clump_template("dumbbell", halves);
  // Centre in sphere k = 2's cell (ties keep the old order): between spheres 2 and 3.
  add_clump(b, p, dumbbell, 0, {3.0 * cell, 0.0, 0.0}, Quaternion{}, {9, 0, 0}, {}, MaterialId(0),
            1000.0);
  const std::vector<Vec3> sub_x{p.x[6], p.x[7]};

  const SphereOrder o = morton_order(p, b, cell);
  ASSERT_EQ(o.old_of_new.size(), 8u);
  for (std::uint32_t s = 0; s < 8; ++s) EXPECT_EQ(o.new_of_old[o.old_of_new[s]], s);
  // Cells along x: k = 0 (old 5), 1 (old 4), 2 (old 3) with the clump, 3 (old 2), 4, 5.
  EXPECT_EQ(o.old_of_new, (std::vector<std::uint32_t>{5, 4, 3, 6, 7, 2, 1, 0}));
  EXPECT_EQ(o.old_body_of_new, (std::vector<std::uint32_t>{0}));

  apply_order(o, p, b);
  EXPECT_EQ(value(p.id[0]), 6u);  // ids travel with their sphere
  EXPECT_EQ(value(p.id[3]), 7u);
  for (std::size_t s = 1; s < p.size(); ++s) EXPECT_GE(p.x[s].x, p.x[s - 1].x - 1e-12);
  EXPECT_EQ(p.v[1].x, 1.0);
  EXPECT_EQ(b.first[0], 3u);
  EXPECT_EQ(p.body[3], 0u);
  EXPECT_EQ(p.body[4], 0u);
  EXPECT_EQ(p.body[2], kFreeBody);
  EXPECT_EQ(p.x[3], sub_x[0]);
  EXPECT_EQ(p.x[4], sub_x[1]);
  EXPECT_EQ(p.inv_mass[3], 0.0);  // a sub-sphere's zero inverse mass moved with it
  EXPECT_GT(p.inv_mass[2], 0.0);
}

// The in-place reordering is the gather into a copy, element for element: a shuffled
// permutation of 1000 (long cycles), one with fixed points and 2-cycles, and the identity.
TEST(SpatialOrder, PermutingInPlaceGivesTheGatherIntoACopy) {
  std::vector<std::vector<std::uint32_t>> orders(3, std::vector<std::uint32_t>(1000));
  for (auto& o : orders) std::iota(o.begin(), o.end(), 0u);
  std::shuffle(orders[0].begin(), orders[0].end(), std::mt19937(7));
  for (std::size_t s = 0; s + 1 < 1000; s += 3) std::swap(orders[1][s], orders[1][s + 1]);
  std::vector<bool> done;
  for (const auto& old_of_new : orders) {
    std::vector<double> v(1000);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = 0.5 * static_cast<double>(i) - 7.0;
    std::vector<double> gathered(v.size());
    for (std::size_t s = 0; s < v.size(); ++s) gathered[s] = v[old_of_new[s]];
    permute_in_place(
        std::span(v), [&](std::size_t s) { return old_of_new[s]; }, done);
    EXPECT_EQ(v, gathered);
  }
}

}  // namespace
}  // namespace chutewear
