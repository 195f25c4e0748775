// SPDX-License-Identifier: MIT
// Shared by the scaled-clump tests: a template by name, and "b is a scaled by s".
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "io/case.hpp"

namespace chutewear::test {

inline const ClumpTemplate& named_template(const Case& c, const std::string& name) {
  for (const ClumpTemplate& t : c.world.clump_templates)
    if (t.name == name) return t;
  throw std::runtime_error("no clump template " + name);
}

/// b is a scaled by s: every sub-sphere, every length × s, volume × s³, moments × s⁵. The scaled
/// values are products of a few doubles, so the ratios hold to a few ulps (1e-14 relative).
inline void expect_scaled(const ClumpTemplate& a, const ClumpTemplate& b, double s) {
  constexpr double tol = 1e-14;
  ASSERT_EQ(a.spheres.size(), b.spheres.size());
  for (std::size_t i = 0; i < a.spheres.size(); ++i) {
    EXPECT_NEAR(b.spheres[i].radius, s * a.spheres[i].radius, tol * s * a.spheres[i].radius);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(b.spheres[i].centre[k], s * a.spheres[i].centre[k], tol * s * a.bounding_radius);
  }
  EXPECT_NEAR(b.volume / (s * s * s * a.volume), 1.0, tol);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(b.principal_moments[k] / (std::pow(s, 5) * a.principal_moments[k]), 1.0, tol);
  EXPECT_NEAR(b.bounding_radius / (s * a.bounding_radius), 1.0, tol);
  EXPECT_NEAR(b.equivalent_diameter / (s * a.equivalent_diameter), 1.0, tol);
  EXPECT_NEAR(b.max_length / (s * a.max_length), 1.0, tol);
  EXPECT_NEAR(b.min_sub_radius / (s * a.min_sub_radius), 1.0, tol);
}

}  // namespace chutewear::test
