// SPDX-License-Identifier: MIT
// Tests 3, 4 and 8: Coulomb sliding and Mindlin sticking of one sphere on a plane, against
// rigid-body mechanics (PHYSICS.md A4). Rolling resistance is off (NoRolling) throughout.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "normal_impact.hpp"

namespace chutewear::verification {
namespace {

// 10 µs resolves the stiffest oscillation of these contacts (tangential spring coupled with
// rotation, ω = √(3.5 St/m) ≈ 5300 rad/s) with ω·dt ≈ 0.05, ~120 steps per period.
constexpr double kDt = 1e-5;
// Restitution 0.5 damps the normal and tangential start-up transients within a few periods.
constexpr double kRestitution = 0.5;

// Slip velocity of the contact point along +x for a sphere moving along +x on the floor
// (v − ℓ ωy, ℓ the contact lever; zero when rolling without slipping).
double slip(const SphereOnFloor& s) {
  return s.world.particles.v[0].x - s.lever() * s.world.particles.omega[0].y;
}

// Test 3: a sphere thrown along the floor without spin slides, decelerating at μg while
// friction spins it up, until v − Rω = 0 at t* = 2 v0 / (7 μ g); then it rolls at 5/7 v0
// (angular momentum about the contact point is conserved). Classic result, e.g. Shapiro's
// billiard-ball problem; PHYSICS.md A4 gives the Coulomb law.
TEST(Friction, SlidingSphereEndsRollingAtFiveSevenths) {
  const ScopedThreads one_thread(1);
  constexpr double v0 = 1.0, mu = 0.3;
  SphereOnFloor s = sphere_on_floor(Interaction{kRestitution, mu, 0.0}, NoRolling{},
                                    {0, 0, -kGravity}, {v0, 0, 0}, {});
  const double t_star = 2.0 * v0 / (7.0 * mu * kGravity);
  Solver solver(s.world, SolverSettings{kDt, 0.001});
  const std::vector<Vec3>& v = s.world.particles.v;

  run_to(solver, 0.2 * t_star);
  const double v_a = v[0].x;
  run_to(solver, 0.8 * t_star);
  const double deceleration = (v_a - v[0].x) / (0.6 * t_star);
  // First zero crossing of the slip velocity, interpolated within the step.
  double t_roll = -1.0, previous = slip(s);
  while (t_roll < 0.0 && solver.time() < 2.0 * t_star) {
    solver.step();
    const double now = slip(s);
    if (now <= 0.0) t_roll = solver.time() - kDt * now / (now - previous);
    previous = now;
  }
  run_to(solver, 1.5 * t_star);
  const double v_final = v[0].x;

  record("deceleration_error", rel_error(deceleration, mu * kGravity));
  record("transition_time_error", rel_error(t_roll, t_star));
  record("final_velocity_error", rel_error(v_final, 5.0 / 7.0 * v0));
  // Sliding: the friction force is exactly μ|Fn| and Fn = mg at the static overlap; the
  // remaining error is the normal force's start-up ripple, ~1e-4. 0.5 % as for the final speed.
  EXPECT_LT(rel_error(deceleration, mu * kGravity), 5e-3) << deceleration;
  // The crossing is sharp: the Coulomb force holds until the slip vanishes and the Mindlin
  // spring only takes over after it. 1 % (the issue allows a few) covers the start-up ripple
  // of the normal force, which shifts μ|Fn| by ~1e-4.
  EXPECT_LT(rel_error(t_roll, t_star), 1e-2) << t_roll << " vs " << t_star;
  // 5/7 holds up to the lever R − δ/2 ≠ R (relative 0.3 δ/R ≈ 1e-4) and the tangential
  // oscillation left after the stick (damped below 1e-4 by 1.5 t*): the 0.5 %.
  EXPECT_LT(rel_error(v_final, 5.0 / 7.0 * v0), 5e-3) << v_final;
  EXPECT_LT(std::abs(slip(s)), 1e-3 * v0);
}

// The Coulomb law bounds the whole tangential force, |Ft| ≤ μs|Fn| (PHYSICS.md A4, EDEM: "The
// tangential force is limited by the Coulomb friction μsFn"), damping included. Returns the
// largest |Ft| / (μ|Fn|) of particle 0 on the floor z = 0 over the run, from the force of every
// evaluation, the one in the Solver's constructor included (contact force = total − weight).
double worst_coulomb_ratio(World& w, double mu, double dt, double duration) {
  Solver solver(w, SolverSettings{dt, 0.001});
  const Particles& p = w.particles;
  double worst = 0.0;
  for (;;) {
    const Vec3 contact = p.force[0] - p.mass[0] * w.gravity;
    if (contact.z != 0.0)
      worst = std::max(worst, std::hypot(contact.x, contact.y) / (mu * std::abs(contact.z)));
    if (solver.time() >= duration - 0.5 * dt) return worst;
    solver.step();
  }
}

// Exactly at the limit while sliding; 1e-9 only absorbs rounding.
constexpr double kCoulombSlack = 1e-9;

// The thrown sphere of test 3: at t = 0 its spring is still zero but it slides at v0.
TEST(Friction, TangentialForceNeverExceedsCoulombLimitWhenThrown) {
  const ScopedThreads one_thread(1);
  constexpr double mu = 0.3;
  SphereOnFloor s = sphere_on_floor(Interaction{kRestitution, mu, 0.0}, NoRolling{},
                                    {0, 0, -kGravity}, {1.0, 0, 0}, {});
  const double worst = worst_coulomb_ratio(s.world, mu, kDt, 0.05);
  record("worst_ratio_to_coulomb_limit", worst);
  EXPECT_LE(worst, 1.0 + kCoulombSlack);
}

// A damped oblique impact (e = 0.5, 45°): at the first contact steps the spring has only
// stretched by vt·dt while the dashpot already acts on the full vt.
TEST(Friction, TangentialForceNeverExceedsCoulombLimitInObliqueImpact) {
  const ScopedThreads one_thread(1);
  constexpr double mu = 0.3, v = 1.0, radius = 0.005;
  const Material steel{"steel", 7800.0, 2.1e11, 0.3};
  const double t_contact =
      hertz_impact(sphere_mass(steel.density, radius), radius, e_star(steel, steel), v).duration;
  const double dt = t_contact / 200.0;
  World w = impact_world(Partner::plane, steel, radius, steel, 0.0,
                         Interaction{kRestitution, mu, 0.0}, v, 3.0 * v * dt);
  w.particles.v[0].x = v;
  const double worst = worst_coulomb_ratio(w, mu, dt, 2.0 * t_contact);
  record("worst_ratio_to_coulomb_limit", worst);
  EXPECT_LE(worst, 1.0 + kCoulombSlack);
}

// Test 4: a sphere released from rest on an incline of angle θ (gravity tilted by θ about y,
// the floor stays z = 0). It rolls without slipping at a = 5/7 g sinθ if μ ≥ 2/7 tanθ, else it
// slides at a = g (sinθ − μ cosθ) (rigid-body mechanics with the Coulomb law of PHYSICS.md A4).
struct InclineRun {
  double acceleration = 0.0;  ///< along the incline, measured between 20 and 100 ms [m/s²]
  double slip_ratio = 0.0;    ///< slip velocity / velocity at the end
};

InclineRun run_incline(double theta, double mu) {
  const ScopedThreads one_thread(1);
  const Vec3 g{kGravity * std::sin(theta), 0.0, -kGravity * std::cos(theta)};
  SphereOnFloor s = sphere_on_floor(Interaction{kRestitution, mu, 0.0}, NoRolling{}, g, {}, {});
  Solver solver(s.world, SolverSettings{kDt, 0.001});
  // Start after the tangential spring has loaded (20 ms ≈ 20 damped periods).
  run_to(solver, 0.02);
  const double v_a = s.world.particles.v[0].x;
  run_to(solver, 0.1);
  const double v_b = s.world.particles.v[0].x;
  return {(v_b - v_a) / 0.08, slip(s) / v_b};
}

// Acceleration to 0.5 %: the contact forces are exact in equilibrium; what is left is the
// damped start-up ripple and the lever R − δ/2 (≈ 1e-4 relative). Same bound as test 3.
constexpr double kInclineTolerance = 5e-3;
constexpr double kTheta = 20.0 * std::numbers::pi / 180.0;  // 2/7 tanθ = 0.104

TEST(Friction, InclineRollsWithoutSlipWhenFrictionSuffices) {
  const InclineRun r = run_incline(kTheta, 0.5);
  const double expected = 5.0 / 7.0 * kGravity * std::sin(kTheta);
  record("rolling_acceleration_error", rel_error(r.acceleration, expected));
  EXPECT_LT(rel_error(r.acceleration, expected), kInclineTolerance) << r.acceleration;
  // Rolling: the contact point only creeps through the stuck spring's oscillation.
  EXPECT_LT(std::abs(r.slip_ratio), 1e-3);
}

TEST(Friction, InclineSlidesWhenFrictionIsTooLow) {
  constexpr double mu = 0.05;
  const InclineRun r = run_incline(kTheta, mu);
  const double expected = kGravity * (std::sin(kTheta) - mu * std::cos(kTheta));
  record("sliding_acceleration_error", rel_error(r.acceleration, expected));
  EXPECT_LT(rel_error(r.acceleration, expected), kInclineTolerance) << r.acceleration;
  // Sliding: slip grows as (a − ℓα) t, here ≈ 0.6 of the velocity.
  EXPECT_GT(r.slip_ratio, 0.5);
}

// The restitutions of the impact tests below: elastic, and the paper's own (coal 0.2, soybean
// and corn 0.1) with 0.5 between. Below e = 1 the damped normal force must never pull, else the
// Coulomb cap μ|Fn| acts through the tensile end and Jt exceeds μ Jn (7 % at e = 0.5, 28 % at
// e = 0.1 with the EDEM dashpot, issue 20).
constexpr std::array kImpactRestitutions{1.0, 0.5, 0.2, 0.1};

// Gross sliding between two spheres (the pair path of the kernel: levers, torques on both).
// Two equal spheres meet head on along x while sphere 0 spins about z at ω0, so its surface
// slides along y at R ω0 over sphere 1 (spin instead of an oblique approach keeps the line of
// centres along x). If R ω0 > 3.5 μ (1 + e) vn the contact slides throughout, so the
// tangential impulse is Jt = μ Jn, the centres gain ∓Jt/m along y, and both spins change by
// −R Jt / I (the same sense, like meshing gears): the impulse form of the Coulomb law
// (PHYSICS.md A4; the gross-sliding regime of Chung & Ooi 2011).
TEST(Friction, SpinningSphereImpactSlidesWithImpulseRatioMu) {
  const ScopedThreads one_thread(1);
  constexpr double mu = 0.1, vn = 1.0, radius = 0.005, omega0 = 400.0;  // R ω0 = 2 vn
  const Material steel{"steel", 7800.0, 2.1e11, 0.3};
  const double mass = sphere_mass(steel.density, radius);
  const double inertia = 0.4 * mass * radius * radius;
  const double dt =
      hertz_impact(0.5 * mass, 0.5 * radius, e_star(steel, steel), vn).duration / 1000.0;
  double worst = 0.0;
  for (double e : kImpactRestitutions) {
    SCOPED_TRACE(testing::Message() << "e = " << e);
    World w = impact_world(Partner::sphere, steel, radius, steel, radius, Interaction{e, mu, 0.0},
                           vn, 3.0 * vn * dt);
    w.particles.omega[0] = {0, 0, omega0};
    const ImpactRecord r = run_impact(Partner::sphere, w, dt, 3000);
    ASSERT_TRUE(r.completed);
    const Particles& p = w.particles;
    const double j_n = mass * (0.5 * vn - p.v[0].x);  // normal impulse on sphere 0 (along −x)
    const double j_t = -mass * p.v[0].y;              // tangential impulse on 0 (along −y)
    const double spin_change = -radius * j_t / inertia;
    worst = std::max(worst, rel_error(j_t / j_n, mu));
    // Jt/Jn is exact while sliding; the friction-driven drift of the centres along y tilts the
    // normal by ≤ 3e-4 rad, which mixes ≤ 0.2 % of Jn·θ into Jt: 0.5 % as for the other sliding
    // checks. The spins use the lever R − δ/2 (δmax/R ≈ 2e-3), ≈ 1e-3 short of R: also 0.5 %.
    EXPECT_LT(rel_error(j_t / j_n, mu), 5e-3) << j_t / j_n;
    EXPECT_LT(rel_error(p.v[1].y, j_t / mass), 5e-3) << "momentum along y";
    EXPECT_LT(rel_error(p.omega[0].z - omega0, spin_change), 5e-3) << p.omega[0].z;
    EXPECT_LT(rel_error(p.omega[1].z, spin_change), 5e-3) << p.omega[1].z;
    // Still sliding at the end: sphere 0's surface keeps moving along +y relative to sphere 1.
    EXPECT_GT(radius * (p.omega[0].z + p.omega[1].z) - (p.v[1].y - p.v[0].y), 0.0);
    // Normal part unaffected by friction: e vn, to the restitution tests' 1 %.
    EXPECT_LT(rel_error(r.speed_after, e * vn), 1e-2) << r.speed_after;
  }
  record("worst_impulse_ratio_error", worst);
}

// A sphere hits the floor head on while spinning backwards (its surface slides at R ω0 > 3.5
// μ (1 + e) vn, so it slides throughout): Jt = μ Jn exactly, as above, now on the wall path.
// The normal stays +z, so nothing but the cap's force enters the ratio. 0.5 % (the issue's).
TEST(Friction, BackspinImpactOnFloorSlidesWithImpulseRatioMu) {
  const ScopedThreads one_thread(1);
  constexpr double mu = 0.3, vn = 1.0, radius = 0.005, omega0 = 600.0;  // R ω0 = 3 vn
  const Material steel{"steel", 7800.0, 2.1e11, 0.3};
  const double mass = sphere_mass(steel.density, radius);
  const double dt = hertz_impact(mass, radius, e_star(steel, steel), vn).duration / 1000.0;
  double worst = 0.0;
  for (double e : kImpactRestitutions) {
    SCOPED_TRACE(testing::Message() << "e = " << e);
    World w = impact_world(Partner::plane, steel, radius, steel, 0.0, Interaction{e, mu, 0.0}, vn,
                           3.0 * vn * dt);
    w.particles.omega[0] = {0, omega0, 0};  // the contact point (−R z) moves along −x
    const ImpactRecord r = run_impact(Partner::plane, w, dt, 3000);
    ASSERT_TRUE(r.completed);
    const Particles& p = w.particles;
    const double j_n = mass * (p.v[0].z + vn);
    const double j_t = mass * p.v[0].x;  // friction pushes the sphere along +x
    record(e == 1.0   ? "impulse_ratio_e1"
           : e == 0.5 ? "impulse_ratio_e05"
           : e == 0.2 ? "impulse_ratio_e02"
                      : "impulse_ratio_e01",
           j_t / (mu * j_n));
    worst = std::max(worst, rel_error(j_t / j_n, mu));
    EXPECT_LT(rel_error(j_t / j_n, mu), 5e-3) << "Jt / (μ Jn) = " << j_t / (mu * j_n);
    EXPECT_GT(radius * p.omega[0].y - p.v[0].x, 0.0) << "no longer sliding";
  }
  record("worst_impulse_ratio_error", worst);
}

// Test 8: Mindlin spring below the Coulomb limit. The sphere's rotation is locked (zero inverse
// inertia), so it is a block with a Hertzian foot, and a horizontal body force F (gravity
// tilted) is carried by the tangential spring alone. Below μmg it must settle at the spring's
// static stretch F / St with St = 8 G* √(R δ) (PHYSICS.md A4); above μmg it must slide at
// (F − μmg)/m.
struct PushRun {
  SphereOnFloor sphere;
  double max_displacement = 0.0;  ///< m
  double v_sample = 0.0;          ///< velocity at the sample time [m/s]
};

PushRun push(double force_ratio, double mu, double t_sample, double duration) {
  PushRun r{sphere_on_floor(Interaction{kRestitution, mu, 0.0}, NoRolling{},
                            {force_ratio * mu * kGravity, 0, -kGravity}, {}, {}),
            0.0, 0.0};
  Particles& p = r.sphere.world.particles;
  p.inv_inertia[0] = 0.0;
  Solver solver(r.sphere.world, SolverSettings{kDt, 0.001});
  run_to(solver, t_sample);
  r.v_sample = p.v[0].x;
  while (solver.time() < duration - 0.5 * kDt) {
    solver.step();
    r.max_displacement = std::max(r.max_displacement, std::abs(p.x[0].x));
  }
  return r;
}

TEST(Mindlin, PushBelowCoulombLimitSticksAtSpringStretch) {
  const ScopedThreads one_thread(1);
  constexpr double mu = 0.5, ratio = 0.5;
  // 50 ms is ~20 periods of the stuck spring with damping ratio ≈ 0.2: the transient decays
  // by e^{-28}.
  const PushRun r = push(ratio, mu, 0.0, 0.05);
  const SphereOnFloor& s = r.sphere;
  const double stretch =
      ratio * mu * s.mass * kGravity / (8.0 * s.g_eff * std::sqrt(s.radius * s.overlap));
  const double x = s.world.particles.x[0].x;
  record("stretch_error", rel_error(x, stretch));
  record("overshoot", r.max_displacement / stretch);
  // The stretch is exact at equilibrium (the spring's history is the displacement itself);
  // 1e-3 covers the decayed transient and rounding, and catches a wrong G* (≥ 10 % off).
  EXPECT_LT(rel_error(x, stretch), 1e-3) << x << " vs " << stretch;
  // Stuck: the step response of the damped spring overshoots by less than 2× (1.53× at ζ=0.2);
  // the stretch itself is 1e-6 of the radius.
  EXPECT_LT(r.max_displacement, 2.0 * stretch);
  EXPECT_LT(std::abs(s.world.particles.v[0].x), 1e-9);
}

TEST(Mindlin, PushAboveCoulombLimitSlides) {
  const ScopedThreads one_thread(1);
  constexpr double mu = 0.5, ratio = 1.5;
  // Measured from 10 ms on, after the spring has loaded up to the limit.
  const PushRun r = push(ratio, mu, 0.01, 0.05);
  const double a = (r.sphere.world.particles.v[0].x - r.v_sample) / 0.04;
  const double expected = (ratio - 1.0) * mu * kGravity;  // (F − μmg)/m
  record("sliding_acceleration_error", rel_error(a, expected));
  // Sliding: the friction force is μ|Fn| exactly; 0.5 % as in tests 3 and 4.
  EXPECT_LT(rel_error(a, expected), 5e-3) << a;
}

// A contact that exists at t = 0 anchors its Mindlin spring where the sphere starts. Given a
// small tangential kick (far below sliding: St·v/ω ≈ 0.06 μmg) and no push, the damped spring
// must bring it back to that anchor: its stretch is the displacement since contact start.
TEST(Mindlin, StuckSphereReturnsToItsAnchor) {
  const ScopedThreads one_thread(1);
  constexpr double kick = 1e-4;  // m/s
  SphereOnFloor s = sphere_on_floor(Interaction{kRestitution, 0.5, 0.0}, NoRolling{},
                                    {0, 0, -kGravity}, {kick, 0, 0}, {});
  s.world.particles.inv_inertia[0] = 0.0;
  Solver solver(s.world, SolverSettings{kDt, 0.001});
  run_to(solver, 0.05);  // the transient decays by e^{-28}, as above
  const double amplitude =
      kick / std::sqrt(8.0 * s.g_eff * std::sqrt(s.radius * s.overlap) / s.mass);  // v/ω
  const double x = s.world.particles.x[0].x;
  record("offset_over_amplitude", x / amplitude);
  // 1e-3 of the oscillation amplitude: far above rounding, far below the one-step offset
  // ω·dt ≈ 3 % that an extra history increment at t = 0 would leave.
  EXPECT_LT(std::abs(x), 1e-3 * amplitude) << "rest offset " << x << " m";
}

}  // namespace
}  // namespace chutewear::verification
