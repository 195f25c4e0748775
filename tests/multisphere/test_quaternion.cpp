// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "core/quaternion.hpp"
#include "core/sin_cos.hpp"

namespace chutewear {
namespace {

// Round-off only: a handful of products of unit-magnitude numbers.
constexpr double kTol = 1e-14;

void expect_near(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

Quaternion random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return normalized(Quaternion{n(rng), n(rng), n(rng), n(rng)});
}

TEST(Quaternion, AxisAngleRotatesRightHanded) {
  const Quaternion q = from_axis_angle({0.0, 0.0, 2.0}, std::numbers::pi / 2);
  expect_near(rotate(q, {1.0, 0.0, 0.0}), {0.0, 1.0, 0.0}, kTol);
  expect_near(rotate(q, {0.0, 1.0, 0.0}), {-1.0, 0.0, 0.0}, kTol);
  expect_near(rotate_inverse(q, {0.0, 1.0, 0.0}), {1.0, 0.0, 0.0}, kTol);
  EXPECT_EQ(from_axis_angle({0.0, 0.0, 0.0}, 1.0), Quaternion{});
}

TEST(Quaternion, ProductComposesAndConjugateInverts) {
  std::mt19937_64 rng(7);
  for (int n = 0; n < 100; ++n) {
    const Quaternion a = random_unit(rng), b = random_unit(rng);
    const Vec3 v{0.3, -1.2, 2.5};
    expect_near(rotate(a * b, v), rotate(a, rotate(b, v)), 10 * kTol);
    expect_near(rotate(conjugate(a), rotate(a, v)), v, 10 * kTol);
    EXPECT_NEAR(norm(a * b), 1.0, kTol);
  }
}

TEST(Quaternion, MatrixRoundTripIncludingHalfTurns) {
  std::mt19937_64 rng(11);
  std::vector<Quaternion> qs;
  for (int n = 0; n < 200; ++n) qs.push_back(random_unit(rng));
  // Half turns (w = 0) exercise the non-trace branches of Shepperd's method.
  qs.push_back({0.0, 1.0, 0.0, 0.0});
  qs.push_back({0.0, 0.0, 1.0, 0.0});
  qs.push_back({0.0, 0.0, 0.0, 1.0});
  qs.push_back(normalized(Quaternion{1e-9, 1.0, 1.0, 0.0}));
  for (const Quaternion& q : qs) {
    const Mat3 r = to_matrix(q);
    EXPECT_NEAR(determinant(r), 1.0, 10 * kTol);
    const Vec3 v{1.0, 2.0, -0.5};
    expect_near(r * v, rotate(q, v), 10 * kTol);
    const Quaternion p = from_matrix(r);
    // q and −q are the same rotation; from_matrix returns the one with w ≥ 0.
    const double s =
        (q.w < 0.0 || (q.w == 0.0 && p.w == 0.0 && dot(p.vec(), q.vec()) < 0)) ? -1.0 : 1.0;
    EXPECT_NEAR(p.w, s * q.w, 10 * kTol);
    EXPECT_NEAR(p.x, s * q.x, 10 * kTol);
    EXPECT_NEAR(p.y, s * q.y, 10 * kTol);
    EXPECT_NEAR(p.z, s * q.z, 10 * kTol);
  }
}

// Units in the last place between a and b (a, b finite, of one sign).
double ulps_apart(double a, double b) {
  return std::abs(a - b) / (std::nextafter(std::abs(b), INFINITY) - std::abs(b));
}

// The worst distance, in units in the last place, of sin_cos from the library over angles of
// either sign drawn uniformly from [lo, hi) and log-uniformly from [max(lo, 1e-12), hi).
SinCos worst_ulps(double lo, double hi, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> exponent(std::log10(std::max(lo, 1e-12)), std::log10(hi)),
      uniform(lo, hi);
  SinCos worst{0.0, 0.0};
  for (int n = 0; n < 200000; ++n) {
    double a = n % 2 == 0 ? uniform(rng) : std::pow(10.0, exponent(rng));
    if (a >= hi) continue;
    if (n % 4 < 2) a = -a;
    if (a == 0.0) continue;
    const SinCos sc = sin_cos(a);
    worst.sin = std::max(worst.sin, ulps_apart(sc.sin, std::sin(a)));
    worst.cos = std::max(worst.cos, ulps_apart(sc.cos, std::cos(a)));
  }
  return worst;
}

// Each of the two small-angle series agrees with the library to within one unit in the last
// place: the short one below 0.008 rad, the long one from there to its bound 0.1 rad, either
// sign; at and above 0.1 rad the result is the library's.
TEST(SinCos, ShortSeriesBelow0008WithinOneUlpOfTheLibrary) {
  const SinCos worst = worst_ulps(0.0, 0.008, 11);
  EXPECT_LE(worst.sin, 1.0);
  EXPECT_LE(worst.cos, 1.0);
  EXPECT_EQ(sin_cos(0.0).sin, 0.0);
  EXPECT_EQ(sin_cos(0.0).cos, 1.0);
}

TEST(SinCos, LongSeriesFrom0008To01WithinOneUlpOfTheLibraryAndItAbove) {
  const SinCos worst = worst_ulps(0.008, 0.1, 12);
  EXPECT_LE(worst.sin, 1.0);
  EXPECT_LE(worst.cos, 1.0);
  for (const double a : {0.008, -0.008, std::nextafter(0.1, 0.0), -std::nextafter(0.1, 0.0)}) {
    EXPECT_LE(ulps_apart(sin_cos(a).sin, std::sin(a)), 1.0);
    EXPECT_LE(ulps_apart(sin_cos(a).cos, std::cos(a)), 1.0);
  }
  for (const double a : {0.1, -0.1, 0.5, 3.0, -100.0}) {
    EXPECT_EQ(sin_cos(a).sin, std::sin(a));
    EXPECT_EQ(sin_cos(a).cos, std::cos(a));
  }
}

}  // namespace
}  // namespace chutewear
