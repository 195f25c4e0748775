// SPDX-License-Identifier: MIT
// An oblique impact of a sphere on a plane in gross sliding against rigid-body impact theory:
// the rebound angle, the tangential velocity and the spin (PHYSICS.md A4; the gross-sliding
// regime of Maw, Barber & Fawcett 1976 and of Chung & Ooi 2011, test 6).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "normal_impact.hpp"

namespace chutewear::verification {
namespace {

// Rigid-body impact with Coulomb friction (e.g. Stronge 2000, Impact Mechanics, §4): a solid
// sphere (I = 2/5 m R²) hits the plane at normal speed vn and tangential speed vt without spin.
// If the contact point slides throughout, Jn = m (1 + e) vn and Jt = μ Jn, so it leaves with
// vn' = e vn, vt' = vt − μ (1 + e) vn and ω' = Jt R / I = 5 μ (1 + e) vn / (2R); the slip
// vt − R ω drops by 3.5 Jt / m, so sliding throughout needs vt > 3.5 μ (1 + e) vn.
struct RigidBodyRebound {
  double vn = 0.0, vt = 0.0, omega = 0.0;
  double angle() const { return std::atan2(vt, vn); }  ///< from the normal [rad]
};

RigidBodyRebound rigid_body_rebound(double vn, double vt, double mu, double e, double radius) {
  return {e * vn, vt - mu * (1.0 + e) * vn, 2.5 * mu * (1.0 + e) * vn / radius};
}

// vt = 3 vn against the gross-sliding bound 3.5 μ (1 + e) vn ≤ 1.58 vn at e ≤ 0.5 (μ = 0.3).
constexpr double kMu = 0.3, kVn = 1.0, kVt = 3.0, kRadius = 0.005;

// The theory holds for any contact law whose Coulomb cap acts on a compressive normal force
// only. What the simulation adds: the Verlet error of the normal rebound (≤ 2e-3, test
// Restitution.*), and the lever R − δ/2 (δmax/R ≈ 6e-3, so ≤ 3e-3 on the spin); 2 % (the
// issue's) keeps a margin of 4 over both and is well below the 7–28 % that friction acting
// through a tensile end of the contact adds to Jt at these e.
constexpr double kTolerance = 2e-2;

TEST(ObliqueImpact, GrossSlidingReboundMatchesRigidBodyTheory) {
  const ScopedThreads one_thread(1);
  const Material steel{"steel", 7800.0, 2.1e11, 0.3};
  const double mass = sphere_mass(steel.density, kRadius);
  const double dt = hertz_impact(mass, kRadius, e_star(steel, steel), kVn).duration / 1000.0;
  for (double e : std::array{0.1, 0.2, 0.5}) {
    SCOPED_TRACE(testing::Message() << "e = " << e);
    World w = impact_world(Partner::plane, steel, kRadius, steel, 0.0, Interaction{e, kMu, 0.0},
                           kVn, 3.0 * kVn * dt);
    w.particles.v[0].x = kVt;
    ASSERT_TRUE(run_impact(Partner::plane, w, dt, 3000).completed);
    const Particles& p = w.particles;
    const RigidBodyRebound theory = rigid_body_rebound(kVn, kVt, kMu, e, kRadius);
    const RigidBodyRebound dem{p.v[0].z, p.v[0].x, p.omega[0].y};
    const char* tag = e == 0.1 ? "_e01" : e == 0.2 ? "_e02" : "_e05";
    record((std::string("angle_error") + tag).c_str(), rel_error(dem.angle(), theory.angle()));
    record((std::string("spin_error") + tag).c_str(), rel_error(dem.omega, theory.omega));
    record((std::string("tangential_change_error") + tag).c_str(),
           rel_error(kVt - dem.vt, kVt - theory.vt));
    EXPECT_LT(rel_error(dem.angle(), theory.angle()), kTolerance) << dem.angle();
    EXPECT_LT(rel_error(dem.omega, theory.omega), kTolerance) << dem.omega;
    // The tangential velocity change μ (1 + e) vn itself, not only the velocity it leaves.
    EXPECT_LT(rel_error(kVt - dem.vt, kVt - theory.vt), kTolerance) << dem.vt;
    EXPECT_GT(dem.vt - kRadius * dem.omega, 0.0) << "the contact stopped sliding";
  }
}

}  // namespace
}  // namespace chutewear::verification
