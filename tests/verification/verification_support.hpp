// SPDX-License-Identifier: MIT
// Shared set-up of the verification tests: the closed forms they compare against, written out
// from PHYSICS.md rather than taken from the engine (so a wrong engine formula cannot cancel),
// and the small worlds several tests start from.
#pragma once

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>

#include "dem/solver.hpp"
#include "dem/world.hpp"

namespace chutewear::verification {

/// Sets the OpenMP thread count for one scope and restores the previous one. The one- and
/// two-particle tests run on one thread: their work per step is far below the cost of an
/// OpenMP fork/join, which on shared cores made them ~40× slower.
class ScopedThreads {
 public:
  explicit ScopedThreads(int n) : previous_(omp_get_max_threads()) { omp_set_num_threads(n); }
  ~ScopedThreads() { omp_set_num_threads(previous_); }
  ScopedThreads(const ScopedThreads&) = delete;
  ScopedThreads& operator=(const ScopedThreads&) = delete;

 private:
  int previous_;
};

/// Standard gravity used by every test [m/s²].
inline constexpr double kGravity = 9.81;

/// Mass of a solid sphere [kg].
inline double sphere_mass(double density, double radius) {
  return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

/// E* of a material pair, PHYSICS.md A1: 1/E* = (1−νi²)/Ei + (1−νj²)/Ej [Pa].
inline double e_star(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
}

/// G* of a material pair, PHYSICS.md A1: 1/G* = 2(2−νi)(1+νi)/Ei + 2(2−νj)(1+νj)/Ej [Pa].
inline double g_star(const Material& a, const Material& b) {
  return 1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.youngs_modulus +
                2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / b.youngs_modulus);
}

/// Hertz overlap under a static normal load, from F = 4/3 E* √R* δ^{3/2} (PHYSICS.md A2) [m].
inline double static_overlap(double load, double e_eff, double r_eff) {
  return std::pow(load / (4.0 / 3.0 * e_eff * std::sqrt(r_eff)), 2.0 / 3.0);
}

/// Closed forms of an elastic central Hertz impact at approach speed v (PHYSICS.md C2).
struct HertzImpact {
  double overlap_max = 0.0;  ///< δmax = (15 m* v² / (16 E* √R*))^{2/5} [m]
  double force_max = 0.0;    ///< Fmax = 4/3 E* √R* δmax^{3/2} [N]
  double duration = 0.0;     ///< t_c = 2.9432 δmax / v [s]
};

inline HertzImpact hertz_impact(double m_eff, double r_eff, double e_eff, double v) {
  HertzImpact h;
  h.overlap_max = std::pow(15.0 * m_eff * v * v / (16.0 * e_eff * std::sqrt(r_eff)), 0.4);
  h.force_max = 4.0 / 3.0 * e_eff * std::sqrt(r_eff) * std::pow(h.overlap_max, 1.5);
  h.duration = 2.9432 * h.overlap_max / v;
  return h;
}

/// Relative error |measured − expected| / |expected|.
inline double rel_error(double measured, double expected) {
  return std::abs(measured - expected) / std::abs(expected);
}

/// The solid of the frictional tests (3, 4, 5, 8): soft enough (E = 100 MPa) that a step of
/// 10–20 µs resolves the contact oscillations, stiff enough that the static overlap under the
/// sphere's weight is δ/R ≈ 4·10⁻⁴, so the contact lever R − δ/2 the engine uses differs from
/// R by a negligible 2·10⁻⁴.
inline Material soft_solid() {
  return {"soft_solid", 2500.0, 1.0e8, 0.3};
}
/// The floor of those tests: a different material, so E* and G* really mix two of them.
inline Material soft_liner() {
  return {"soft_liner", 1200.0, 2.0e8, 0.25};
}

/// One sphere sitting on the floor z = 0 (normal +z) at the Hertz overlap of the normal
/// component of its weight, so it starts in normal equilibrium.
struct SphereOnFloor {
  World world;
  double radius = 0.005;  ///< m
  double mass = 0.0;      ///< kg
  double e_eff = 0.0;     ///< E* sphere–floor [Pa]
  double g_eff = 0.0;     ///< G* sphere–floor [Pa]
  double overlap = 0.0;   ///< static overlap [m]
  /// Contact lever R − δ/2 (PHYSICS.md A4 step 4) [m].
  double lever() const { return radius - 0.5 * overlap; }
};

/// Builds the sphere on the floor under `gravity` (its −z component presses it on the floor).
inline SphereOnFloor sphere_on_floor(const Interaction& interaction, const RollingModel& rolling,
                                     const Vec3& gravity, const Vec3& velocity,
                                     const Vec3& angular_velocity) {
  SphereOnFloor s;
  const Material solid = soft_solid(), liner = soft_liner();
  const MaterialId ball = s.world.materials.add(solid);
  const MaterialId floor = s.world.materials.add(liner);
  s.world.materials.set_interaction(ball, floor, interaction);
  s.world.gravity = gravity;
  s.world.rolling = rolling;
  s.world.walls.push_back(PlaneWall{"floor", {0, 0, 0}, {0, 0, 1}, floor});
  s.mass = sphere_mass(solid.density, s.radius);
  s.e_eff = e_star(solid, liner);
  s.g_eff = g_star(solid, liner);
  s.overlap = static_overlap(-s.mass * gravity.z, s.e_eff, s.radius);
  s.world.particles.add(
      ParticleSpec{{0, 0, s.radius - s.overlap}, velocity, angular_velocity, s.radius, ball},
      solid.density);
  return s;
}

/// Records a measured figure in the test's XML report (gtest's own overload would truncate a
/// double to an integer), so the achieved errors can be read off a CI run.
inline void record(const char* key, double value) {
  testing::Test::RecordProperty(key, (testing::Message() << value).GetString());
}

/// Steps until time t (within half a step).
inline void run_to(Solver& solver, double t) {
  while (solver.time() < t - 0.5 * solver.settings().dt) solver.step();
}

}  // namespace chutewear::verification
