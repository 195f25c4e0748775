// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/hertz_damping.hpp"
#include "dem/material.hpp"

namespace chutewear {
namespace {

TEST(Materials, EffectiveModuliMatchHandComputedValues) {
  // Two different materials; PHYSICS.md A1 formulas evaluated by hand.
  const Material a{"a", 1000.0, 2.6e6, 0.3};
  const Material b{"b", 7800.0, 2.0e11, 0.25};
  const double e_expected = 1.0 / ((1 - 0.09) / 2.6e6 + (1 - 0.0625) / 2.0e11);
  const double ga = 2.6e6 / 2.6, gb = 2.0e11 / 2.5;
  const double g_expected = 1.0 / ((2 - 0.3) / ga + (2 - 0.25) / gb);
  EXPECT_DOUBLE_EQ(effective_youngs_modulus(a, b), e_expected);
  EXPECT_DOUBLE_EQ(effective_shear_modulus(a, b), g_expected);
  // Same material: E* = E / (2 (1 − ν²)), G* = G / (2 (2 − ν)).
  EXPECT_DOUBLE_EQ(effective_youngs_modulus(a, a), 2.6e6 / (2 * 0.91));
  EXPECT_NEAR(effective_shear_modulus(a, a), 1e6 / (2 * 1.7), 1e-6);
}

TEST(Materials, DampingRatioFromRestitution) {
  EXPECT_EQ(damping_ratio_from_restitution(1.0), 0.0);
  const double ln = std::log(0.5);
  EXPECT_DOUBLE_EQ(damping_ratio_from_restitution(0.5),
                   ln / std::sqrt(ln * ln + std::numbers::pi * std::numbers::pi));
  EXPECT_LT(damping_ratio_from_restitution(0.2), damping_ratio_from_restitution(0.8));
}

TEST(Materials, TableKeepsPairsSymmetricAndGrows) {
  MaterialTable t;
  const MaterialId glass = t.add({"glass", 2500, 5e6, 0.25});
  const MaterialId steel = t.add({"steel", 7800, 2e11, 0.3});
  t.set_interaction(glass, steel, {0.6, 0.4, 0.02});
  const MaterialId rubber = t.add({"rubber", 1100, 1e7, 0.45});  // growing keeps old pairs
  EXPECT_TRUE(t.has_interaction(steel, glass));
  EXPECT_FALSE(t.has_interaction(glass, glass));
  EXPECT_FALSE(t.has_interaction(rubber, steel));
  EXPECT_EQ(t.pair(steel, glass).mu_s, 0.4);
  EXPECT_EQ(t.pair(glass, steel).mu_r, 0.02);
  // Each pair solves for its no-tension ζ once, when it is set (hertz_damping.hpp).
  EXPECT_EQ(t.pair(steel, glass).no_tension_damping, no_tension_damping_ratio(0.6));
  EXPECT_EQ(t.find("steel"), steel);
  EXPECT_FALSE(t.find("wood").has_value());
}

}  // namespace
}  // namespace chutewear
