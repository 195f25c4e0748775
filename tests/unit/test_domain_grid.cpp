// SPDX-License-Identifier: MIT
// The Cartesian grid of a decomposed run (dem/domain_grid.hpp): owners and ghost holders are
// pure functions of the position, the largest box count goes to the longest axis.
#include <gtest/gtest.h>

#include "dem/domain_grid.hpp"

namespace chutewear {
namespace {

// 4 × 1 × 2 boxes over [0, 4] × [0, 1] × [0, 2]: unit cubes.
DomainGrid grid_4_1_2() {
  return make_domain_grid({0, 0, 0}, {4, 1, 2}, {2, 4, 1});
}

TEST(DomainGrid, LongestAxisGetsTheMostBoxes) {
  const DomainGrid g = grid_4_1_2();
  EXPECT_EQ(g.n[0], 4);
  EXPECT_EQ(g.n[1], 1);
  EXPECT_EQ(g.n[2], 2);
  EXPECT_EQ(g.ranks(), 8);
  EXPECT_EQ(g.cuts[0], (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_TRUE(g.cuts[1].empty());
  EXPECT_EQ(g.cuts[2], std::vector<double>{1.0});
}

TEST(DomainGrid, OwnerIsTheBoxOfTheCentreRowMajor) {
  const DomainGrid g = grid_4_1_2();
  EXPECT_EQ(g.owner({0.5, 0.5, 0.5}), 0);
  EXPECT_EQ(g.owner({0.5, 0.5, 1.5}), 1);          // (0, 0, 1)
  EXPECT_EQ(g.owner({2.5, 0.5, 1.5}), 2 * 2 + 1);  // (2, 0, 1)
  // Outside the extent: the outer boxes reach to infinity.
  EXPECT_EQ(g.owner({-7.0, 3.0, -1.0}), 0);
  EXPECT_EQ(g.owner({9.0, -3.0, 5.0}), 3 * 2 + 1);
}

TEST(DomainGrid, GhostRanksAreTheBoxesWithinTheHalo) {
  const DomainGrid g = grid_4_1_2();
  // Deep inside box (1, 0, 0): nobody else.
  EXPECT_TRUE(g.ghost_ranks({1.5, 0.5, 0.5}, 0.2).empty());
  // 0.1 from the face x = 2 and from z = 1: the boxes across both faces and the edge.
  const std::vector<int> expected{3, 4, 5};  // (1,0,1), (2,0,0), (2,0,1)
  EXPECT_EQ(g.ghost_ranks({1.9, 0.5, 0.9}, 0.2), expected);
  // Never the owner itself, also when the halo spans several boxes.
  for (const int r : g.ghost_ranks({1.5, 0.5, 0.5}, 1.2)) EXPECT_NE(r, g.owner({1.5, 0.5, 0.5}));
  // x within [0.3, 2.7] (boxes 0–2), z within [−0.7, 1.7] (boxes 0–1): 6 boxes but the owner.
  EXPECT_EQ(g.ghost_ranks({1.5, 0.5, 0.5}, 1.2).size(), 5u);
}

TEST(DomainGrid, MovedCutsMoveTheOwners) {
  DomainGrid g = grid_4_1_2();
  g.cuts[0] = {0.2, 0.4, 3.9};
  EXPECT_EQ(g.owner({0.3, 0.5, 0.5}), 2);  // (1, 0, 0)
  EXPECT_EQ(g.owner({0.4, 0.5, 0.5}), 4);  // on a cut: the box above, (2, 0, 0)
  EXPECT_EQ(g.owner({3.0, 0.5, 1.5}), 2 * 2 + 1);
  const std::vector<int> expected{0, 4};  // (0,0,0) and (2,0,0) within 0.15 of x = 0.3
  EXPECT_EQ(g.ghost_ranks({0.3, 0.5, 0.5}, 0.15), expected);
}

}  // namespace
}  // namespace chutewear
