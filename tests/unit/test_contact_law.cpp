// SPDX-License-Identifier: MIT
// Kernel tests: one call of evaluate_contact against the formulas it implements.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/contact_law.hpp"

namespace chutewear {
namespace {

PairCoefficients pair(double e_eff, double g_eff, double e, double mu_s, double mu_r) {
  return make_pair_coefficients(e_eff, g_eff, Interaction{e, mu_s, mu_r});
}

ContactFrame frame(double overlap) {
  ContactFrame c;
  c.n = {0, 0, 1};
  c.overlap = overlap;
  c.r_eff = 0.002;
  c.m_eff = 1e-4;
  c.lever_i = 0.002 - overlap / 2;
  return c;
}

TEST(ContactLaw, HertzElasticForceAtRest) {
  const PairCoefficients p = pair(1e7, 4e6, 1.0, 0.5, 0.0);
  ContactHistory h;
  const ContactFrame c = frame(1e-5);
  const ContactResult r = evaluate_contact(c, p, {}, NoRolling{}, 1e-6, h);
  // Fn = 4/3 E* √R* δ^{3/2} (PHYSICS.md A2); no motion, so no damping and no tangential force.
  const double expected = 4.0 / 3.0 * 1e7 * std::sqrt(0.002) * std::pow(1e-5, 1.5);
  EXPECT_NEAR(r.normal_force, expected, 1e-12 * expected);
  EXPECT_NEAR(r.force.z, expected, 1e-12 * expected);
  EXPECT_EQ(r.force.x, 0.0);
  EXPECT_FALSE(r.sliding);
}

// The default dashpot is 2ζ √(Sn m*) vn with the pair's ζ, Sn = 2E*√(R*δ) (hertz_damping.hpp).
TEST(ContactLaw, NoTensionDampingUsesThePairsZeta) {
  const PairCoefficients p = pair(1e7, 4e6, 0.3, 0.5, 0.0);
  ContactHistory h;
  ContactFrame c = frame(1e-5);
  c.v_rel = {0, 0, -1.0};  // approaching: the dashpot adds repulsion
  const double elastic = 4.0 / 3.0 * 1e7 * std::sqrt(0.002) * std::pow(1e-5, 1.5);
  const double sn = 2.0 * 1e7 * std::sqrt(0.002 * 1e-5);
  const double expected = elastic + 2.0 * p.no_tension_damping * std::sqrt(sn * c.m_eff);
  const ContactResult r = evaluate_contact(c, p, {}, NoRolling{}, 1e-6, h);
  EXPECT_NEAR(r.normal_force, expected, 1e-12 * expected);
  EXPECT_NEAR(r.force.z, expected, 1e-12 * expected);
  EXPECT_NEAR(r.elastic_normal_force, elastic, 1e-12 * elastic);
}

// Separating fast at a tiny overlap, the damped force would pull. The default and edem_clamped
// clamp it at 0; edem lets it pull, but friction and the reported (compressive) normal force,
// which the wall's wear and energies use, stay 0 (issue 20).
TEST(ContactLaw, OnlyTheEdemDampingPullsAndNoneRubsWhilePulling) {
  const PairCoefficients p = pair(1e7, 4e6, 0.3, 0.5, 0.0);
  ContactFrame c = frame(1e-7);
  c.v_rel = {0.3, 0, 1.0};  // separating, and sliding along x
  for (NormalDamping d :
       {NormalDamping::no_tension, NormalDamping::edem, NormalDamping::edem_clamped}) {
    ContactHistory h;
    const ContactResult r = evaluate_contact(c, p, ContactOptions{d}, NoRolling{}, 1e-6, h);
    EXPECT_EQ(r.normal_force, 0.0);
    EXPECT_EQ(norm(r.tangential_force), 0.0);
    EXPECT_EQ(r.force.x, 0.0);
    if (d == NormalDamping::edem) {
      EXPECT_LT(r.force.z, 0.0);
    } else {
      EXPECT_EQ(r.force.z, 0.0);
    }
  }
}

TEST(ContactLaw, TangentialSpringThenCoulombCap) {
  const PairCoefficients p = pair(1e7, 4e6, 1.0, 0.5, 0.0);
  const double overlap = 1e-5, dt = 1e-6;
  ContactFrame c = frame(overlap);
  c.v_rel = {0.01, 0, 0};
  ContactHistory h;
  ContactResult r = evaluate_contact(c, p, {}, NoRolling{}, dt, h);
  // First step: ξ = vt dt, Ft = −St ξ (no damping at e = 1), St = 8 G* √(R*δ) (PHYSICS.md A4).
  const double st = 8.0 * 4e6 * std::sqrt(0.002 * overlap);
  EXPECT_NEAR(r.tangential_force.x, -st * 0.01 * dt, 1e-15);
  EXPECT_FALSE(r.sliding);
  // Torque of the tangential force about i's centre: (−lever n) × Ft.
  EXPECT_NEAR(r.torque_i.y, -c.lever_i * (-st * 0.01 * dt), 1e-18);
  // Keep sliding: the force saturates at μ Fn and the spring is reset to −Ft/St.
  for (int k = 0; k < 10000; ++k) r = evaluate_contact(c, p, {}, NoRolling{}, dt, h);
  EXPECT_TRUE(r.sliding);
  EXPECT_NEAR(norm(r.tangential_force), 0.5 * r.normal_force, 1e-12 * r.normal_force);
  EXPECT_NEAR(norm(h.shear) * st, 0.5 * r.normal_force, 1e-9 * r.normal_force);
}

TEST(ContactLaw, ShearSpringRotatesWithTheNormalKeepingItsLength) {
  const PairCoefficients p = pair(1e7, 4e6, 1.0, 1e3, 0.0);  // never slides
  ContactHistory h;
  h.shear = {1e-7, 0, 0};
  ContactFrame c = frame(1e-5);
  c.n = Vec3{1, 0, 1} / std::sqrt(2.0);  // the contact has rotated by 45°
  evaluate_contact(c, p, {}, NoRolling{}, 1e-6, h);
  EXPECT_NEAR(norm(h.shear), 1e-7, 1e-20);
  EXPECT_NEAR(dot(h.shear, c.n), 0.0, 1e-20);
}

TEST(ContactLaw, ConstantTorqueRollingOpposesOwnSpin) {
  const PairCoefficients p = pair(1e7, 4e6, 1.0, 0.5, 0.1);
  ContactHistory h;
  ContactFrame c = frame(1e-5);
  c.omega_i = {0, 3.0, 0};
  c.omega_j = {0, 0, -2.0};
  c.spin_axis_i = {0, 1, 0};
  c.spin_axis_j = {0, 0, -1};
  c.lever_j = 0.001;
  const ContactResult r = evaluate_contact(c, p, {}, ConstantTorqueRolling{}, 1e-6, h);
  const double fn = 4.0 / 3.0 * 1e7 * std::sqrt(0.002) * std::pow(1e-5, 1.5);
  // τi = −μr Fn Ri ω̂i (EDEM standard rolling friction, PHYSICS.md A5); j likewise with its own
  // ω. The frame's v_rel is zero, so the tangential force adds no torque.
  EXPECT_NEAR(r.torque_i.y, -0.1 * fn * c.lever_i, 1e-15);
  EXPECT_NEAR(r.torque_j.z, 0.1 * fn * c.lever_j, 1e-15);
  EXPECT_EQ(r.torque_i.x, 0.0);
}

TEST(ContactLaw, EpsdSpringCapsAtMuRTimesRTimesFn) {
  const PairCoefficients p = pair(1e7, 4e6, 1.0, 0.5, 0.05);
  ContactFrame c = frame(1e-5);
  c.omega_i = {0, 5.0, 0};
  c.rolling_inertia = 1e-10;
  ContactHistory h;
  ContactResult r;
  for (int k = 0; k < 200000; ++k) r = evaluate_contact(c, p, {}, EpsdRolling{0.3}, 1e-6, h);
  const double fn = r.normal_force;
  EXPECT_NEAR(norm(h.rolling), 0.05 * c.r_eff * fn, 1e-12 * fn);
  // Fully mobilised: the torque on i opposes its rolling (v_rel = 0, so no tangential torque).
  EXPECT_NEAR(r.torque_i.y, -0.05 * c.r_eff * fn, 1e-12 * fn);
}

}  // namespace
}  // namespace chutewear
