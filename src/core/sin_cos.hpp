// SPDX-License-Identifier: MIT
// sin and cos of one angle at once, cheap for the small angles a body turns by in one step.
#pragma once

#include <cmath>

namespace chutewear {

struct SinCos {
  double sin = 0.0;
  double cos = 1.0;
};

/// Below |a| = 0.1 rad (what a body turns by in one time step: |ω| dt ≲ 0.07 at 1 000 rad/s
/// and the default chute's 6.6e-5 s) from the Taylor series of sin to a⁹ and of cos to a¹⁰,
/// whose truncation errors (a¹¹/11! and a¹²/12!, < 3e-19 relative) are far below the last
/// bit; below 0.008 rad (most steps' turns) to a⁵ and a⁶, a shorter chain of dependent
/// operations (truncation a⁷/7! and a⁸/8!, < 6e-17 and < 5e-22 relative, under half a unit in
/// the last place). Either is within one unit in the last place of std::sin and std::cos
/// (tests/multisphere/test_quaternion.cpp), without the library's range reduction. The
/// coefficients are products by constant reciprocals: without -ffast-math a division by a
/// constant stays a division. Otherwise the library's.
inline SinCos sin_cos(double a) {
  const double a2 = a * a;
  if (std::abs(a) < 0.008)
    return {a * (1.0 + a2 * (-1.0 / 6.0 + a2 * (1.0 / 120.0))),
            1.0 + a2 * (-0.5 + a2 * (1.0 / 24.0 - a2 * (1.0 / 720.0)))};
  if (!(std::abs(a) < 0.1)) return {std::sin(a), std::cos(a)};
  const double s =
      a *
      (1.0 + a2 * (-1.0 / 6.0 + a2 * (1.0 / 120.0 + a2 * (-1.0 / 5040.0 + a2 * (1.0 / 362880.0)))));
  const double c =
      1.0 + a2 * (-0.5 + a2 * (1.0 / 24.0 + a2 * (-1.0 / 720.0 +
                                                  a2 * (1.0 / 40320.0 - a2 * (1.0 / 3628800.0)))));
  return {s, c};
}

}  // namespace chutewear
