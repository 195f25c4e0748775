// SPDX-License-Identifier: MIT
// Per-triangle wear and energy fields against the closed forms of PHYSICS.md C6: Archard
// Q = W Fn U T and tangential energy μ Fn U T for steady sliding under a constant load, the
// volume summed over triangles independent of the mesh, and the normal energy of one impact.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh_support.hpp"
#include "normal_impact.hpp"
#include "verification_support.hpp"

namespace chutewear::verification {
namespace {

constexpr double kDt = 1e-5;        // s
constexpr double kArchard = 1e-12;  // W [1/Pa], PHYSICS.md C6's example
constexpr double kMu = 0.4;         // μs
const Interaction kSliding{0.5, kMu, 0.0, kArchard};

double sum(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s;
}

struct Sliding {
  double wear_volume = 0.0;        ///< m³
  double tangential_energy = 0.0;  ///< J
  double normal_energy = 0.0;      ///< J
  double load = 0.0;               ///< m g [N]
  std::size_t worn_triangles = 0;
};

// The held sliding sphere of mesh_support.hpp (slide_held_sphere).
Sliding slide(double triangle_size, bool belt, double speed, double duration) {
  Sliding out;
  slide_held_sphere(kSliding, belt, speed, duration, triangle_size, kDt, 1,
                    [&](const Solver& solver, const SphereOnFloor& s) {
                      const TriangleFields& f = solver.mesh_fields(0);
                      out = Sliding{sum(f.wear_volume), sum(f.tangential_energy),
                                    sum(f.normal_energy), s.mass * kGravity, 0};
                      for (double q : f.wear_volume) out.worn_triangles += q > 0.0;
                    });
  return out;
}

// The holder resets the velocities once per step, so within a step the contact point moves by
// the half kick of the friction force: the relative speed differs from U by ~ μ g dt / U ≈ 4e-5;
// the start from the exact static overlap keeps the load at m g to the damping of a few steps.
TEST(Wear, ArchardVolumeAndTangentialEnergyOfSteadySliding) {
  const double speed = 1.0, duration = 0.2;
  for (bool belt : {true, false}) {
    const Sliding r = slide(0.01, belt, speed, duration);
    const double q = kArchard * r.load * speed * duration;  // PHYSICS.md C6
    const double et = kMu * r.load * speed * duration;
    record(belt ? "belt_archard_error" : "dragged_archard_error", rel_error(r.wear_volume, q));
    record(belt ? "belt_tangential_energy_error" : "dragged_tangential_energy_error",
           rel_error(r.tangential_energy, et));
    EXPECT_NEAR(r.wear_volume / q, 1.0, 0.01);
    EXPECT_NEAR(r.tangential_energy / et, 1.0, 0.01);
    // Steady contact: the normal velocity is ~0, so the normal energy is a tiny fraction.
    EXPECT_LT(r.normal_energy, 1e-3 * et);
    // The belt wears the one triangle under the sphere; the dragged sphere wears its track.
    if (belt) {
      EXPECT_LE(r.worn_triangles, 2u);
    } else {
      EXPECT_GT(r.worn_triangles, 20u);
    }
  }
}

// The dragged sphere crosses edges and vertices of three meshes; the worn volume summed over the
// triangles is the same to round-off (each contact's wear goes to exactly one triangle).
TEST(Wear, TotalVolumeDoesNotDependOnTheMesh) {
  const double coarse = slide(0.05, false, 1.0, 0.2).wear_volume;
  for (double size : {0.01, 0.0033}) {
    const double fine = slide(size, false, 1.0, 0.2).wear_volume;
    record(size > 0.005 ? "difference_10mm_vs_50mm" : "difference_3mm_vs_50mm",
           rel_error(fine, coarse));
    EXPECT_NEAR(fine / coarse, 1.0, 1e-9);
  }
}

// One impact at v0 without gravity: the normal force removes ½ m v0² on loading and returns
// ½ m v_out² on unloading, so Σ|Fn vn|Δt = ½ m (v0² + v_out²) exactly when the force never turns
// tensile, and ½ m v0² (1 + e²) with v_out = e v0 (PHYSICS.md C6). The default damping keeps
// Fn ≥ 0 and gives v_out = e v0, so the closed form holds at every e; with the EDEM dashpot the
// tensile end of the contact counted with its absolute value (+8 % at e = 0.5, issue 20).
double impact_energy(double restitution, const ContactOptions& options, double& v_out) {
  const ScopedThreads one(1);
  const double v0 = 1.0;
  SphereOnFloor s =
      sphere_on_floor(Interaction{restitution, 0.3, 0.0}, NoRolling{}, {}, {0, 0, -v0}, {});
  const MaterialId floor = s.world.walls[0].material;
  s.world.walls.clear();
  s.world.meshes.push_back(floor_mesh(0.1, 0.01, floor));
  s.world.contact = options;
  s.world.particles.x[0].z = s.radius + 1e-4;
  Solver solver(s.world, SolverSettings{1e-6, 0.001});
  while (s.world.particles.x[0].z < s.radius + 2e-4 || s.world.particles.v[0].z < 0.0)
    solver.step();
  v_out = s.world.particles.v[0].z;
  EXPECT_EQ(sum(solver.mesh_fields(0).wear_volume), 0.0);  // no sliding, no wear
  std::uint64_t impacts = 0;
  for (std::uint64_t n : solver.mesh_fields(0).impacts) impacts += n;
  EXPECT_EQ(impacts, 1u);
  return sum(solver.mesh_fields(0).normal_energy) / s.mass;  // per unit mass
}

// 1 % on the closed form: v_out is within 2e-3 of e v0 (test Restitution.*), which moves
// ½ (1 + e²) by ≤ 2e-3; the identity itself holds to 1e-5 (clamped case of the older test).
TEST(Wear, NormalEnergyOfOneImpact) {
  for (double e : {0.2, 0.5, 0.9}) {
    SCOPED_TRACE(testing::Message() << "e = " << e);
    double v_out = 0.0;
    const double energy = impact_energy(e, ContactOptions{}, v_out);
    EXPECT_NEAR(v_out, e, 2e-3);
    record(e == 0.2   ? "impact_energy_error_e02"
           : e == 0.5 ? "impact_energy_error_e05"
                      : "impact_energy_error_e09",
           rel_error(energy, 0.5 * (1.0 + e * e)));
    EXPECT_NEAR(energy / (0.5 * (1.0 + e * e)), 1.0, 0.01);
    EXPECT_NEAR(energy / (0.5 * (1.0 + v_out * v_out)), 1.0, 1e-3);
  }
  // The EDEM law clamped at Fn ≥ 0 leaves faster than e v0, but the identity still holds.
  double v_out = 0.0;
  const double clamped = impact_energy(0.5, ContactOptions{NormalDamping::edem_clamped}, v_out);
  EXPECT_GT(v_out, 0.54);
  record("clamped_identity_error_e05", rel_error(clamped, 0.5 * (1.0 + v_out * v_out)));
  EXPECT_NEAR(clamped / (0.5 * (1.0 + v_out * v_out)), 1.0, 1e-3);
}

// An oblique impact in gross sliding on a mesh (steel on steel, vn = 1, vt = 3 m/s, μ = 0.3, no
// spin): the slip speed of the contact point falls with the normal impulse J as
// s = s0 − 3.5 μ J / m (rigid-body theory, test ObliqueImpact.*), so the Archard volume is
// Q = W ∫ Fn s dt = W ∫ s dJ = W (s0 Jn − 1.75 μ Jn² / m) with Jn = m (1 + e) vn, and the
// tangential energy ∫ Ft s dt = μ Q / W (PHYSICS.md B1, B3). Only the compressive force may
// count: friction through a tensile end would add ~20 % at e = 0.2.
TEST(Wear, ObliqueImpactWearsWithTheCompressiveForceOnly) {
  const ScopedThreads one(1);
  const Material steel{"steel", 7800.0, 2.1e11, 0.3};
  constexpr double radius = 0.005, vn = 1.0, vt = 3.0, mu = 0.3;
  const double mass = sphere_mass(steel.density, radius);
  const double dt = hertz_impact(mass, radius, e_star(steel, steel), vn).duration / 1000.0;
  for (double e : {0.2, 0.5}) {
    SCOPED_TRACE(testing::Message() << "e = " << e);
    World w = impact_world(Partner::plane, steel, radius, steel, 0.0,
                           Interaction{e, mu, 0.0, kArchard}, vn, 3.0 * vn * dt);
    const MaterialId floor = w.walls[0].material;
    w.walls.clear();
    w.meshes.push_back(floor_mesh(0.1, 0.01, floor));
    w.particles.v[0].x = vt;
    w.particles.x[0].x = -0.02;  // the slide (≈ 0.3 mm) stays on the plate
    Solver solver(w, SolverSettings{dt, 0.001});
    const Particles& p = w.particles;
    while (p.x[0].z < radius + 3.0 * vn * dt || p.v[0].z < 0.0) solver.step();
    const double j_n = mass * (1.0 + e) * vn;
    const double q = kArchard * (vt * j_n - 1.75 * mu * j_n * j_n / mass);
    const TriangleFields& f = solver.mesh_fields(0);
    record(e == 0.2 ? "wear_error_e02" : "wear_error_e05", rel_error(sum(f.wear_volume), q));
    record(e == 0.2 ? "tangential_energy_error_e02" : "tangential_energy_error_e05",
           rel_error(sum(f.tangential_energy), mu * q / kArchard));
    // 1 %: the slip speed uses the lever R − δ/2 (≤ 0.3 % here, ObliqueImpact.*), the rebound
    // and the endpoint sums each ≤ 0.2 %.
    EXPECT_NEAR(sum(f.wear_volume) / q, 1.0, 0.01);
    EXPECT_NEAR(sum(f.tangential_energy) / (mu * q / kArchard), 1.0, 0.01);
  }
}

}  // namespace
}  // namespace chutewear::verification
