// SPDX-License-Identifier: MIT
// Test 2: normal restitution. The default no-tension damping (Fn ≥ 0, ζ solved for e,
// hertz_damping.hpp) and the β/√(5/6) law of EDEM (`edem`, the force may turn tensile) both
// reproduce the input restitution at every speed; the β law clamped at zero (`edem_clamped`)
// gives a higher one (PHYSICS.md A3, C3).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "normal_impact.hpp"

namespace chutewear::verification {
namespace {

// PHYSICS.md A3's Al-oxide sphere (R = 2.5 mm, E = 380 GPa, ν = 0.23, ρ = 4000) on a rigid
// plane, emulated as LIGGGHTS' Chung & Ooi inputs do: a plane of the same ν and twice the E,
// so that E* = E/(1 − ν²).
const Material kAlOxide{"al_oxide", 4000.0, 3.8e11, 0.23};
const Material kRigidPlane{"rigid_plane", 4000.0, 7.6e11, 0.23};
constexpr double kRadius = 0.0025;
constexpr double kSmallRadius = 0.0015;

constexpr std::array kRestitutions{0.2, 0.4, 0.6, 0.8, 0.95};
constexpr std::array kSpeeds{0.5, 2.0, 5.0};
// 500 steps per elastic contact time (the damped contact lasts up to 1.3× longer).
constexpr int kStepsPerContact = 500;

// With tension allowed the law is exact in continuous time and speed-independent (the Hertz
// dashpot √Sn ∝ δ^{1/4} makes the impact scale-free), so the measured error is the velocity
// Verlet one with a half-step-lagged damping velocity, O(dt/t_c) ≈ 2e-3 at most. The issue's
// 1 % keeps a 5× margin; a wrong β (e.g. without √(5/6)) is off by > 5 %.
constexpr double kTensionTolerance = 1e-2;

// PHYSICS.md A3 table, clamped force (e_in → e_out), from an independent 1-D integration.
struct ClampedCase {
  double e_in, e_out;
};
constexpr std::array kClamped{ClampedCase{0.2, 0.3249}, ClampedCase{0.4, 0.4720},
                              ClampedCase{0.6, 0.6323}, ClampedCase{0.8, 0.8081}};
// The table is given to 4 digits and our step adds ≤ 2e-3; 1 % separates each table value
// from its input by at least 2 tolerances for e ≤ 0.6 and tests the clamp's direction at 0.8.
constexpr double kClampedTolerance = 1e-2;

// The impact of `partner` at restitution e and speed v under `options`; the record of it.
ImpactRecord impact(Partner partner, double e, double v, const ContactOptions& options) {
  const double m0 = sphere_mass(kAlOxide.density, kRadius);
  const double m1 = sphere_mass(kAlOxide.density, kSmallRadius);
  const Material& other = partner == Partner::plane ? kRigidPlane : kAlOxide;
  const double m_eff = partner == Partner::plane ? m0 : m0 * m1 / (m0 + m1);
  const double r_eff =
      partner == Partner::plane ? kRadius : kRadius * kSmallRadius / (kRadius + kSmallRadius);
  const double dt =
      hertz_impact(m_eff, r_eff, e_star(kAlOxide, other), v).duration / kStepsPerContact;
  World w = impact_world(partner, kAlOxide, kRadius, other, kSmallRadius, Interaction{e, 0.0, 0.0},
                         v, 3.0 * v * dt);
  w.contact = options;
  const ImpactRecord r = run_impact(partner, w, dt, 4 * kStepsPerContact);
  EXPECT_TRUE(r.completed);
  return r;
}

double restitution(Partner partner, double e, double v, NormalDamping damping) {
  const ImpactRecord r = impact(partner, e, v, ContactOptions{damping});
  return r.speed_after / r.speed_before;
}

// The default normal damping (Fn ≥ 0, ζ solved for e: docs/physics.md) must give the input e
// at e = 0.1 … 0.9, at a slow and a fast impact (its e depends on the damping alone, not on the
// speed), and never pull. The tolerance is the one of the tensile law above: the same Verlet
// error O(dt/t_c) ≈ 2e-3 (measured ≤ 2.7e-3), the 1 %.
void expect_input_restitution_without_tension(Partner partner) {
  const ScopedThreads one_thread(1);
  double worst = 0.0, worst_speed_effect = 0.0;
  for (int k = 1; k <= 9; ++k) {
    const double e = 0.1 * k;
    double previous = -1.0;
    for (double v : {0.5, 5.0}) {
      SCOPED_TRACE(testing::Message() << "e = " << e << ", v = " << v);
      const ImpactRecord r = impact(partner, e, v, ContactOptions{});
      const double e_out = r.speed_after / r.speed_before;
      EXPECT_LT(rel_error(e_out, e), 1e-2) << "e_out = " << e_out;
      EXPECT_GE(r.force_min, 0.0) << "the contact pulled";
      worst = std::max(worst, rel_error(e_out, e));
      if (previous > 0.0)
        worst_speed_effect = std::max(worst_speed_effect, rel_error(e_out, previous));
      previous = e_out;
    }
  }
  record("worst_error", worst);
  record("worst_difference_between_speeds", worst_speed_effect);
  // dt follows the contact time, so both speeds run the same dimensionless impact: only a law
  // whose e depends on the speed (a dashpot not ∝ √(Sn m*)) could separate them by 1e-3.
  EXPECT_LT(worst_speed_effect, 1e-3);
}

void expect_input_restitution(Partner partner) {
  const ScopedThreads one_thread(1);
  double worst = 0.0;
  for (double e : kRestitutions) {
    for (double v : kSpeeds) {
      SCOPED_TRACE(testing::Message() << "e = " << e << ", v = " << v);
      const double e_out = restitution(partner, e, v, NormalDamping::edem);
      EXPECT_LT(rel_error(e_out, e), kTensionTolerance) << "e_out = " << e_out;
      worst = std::max(worst, rel_error(e_out, e));
    }
  }
  record("worst_error", worst);
}

void expect_clamped_restitution(Partner partner) {
  const ScopedThreads one_thread(1);
  double worst = 0.0;
  for (const ClampedCase& c : kClamped) {
    for (double v : kSpeeds) {
      SCOPED_TRACE(testing::Message() << "e = " << c.e_in << ", v = " << v);
      const double e_out = restitution(partner, c.e_in, v, NormalDamping::edem_clamped);
      EXPECT_GT(e_out, c.e_in);
      EXPECT_LT(rel_error(e_out, c.e_out), kClampedTolerance) << "e_out = " << e_out;
      worst = std::max(worst, rel_error(e_out, c.e_out));
    }
  }
  record("worst_error_vs_table", worst);
  // Nearly elastic: the clamp only cuts the tiny tensile tail, so e_out stays just above e.
  const double e_out = restitution(partner, 0.95, 2.0, NormalDamping::edem_clamped);
  EXPECT_GT(e_out, 0.95);
  EXPECT_LT(e_out, 0.96);
  record("e_out_at_0_95", e_out);
}

TEST(Restitution, SphereOnPlaneReproducesInputWithTension) {
  expect_input_restitution(Partner::plane);
}

TEST(Restitution, SphereOnSphereReproducesInputWithTension) {
  expect_input_restitution(Partner::sphere);
}

TEST(Restitution, SphereOnPlaneDefaultGivesInputWithoutTension) {
  expect_input_restitution_without_tension(Partner::plane);
}

TEST(Restitution, SphereOnSphereDefaultGivesInputWithoutTension) {
  expect_input_restitution_without_tension(Partner::sphere);
}

TEST(Restitution, SphereOnPlaneClampedIsHigher) {
  expect_clamped_restitution(Partner::plane);
}

TEST(Restitution, SphereOnSphereClampedIsHigher) {
  expect_clamped_restitution(Partner::sphere);
}

}  // namespace
}  // namespace chutewear::verification
