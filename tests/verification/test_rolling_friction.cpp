// SPDX-License-Identifier: MIT
// Test 5: rolling friction on a level floor. A torque μr m g R opposing the rotation together
// with the no-slip constraint (m a = F, I α = −R F − τ, a = R α, I = 2/5 m R²) gives a constant
// deceleration a = (5/7) μr g, so a sphere rolling at v0 stops at t = v0 / a (PHYSICS.md A5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "verification_support.hpp"

namespace chutewear::verification {
namespace {

// As in the friction tests: ~120 steps per period of the stiffest (tangential) oscillation.
constexpr double kDt = 1e-5;
constexpr double kV0 = 0.2;   // m/s
constexpr double kMuR = 0.1;  // the needed friction force (5/7 μr m g) stays below μs m g
constexpr double kMuS = 0.5;
const double kDeceleration = 5.0 / 7.0 * kMuR * kGravity;
const double kStopTime = kV0 / kDeceleration;  // 0.285 s

// Deceleration to 0.5 %: the torque is exactly μr Fn ℓ at Fn = mg, and the lever ℓ = R − δ/2
// changes 5/7 by only ~1e-4; the rest is the damped start-up ripple.
constexpr double kDecelerationTolerance = 5e-3;

// A sphere rolling without slip along +x (ωy = v0 / ℓ) under rolling model `rolling`.
SphereOnFloor rolling_sphere(const RollingModel& rolling) {
  SphereOnFloor s =
      sphere_on_floor(Interaction{0.5, kMuS, kMuR}, rolling, {0, 0, -kGravity}, {kV0, 0, 0}, {});
  s.world.particles.omega[0] = {0, kV0 / s.lever(), 0};
  return s;
}

// Deceleration between 20 % and 80 % of the stopping time.
double measured_deceleration(SphereOnFloor& s, Solver& solver) {
  run_to(solver, 0.2 * kStopTime);
  const double v_a = s.world.particles.v[0].x;
  run_to(solver, 0.8 * kStopTime);
  return (v_a - s.world.particles.v[0].x) / (0.6 * kStopTime);
}

TEST(RollingFriction, ConstantTorqueDeceleratesAtFiveSeventhsMuRGAndStops) {
  const ScopedThreads one_thread(1);
  SphereOnFloor s = rolling_sphere(ConstantTorqueRolling{});
  Solver solver(s.world, SolverSettings{kDt, 0.001});
  const double a = measured_deceleration(s, solver);
  record("deceleration_error", rel_error(a, kDeceleration));
  EXPECT_LT(rel_error(a, kDeceleration), kDecelerationTolerance) << a;

  // Stopping time: first zero crossing of v, interpolated within the step.
  const std::vector<Vec3>& v = s.world.particles.v;
  double t_stop = -1.0, previous = v[0].x;
  while (t_stop < 0.0 && solver.time() < 2.0 * kStopTime) {
    solver.step();
    if (v[0].x <= 0.0) t_stop = solver.time() - kDt * v[0].x / (v[0].x - previous);
    previous = v[0].x;
  }
  record("stop_time_error", rel_error(t_stop, kStopTime));
  // Linear deceleration to zero: the error of t_stop equals that of a; the 3 % of the issue
  // ("a few %") is far above the 0.5 % checked for a.
  EXPECT_LT(rel_error(t_stop, kStopTime), 3e-2) << t_stop << " vs " << kStopTime;

  // Stopped: the release of the tangential spring that carried the braking force (ξ = m a/St)
  // rings down with damping ratio ≈ 0.2 in ~1 ms, so 5 % of t_stop (14 ms) later only the
  // constant torque's flipping of ω every step is left (PHYSICS.md A5 practical note), a
  // jitter of ~R·2.5 μr g dt/R ≈ 2.5e-5 m/s; 1e-3 v0 (2e-4 m/s) bounds it with margin.
  run_to(solver, 1.05 * kStopTime);
  double v_max = 0.0;
  while (solver.time() < 1.3 * kStopTime) {
    solver.step();
    v_max = std::max(v_max, std::abs(v[0].x));
  }
  record("residual_speed_over_v0", v_max / kV0);
  EXPECT_LT(v_max, 1e-3 * kV0);
}

TEST(RollingFriction, EpsdMobilisedDeceleratesAtFiveSeventhsMuRGThenRests) {
  const ScopedThreads one_thread(1);
  // Fully mobilised EPSD spring: |M| = μr R* |Fn|, the same torque as the constant model. It
  // mobilises within a rotation of δ/(2.25 μr R) ≈ 1.4 mrad, i.e. in ~4 steps at ω0 = 40 rad/s.
  SphereOnFloor s = rolling_sphere(EpsdRolling{});
  Solver solver(s.world, SolverSettings{kDt, 0.001});
  const double a = measured_deceleration(s, solver);
  record("deceleration_error", rel_error(a, kDeceleration));
  EXPECT_LT(rel_error(a, kDeceleration), kDecelerationTolerance) << a;

  // Unlike the constant torque, the EPSD spring lets the sphere come to rest: after the stop
  // it rocks on the rolling spring with damping (η_r = 0.3), the speed shrinking ~3× per
  // 10 ms, so by 1.5 t_stop it is ~1e-8 v0. 1e-6 v0 lies well below the constant-torque
  // jitter (~1e-5 v0) and well above the decayed rocking.
  run_to(solver, 1.5 * kStopTime);
  const double v_rest = std::abs(s.world.particles.v[0].x);
  record("residual_speed_over_v0", v_rest / kV0);
  EXPECT_LT(v_rest, 1e-6 * kV0);
}

}  // namespace
}  // namespace chutewear::verification
