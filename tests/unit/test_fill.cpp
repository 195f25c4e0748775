// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "dem/fill.hpp"
#include "dem/neighbor_list.hpp"

namespace chutewear {
namespace {

bool inside(const ParticleSpec& s, const Box& b) {
  for (int d = 0; d < 3; ++d)
    if (s.position[d] - s.radius < b.min[d] - 1e-12 || s.position[d] + s.radius > b.max[d] + 1e-12)
      return false;
  return true;
}

std::size_t overlapping_pairs(const std::vector<ParticleSpec>& s) {
  std::vector<Vec3> x;
  std::vector<double> r;
  for (const auto& p : s) {
    x.push_back(p.position);
    r.push_back(p.radius);
  }
  return brute_force_pairs(x, r, 0.0).size();
}

TEST(Fill, LatticeFillsTheBoxWithoutOverlap) {
  LatticeFill f;
  f.box = {{0, 0, 0}, {0.06, 0.03, 0.03}};
  f.radius = 0.002;
  f.spacing = 0.006;
  f.jitter = 0.0009;
  const auto s = generate(f);
  EXPECT_EQ(s.size(), 10u * 5u * 5u);  // (0.06 − 2·0.0029)/0.006 + 1 = 10 per 6 cm
  EXPECT_EQ(overlapping_pairs(s), 0u);
  for (const auto& p : s) EXPECT_TRUE(inside(p, f.box));
  f.count = 17;
  EXPECT_EQ(generate(f).size(), 17u);
}

TEST(Fill, RandomFillIsInsideNonOverlappingAndSeeded) {
  RandomFill f;
  f.box = {{0, 0, 0}, {0.05, 0.05, 0.05}};
  f.radius_min = 0.001;
  f.radius_max = 0.002;
  f.count = 800;
  f.seed = 42;
  const auto a = generate(f);
  ASSERT_EQ(a.size(), 800u);
  EXPECT_EQ(overlapping_pairs(a), 0u);
  for (const auto& p : a) {
    EXPECT_TRUE(inside(p, f.box));
    EXPECT_GE(p.radius, 0.001);
    EXPECT_LE(p.radius, 0.002);
  }
  EXPECT_EQ(generate(f)[123].position, a[123].position);
  f.seed = 43;
  EXPECT_NE(generate(f)[123].position, a[123].position);
}

TEST(Fill, RandomFillTooFullIsAnInputError) {
  RandomFill f;
  f.box = {{0, 0, 0}, {0.01, 0.01, 0.01}};
  f.radius_min = f.radius_max = 0.002;
  f.count = 1000;
  EXPECT_THROW(generate(f), InputError);
}

// Issue 20, item 7: a lattice over a huge box is counted as a double, not allocated, and a
// count reaches only the sites it needs (an int per axis would overflow at 1e12 m).
TEST(Fill, HugeLatticeIsCountedBeforeAnythingIsPlaced) {
  LatticeFill f;
  f.box = {{0, 0, 0}, {1e12, 1e12, 1e12}};
  f.radius = 0.002;
  f.spacing = 0.004;
  EXPECT_GT(lattice_fill_size(f), 1e40);
  try {
    generate(f);
    ADD_FAILURE() << "a 1e12 m lattice was generated";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("more than 2147483647"), std::string::npos) << e.what();
  }
  f.count = 5;
  const auto s = generate(f);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_DOUBLE_EQ(s[4].position.x, 0.002 + 4 * 0.004);
}

// More sphere volume than the densest packing (π/√18 of the box) cannot fit: refused at once,
// not after 1000 × count attempts (2^31 of them here).
TEST(Fill, RandomFillBeyondTheDensestPackingIsRefusedAtOnce) {
  RandomFill f;
  f.box = {{0, 0, 0}, {0.1, 0.1, 0.1}};
  f.radius_min = f.radius_max = 0.002;
  f.count = 2147483648ull;
  try {
    generate(f);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("densest packing"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace chutewear
