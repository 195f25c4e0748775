// SPDX-License-Identifier: MIT
#include "dem/hertz_damping.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace chutewear {
namespace {

/// Scaled overlap x = δ/δ0 and its rate x' = vn/v0 (x' > 0 approaching).
struct Scaled {
  double x = 0.0;
  double v = 0.0;
};

/// The scaled equation of no_tension_restitution, a = 2ζ √(15/8). The overlap is floored at 0
/// for the stages of the last step, which may end just past separation.
Scaled rate(const Scaled& s, double a) {
  const double x = std::max(s.x, 0.0);
  const double push = 1.25 * x * std::sqrt(x) + a * std::sqrt(std::sqrt(x)) * s.v;
  return {s.v, -std::max(push, 0.0)};
}

Scaled rk4_step(const Scaled& s, double h, double a) {
  const Scaled k1 = rate(s, a);
  const Scaled k2 = rate({s.x + 0.5 * h * k1.x, s.v + 0.5 * h * k1.v}, a);
  const Scaled k3 = rate({s.x + 0.5 * h * k2.x, s.v + 0.5 * h * k2.v}, a);
  const Scaled k4 = rate({s.x + h * k3.x, s.v + h * k3.v}, a);
  return {s.x + h / 6.0 * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x),
          s.v + h / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v)};
}

constexpr double kStepTolerance = 1e-13;  // local error of one step in x and x' (both O(1))
constexpr int kMaxSteps = 1000000;

}  // namespace

double no_tension_restitution(double zeta) {
  if (!(zeta >= 0.0)) throw std::invalid_argument("no_tension_restitution: ζ must be ≥ 0");
  if (zeta == 0.0) return 1.0;  // elastic: the force is 5/4 x^{3/2} ≥ 0 and conserves energy
  const double a = 2.0 * zeta * std::sqrt(15.0 / 8.0);
  // x^{1/4} is not smooth at x = 0, so start from the series of the first instants instead:
  // x'' ≈ −a t^{1/4} gives x' = 1 − 4/5 a t^{5/4}, x = t − 16/45 a t^{9/4}; the terms left out
  // (t^{5/2}, a² t^{5/2}) are ~1e-20 at t0 = 1e-8.
  const double t0 = 1e-8;
  Scaled s{t0 - 16.0 / 45.0 * a * std::pow(t0, 2.25), 1.0 - 0.8 * a * std::pow(t0, 1.25)};
  double h = t0;
  // Until the overlap closes. Once the clamped force has vanished it stays 0 (the dashpot then
  // outgrows the spring as x falls at constant x' < 0), so x' is the rebound speed from there.
  for (int steps = 0; s.x > 0.0; ++steps) {
    if (steps > kMaxSteps) throw std::runtime_error("no_tension_restitution: no convergence");
    const Scaled full = rk4_step(s, h, a);
    const Scaled half = rk4_step(rk4_step(s, 0.5 * h, a), 0.5 * h, a);
    // Step doubling: the two results differ by 15/16 of the full step's error (RK4, order 4).
    const double error = std::max(std::abs(full.x - half.x), std::abs(full.v - half.v)) / 15.0;
    const double scale = error > 0.0 ? 0.9 * std::pow(kStepTolerance / error, 0.2) : 4.0;
    if (error > kStepTolerance) {
      h *= std::max(scale, 0.2);
      continue;
    }
    s = half;
    h *= std::min(scale, 4.0);
  }
  return -s.v;
}

double no_tension_damping_ratio(double restitution) {
  if (!(restitution > 0.0 && restitution <= 1.0))
    throw std::invalid_argument("no_tension_damping_ratio: e = " + std::to_string(restitution) +
                                " is not in (0, 1]");
  if (restitution == 1.0) return 0.0;
  // e(ζ) − e falls monotonically from 1 − e at ζ = 0: bracket the root by doubling, then
  // regula falsi with the Illinois modification (no end point sticks).
  double lo = 0.0, f_lo = 1.0 - restitution;
  double hi = 1.0, f_hi = no_tension_restitution(hi) - restitution;
  while (f_hi > 0.0) {
    lo = hi;
    f_lo = f_hi;
    hi *= 2.0;
    f_hi = no_tension_restitution(hi) - restitution;
  }
  constexpr double kTolerance = 1e-10;
  int side = 0;
  for (int k = 0; k < 200; ++k) {
    const double mid = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    const double f = no_tension_restitution(mid) - restitution;
    if (std::abs(f) < kTolerance || hi - lo < 1e-15 * hi) return mid;
    if (f > 0.0) {
      lo = mid;
      f_lo = f;
      if (side == +1) f_hi *= 0.5;
      side = +1;
    } else {
      hi = mid;
      f_hi = f;
      if (side == -1) f_lo *= 0.5;
      side = -1;
    }
  }
  throw std::runtime_error("no_tension_damping_ratio: no convergence at e = " +
                           std::to_string(restitution));
}

}  // namespace chutewear
