// SPDX-License-Identifier: MIT
// closest_point_on_triangle against brute-force sampling of the triangle, and its regions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/closest_point.hpp"

namespace chutewear {
namespace {

Vec3 random_point(std::mt19937_64& rng, double half) {
  std::uniform_real_distribution<double> u(-half, half);
  return {u(rng), u(rng), u(rng)};
}

// Distance from p to the triangle, by sampling it on a barycentric grid of n subdivisions.
double sampled_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, int n) {
  double best = INFINITY;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; i + j <= n; ++j) {
      const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
      best = std::min(best, norm(a + u * (b - a) + v * (c - a) - p));
    }
  }
  return best;
}

TEST(ClosestPoint, MatchesBruteForceSamplingOnRandomPoints) {
  std::mt19937_64 rng(12345);
  constexpr int kSamples = 80;
  int by_region[7] = {};
  for (int trial = 0; trial < 150; ++trial) {
    Vec3 a, b, c;
    do {
      a = random_point(rng, 1.0);
      b = random_point(rng, 1.0);
      c = random_point(rng, 1.0);
    } while (norm(cross(b - a, c - a)) < 0.2);
    const double longest = std::max({norm(b - a), norm(c - b), norm(a - c)});
    const Vec3 n = cross(b - a, c - a) / norm(cross(b - a, c - a));
    for (int q = 0; q < 40; ++q) {
      const Vec3 p = random_point(rng, 2.0);
      const ClosestPoint cp = closest_point_on_triangle(p, a, b, c);
      const double d = norm(p - cp.point);
      // No sample of the triangle is closer; the best sample is within the grid spacing.
      const double sampled = sampled_distance(p, a, b, c, kSamples);
      EXPECT_LE(d, sampled + 1e-12);
      EXPECT_GE(d, sampled - longest / kSamples);
      // The barycentric coordinates reproduce the point and lie in the triangle.
      const auto& w = cp.barycentric;
      EXPECT_NEAR(w[0] + w[1] + w[2], 1.0, 1e-12);
      for (double wi : w) EXPECT_GE(wi, -1e-12);
      const Vec3 rebuilt = w[0] * a + w[1] * b + w[2] * c;
      EXPECT_NEAR(norm(rebuilt - cp.point), 0.0, 1e-12);
      // Each region's optimality condition, checked independently of the algorithm.
      const Vec3 corner[3] = {a, b, c};
      const Vec3 r = p - cp.point;
      ++by_region[static_cast<int>(cp.region)];
      switch (cp.region) {
        case TriangleRegion::face:
          EXPECT_LT(norm(cross(r, n)), 1e-12);
          for (double wi : w) EXPECT_GT(wi, 0.0);
          break;
        case TriangleRegion::edge0:
        case TriangleRegion::edge1:
        case TriangleRegion::edge2: {
          const int k = static_cast<int>(cp.region) - 1;
          const Vec3 e = corner[(k + 1) % 3] - corner[k];
          EXPECT_NEAR(dot(r, e), 0.0, 1e-12);
          EXPECT_NEAR(w[(k + 2) % 3], 0.0, 1e-15);
          // p lies outside the edge (away from the opposite vertex).
          const Vec3 inward = cross(n, e);
          EXPECT_LE(dot(r, inward), 1e-12);
          break;
        }
        default: {
          const int j = static_cast<int>(cp.region) - 4;
          EXPECT_EQ(w[j], 1.0);
          EXPECT_LE(dot(r, corner[(j + 1) % 3] - corner[j]), 1e-12);
          EXPECT_LE(dot(r, corner[(j + 2) % 3] - corner[j]), 1e-12);
        }
      }
    }
  }
  // The random points visit every region.
  for (int count : by_region) EXPECT_GT(count, 0);
}

TEST(ClosestPoint, KnownRegionsOfTheUnitTriangle) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  struct Case {
    Vec3 p;
    TriangleRegion region;
    Vec3 point;
  };
  const Case cases[] = {
      {{0.2, 0.2, 1.0}, TriangleRegion::face, {0.2, 0.2, 0}},
      {{0.5, -1.0, 0.3}, TriangleRegion::edge0, {0.5, 0, 0}},
      {{1.0, 1.0, -2.0}, TriangleRegion::edge1, {0.5, 0.5, 0}},
      {{-1.0, 0.25, 0.0}, TriangleRegion::edge2, {0, 0.25, 0}},
      {{-1.0, -1.0, 0.5}, TriangleRegion::vertex0, a},
      {{2.0, -0.5, 0.0}, TriangleRegion::vertex1, b},
      {{-0.5, 3.0, 1.0}, TriangleRegion::vertex2, c},
  };
  for (const Case& k : cases) {
    const ClosestPoint cp = closest_point_on_triangle(k.p, a, b, c);
    EXPECT_EQ(cp.region, k.region);
    EXPECT_NEAR(norm(cp.point - k.point), 0.0, 1e-15);
  }
}

}  // namespace
}  // namespace chutewear
