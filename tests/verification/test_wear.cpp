// SPDX-License-Identifier: MIT
// Per-triangle wear and energy fields against the closed forms of PHYSICS.md C6: Archard
// Q = W Fn U T and tangential energy μ Fn U T for steady sliding under a constant load, the
// volume summed over triangles independent of the mesh, and the normal energy of one impact.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh_support.hpp"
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
// tensile (clamped), and ½ m v0² (1 + e²) with v_out = e v0 (PHYSICS.md C6). With tension
// allowed (the default, which reproduces e exactly) the short tensile end of the contact counts
// with its absolute value too: +8 % at e = 0.5, under 1 % at e = 0.9 (measured), so the closed
// form is checked at e = 0.9 and the identity at both.
double impact_energy(double restitution, bool clamp, double& v_out) {
  const ScopedThreads one(1);
  const double v0 = 1.0;
  SphereOnFloor s =
      sphere_on_floor(Interaction{restitution, 0.3, 0.0}, NoRolling{}, {}, {0, 0, -v0}, {});
  const MaterialId floor = s.world.walls[0].material;
  s.world.walls.clear();
  s.world.meshes.push_back(floor_mesh(0.1, 0.01, floor));
  s.world.contact.clamp_tension = clamp;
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

TEST(Wear, NormalEnergyOfOneImpact) {
  for (double e : {0.5, 0.9}) {
    double v_out = 0.0;
    // Clamped: the energy identity holds for whatever the rebound speed is.
    const double clamped = impact_energy(e, true, v_out);
    record(e < 0.9 ? "clamped_identity_error_e05" : "clamped_identity_error_e09",
           rel_error(clamped, 0.5 * (1.0 + v_out * v_out)));
    EXPECT_NEAR(clamped / (0.5 * (1.0 + v_out * v_out)), 1.0, 1e-3);
    // Unclamped: v_out = e v0 (PHYSICS.md A3).
    const double free = impact_energy(e, false, v_out);
    EXPECT_NEAR(v_out, e, 2e-3);
    if (e < 0.9) continue;
    record("impact_energy_error", rel_error(free, 0.5 * (1.0 + e * e)));
    EXPECT_NEAR(free / (0.5 * (1.0 + e * e)), 1.0, 0.01);
  }
}

}  // namespace
}  // namespace chutewear::verification
