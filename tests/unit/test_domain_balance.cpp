// SPDX-License-Identifier: MIT
// The load balance of a decomposed run (dem/domain_balance.hpp): cuts at the quantiles of the
// work histogram, exact for piecewise-uniform work, and never boxes narrower than the halo.
#include <gtest/gtest.h>

#include <vector>

#include "dem/domain_balance.hpp"

namespace chutewear {
namespace {

TEST(BalancedCuts, UniformWorkGivesEqualWidths) {
  const std::vector<std::uint64_t> h(100, 7);
  const std::vector<double> cuts = balanced_cuts(h, 0.0, 4.0, 4, 0.01);
  ASSERT_EQ(cuts.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(cuts[k], k + 1.0, 1e-12);
}

TEST(BalancedCuts, CutsSplitTheWorkNotTheLength) {
  // Over [0, 10]: 90 % of the work in [0, 1] (a dense bed), 10 % spread over [1, 10].
  std::vector<std::uint64_t> h(10, 10);
  h[0] = 810;  // total 900: 810 in bin 0, 10 in each of the 9 others
  const std::vector<double> two = balanced_cuts(h, 0.0, 10.0, 2, 0.01);
  ASSERT_EQ(two.size(), 1u);
  EXPECT_NEAR(two[0], 450.0 / 810.0, 1e-12);  // half the work: inside bin 0, interpolated
  const std::vector<double> three = balanced_cuts(h, 0.0, 10.0, 3, 0.01);
  EXPECT_NEAR(three[0], 300.0 / 810.0, 1e-12);
  EXPECT_NEAR(three[1], 600.0 / 810.0, 1e-12);
}

TEST(BalancedCuts, InnerBoxesAreAtLeastTheHaloWide) {
  std::vector<std::uint64_t> h(1000, 0);
  h[500] = 1000;  // all the work in one thin bin at x ≈ 0.5
  const std::vector<double> cuts = balanced_cuts(h, 0.0, 1.0, 4, 0.05);
  ASSERT_EQ(cuts.size(), 3u);
  EXPECT_GE(cuts[1] - cuts[0], 0.05 - 1e-15);
  EXPECT_GE(cuts[2] - cuts[1], 0.05 - 1e-15);
  EXPECT_NEAR(cuts[0], 0.50025, 1e-12);  // the first quarter of the bin [0.5, 0.501]
}

TEST(BalancedCuts, NoWorkKeepsEqualWidths) {
  const std::vector<std::uint64_t> h(16, 0);
  EXPECT_EQ(balanced_cuts(h, 2.0, 4.0, 2, 0.1), std::vector<double>{3.0});
}

}  // namespace
}  // namespace chutewear
