// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "dem/overlap_check.hpp"

namespace chutewear {
namespace {

TEST(OverlapCheck, CountsPairsAndTheDeepestOverlap) {
  Particles p;
  p.add({{0, 0, 0}, {}, {}, 0.002, MaterialId(0)}, 1000);
  p.add({{0.0039, 0, 0}, {}, {}, 0.002, MaterialId(0)}, 1000);    // δ = 0.1 mm
  p.add({{0.0, 0.0045, 0}, {}, {}, 0.002, MaterialId(0)}, 1000);  // clear of both
  p.add({{0.01, 0, 0}, {}, {}, 0.001, MaterialId(0)}, 1000);
  p.add({{0.0115, 0, 0}, {}, {}, 0.001, MaterialId(0)}, 1000);  // δ = 0.5 mm, half of R
  const OverlapReport r = find_overlaps(p);
  EXPECT_EQ(r.pairs, 2u);
  EXPECT_NEAR(r.max_relative, 0.5, 1e-9);
  Particles apart;
  apart.add({{0, 0, 0}, {}, {}, 0.002, MaterialId(0)}, 1000);
  apart.add({{0.004, 0, 0}, {}, {}, 0.002, MaterialId(0)}, 1000);  // touching, not overlapping
  EXPECT_EQ(find_overlaps(apart).pairs, 0u);
}

}  // namespace
}  // namespace chutewear
