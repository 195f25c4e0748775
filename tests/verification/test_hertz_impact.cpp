// SPDX-License-Identifier: MIT
// Test 1: elastic Hertz impacts against the closed forms of PHYSICS.md C2.
#include <gtest/gtest.h>

#include "normal_impact.hpp"

namespace chutewear::verification {
namespace {

// Velocity Verlet resolves the contact with 1000 steps, so its error in δmax and Fmax is
// O((π/1000)²) ≈ 1e-5 and the interpolated duration is as good; the remaining error is the
// 5-digit constant 2.9432 (≈ 2e-5). 1 % is the acceptance bound; 0.1 % still leaves a
// 50× margin over the expected error and would catch a wrong E*, R* or m* (any of these shifts
// the figures by ≥ 10 % for the materials below).
constexpr double kTolerance = 1e-3;
constexpr int kStepsPerContact = 1000;

const Material kSteel{"steel", 7800.0, 2.1e11, 0.3};
const Material kAluminium{"aluminium", 2700.0, 7.0e10, 0.33};
const Material kGlass{"glass", 2500.0, 6.3e10, 0.22};

void expect_hertz(Partner partner, const Material& m0, double r0, const Material& m1, double r1,
                  double v) {
  const ScopedThreads one_thread(1);
  const double mass0 = sphere_mass(m0.density, r0);
  // PHYSICS.md A1: particle–wall contacts use R* = R and m* = m of the particle, but E* of
  // both the particle and the wall material.
  const double m_eff = partner == Partner::plane ? mass0
                                                 : mass0 * sphere_mass(m1.density, r1) /
                                                       (mass0 + sphere_mass(m1.density, r1));
  const double r_eff = partner == Partner::plane ? r0 : r0 * r1 / (r0 + r1);
  const HertzImpact theory = hertz_impact(m_eff, r_eff, e_star(m0, m1), v);
  const double dt = theory.duration / kStepsPerContact;

  World w = impact_world(partner, m0, r0, m1, r1, Interaction{1.0, 0.3, 0.0}, v, 3.0 * v * dt);
  const ImpactRecord r = run_impact(partner, w, dt, 2 * kStepsPerContact);
  ASSERT_TRUE(r.completed);
  record("overlap_max_error", rel_error(r.overlap_max, theory.overlap_max));
  record("force_max_error", rel_error(r.force_max, theory.force_max));
  record("duration_error", rel_error(r.duration, theory.duration));
  EXPECT_LT(rel_error(r.overlap_max, theory.overlap_max), kTolerance)
      << r.overlap_max << " vs " << theory.overlap_max;
  EXPECT_LT(rel_error(r.force_max, theory.force_max), kTolerance)
      << r.force_max << " vs " << theory.force_max;
  EXPECT_LT(rel_error(r.duration, theory.duration), kTolerance)
      << r.duration << " vs " << theory.duration;
  // e = 1: the sphere leaves as fast as it came (velocity Verlet is time-reversible).
  EXPECT_LT(rel_error(r.speed_after, r.speed_before), kTolerance);
}

// Steel sphere on an aluminium plane (E = 70 GPa, ν = 0.33): the wall is far from rigid, so
// the test fails if the wall material is left out of E*.
TEST(HertzImpact, SphereOnPlaneMatchesClosedForms) {
  expect_hertz(Partner::plane, kSteel, 0.005, kAluminium, 0.0, 1.0);
}

// Steel (R = 5 mm) on glass (R = 3 mm), head on at 1.5 m/s: every effective quantity mixes.
TEST(HertzImpact, SphereOnSphereMatchesClosedForms) {
  expect_hertz(Partner::sphere, kSteel, 0.005, kGlass, 0.003, 1.5);
}

}  // namespace
}  // namespace chutewear::verification
