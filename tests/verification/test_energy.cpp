// SPDX-License-Identifier: MIT
// Test 6: elastic (e = 1), frictionless (μ = 0) spheres bouncing in a closed box of planes
// under gravity conserve kinetic + rotational + potential + Hertz elastic energy. Velocity
// Verlet is symplectic for these conservative forces, so the energy error stays bounded
// instead of drifting (PHYSICS.md A2, A6).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "verification_support.hpp"

namespace chutewear::verification {
namespace {

constexpr double kRadius = 0.005;
constexpr double kWidth = 0.05, kHeight = 0.1;  // box [0, w]² × [0, h] [m]

// Hertz potential of one contact, the integral of Fn = 4/3 E* √R* δ^{3/2} (PHYSICS.md A2).
double hertz_energy(double e_eff, double r_eff, double overlap) {
  return overlap > 0.0 ? 8.0 / 15.0 * e_eff * std::sqrt(r_eff) * std::pow(overlap, 2.5) : 0.0;
}

// Total mechanical energy of the world: ½mv² + ½Iω² − m g·x + Hertz energy of every contact.
double total_energy(const World& w, double e_pp, double e_pw) {
  const Particles& p = w.particles;
  double energy = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double inertia = 0.4 * p.mass[i] * p.radius[i] * p.radius[i];
    energy += 0.5 * p.mass[i] * norm2(p.v[i]) + 0.5 * inertia * norm2(p.omega[i]) -
              p.mass[i] * dot(w.gravity, p.x[i]);
    for (const PlaneWall& wall : w.walls)
      energy += hertz_energy(e_pw, p.radius[i], wall.contact(p.x[i], p.radius[i]).overlap);
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double r_eff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
      energy += hertz_energy(e_pp, r_eff, p.radius[i] + p.radius[j] - norm(p.x[i] - p.x[j]));
    }
  }
  return energy;
}

TEST(Energy, ElasticSpheresInABoxConserveEnergy) {
  const ScopedThreads one_thread(1);
  World w;
  const Material solid = soft_solid(), liner = soft_liner();
  const MaterialId ball = w.materials.add(solid);
  const MaterialId box = w.materials.add(liner);
  const Interaction elastic{1.0, 0.0, 0.0};
  w.materials.set_interaction(ball, ball, elastic);
  w.materials.set_interaction(ball, box, elastic);
  w.rolling = NoRolling{};
  w.walls = {PlaneWall{"floor", {0, 0, 0}, {0, 0, 1}, box},
             PlaneWall{"lid", {0, 0, kHeight}, {0, 0, -1}, box},
             PlaneWall{"x0", {0, 0, 0}, {1, 0, 0}, box},
             PlaneWall{"x1", {kWidth, 0, 0}, {-1, 0, 0}, box},
             PlaneWall{"y0", {0, 0, 0}, {0, 1, 0}, box},
             PlaneWall{"y1", {0, kWidth, 0}, {0, -1, 0}, box}};
  // Six spheres, apart from each other and the walls, with mixed velocities and spins.
  const std::array<ParticleSpec, 6> spheres{
      ParticleSpec{{0.012, 0.012, 0.020}, {0.8, 0.5, -0.3}, {10, 0, 5}, kRadius, ball},
      ParticleSpec{{0.037, 0.013, 0.030}, {-0.6, 0.7, 0.9}, {0, -20, 0}, kRadius, ball},
      ParticleSpec{{0.013, 0.037, 0.045}, {0.4, -0.9, 0.2}, {3, 3, 3}, kRadius, ball},
      ParticleSpec{{0.036, 0.036, 0.055}, {-0.7, -0.4, -0.8}, {}, kRadius, ball},
      ParticleSpec{{0.025, 0.025, 0.070}, {0.9, 0.1, 0.5}, {0, 0, -30}, kRadius, ball},
      ParticleSpec{{0.020, 0.030, 0.088}, {-0.2, 0.8, -1.0}, {7, -7, 0}, kRadius, ball}};
  for (const ParticleSpec& sp : spheres) w.particles.add(sp, solid.density);

  const double e_pp = e_star(solid, solid), e_pw = e_star(solid, liner);
  const double mass = sphere_mass(solid.density, kRadius);
  // The shortest contact: two spheres (m* = m/2, R* = R/2) meeting at the largest relative
  // speed the box allows, 2 √(v0² + 2 g h) ≈ 3.6 m/s; take 4 m/s. 50 steps per contact.
  const double t_contact = hertz_impact(0.5 * mass, 0.5 * kRadius, e_pp, 4.0).duration;
  const double dt = t_contact / 50.0;
  Solver solver(w, SolverSettings{dt, 0.002});

  const double e0 = total_energy(w, e_pp, e_pw);
  double worst = 0.0;
  std::uint64_t impacts = 0, previous_contacts = 0;
  while (solver.time() < 1.0) {
    solver.step();
    worst = std::max(worst, std::abs(total_energy(w, e_pp, e_pw) - e0));
    const ContactCounts& c = solver.contact_counts();
    const std::uint64_t contacts = c.particle_particle + c.particle_wall;
    if (contacts > previous_contacts) impacts += contacts - previous_contacts;
    previous_contacts = contacts;
  }
  const double drift = std::abs(total_energy(w, e_pp, e_pw) - e0) / e0;
  record("impacts", static_cast<double>(impacts));
  record("steps_per_contact", t_contact / dt);
  record("worst_relative_energy_error", worst / e0);
  record("final_relative_energy_drift", drift);
  EXPECT_GT(impacts, 100u);
  // Velocity Verlet's energy error within one contact is O((ω dt)²) of the impact energy,
  // with ω dt ≈ π/50 here, i.e. a few 1e-4 at most, and it does not accumulate (symplectic);
  // away from contacts it is exact. A non-conservative bug (damping at e = 1, friction at
  // μ = 0, a history or wall-velocity error) shows up as a steady loss over the 1 s.
  EXPECT_LT(worst / e0, 1e-3);
  EXPECT_LT(drift, 1e-3);
}

}  // namespace
}  // namespace chutewear::verification
