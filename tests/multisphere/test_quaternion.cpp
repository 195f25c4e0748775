// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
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

// The small-angle series agree with the library to within one unit in the last place, over
// angles from 1e-12 rad to the series' bound 0.1 rad of either sign; above it they are the
// library's.
TEST(SinCos, WithinOneUlpOfTheLibraryAndItAboveTheSeriesBound) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> exponent(-12.0, -1.0), uniform(-0.1, 0.1);
  double worst_sin = 0.0, worst_cos = 0.0;
  for (int n = 0; n < 200000; ++n) {
    double a = n % 2 == 0 ? uniform(rng) : std::pow(10.0, exponent(rng));
    if (n % 4 == 1) a = -a;
    if (a == 0.0) continue;
    const SinCos sc = sin_cos(a);
    worst_sin = std::max(worst_sin, ulps_apart(sc.sin, std::sin(a)));
    worst_cos = std::max(worst_cos, ulps_apart(sc.cos, std::cos(a)));
  }
  EXPECT_LE(worst_sin, 1.0);
  EXPECT_LE(worst_cos, 1.0);
  EXPECT_EQ(sin_cos(0.0).sin, 0.0);
  EXPECT_EQ(sin_cos(0.0).cos, 1.0);
  for (const double a : {0.1, -0.1, 0.5, 3.0, -100.0}) {
    EXPECT_EQ(sin_cos(a).sin, std::sin(a));
    EXPECT_EQ(sin_cos(a).cos, std::cos(a));
  }
}

}  // namespace
}  // namespace chutewear
