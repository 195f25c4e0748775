// SPDX-License-Identifier: MIT
// A head-on impact, sphere–plane or sphere–sphere, run step by step and summarised (used by the
// Hertz and restitution tests, PHYSICS.md C2, C3). Gravity is off, so the only force is the
// contact force along the line of centres.
#pragma once

#include <algorithm>

#include "verification_support.hpp"

namespace chutewear::verification {

/// What one normal impact looked like, sampled once per step.
struct ImpactRecord {
  bool completed = false;     ///< the contact began and ended within the step budget
  double overlap_max = 0.0;   ///< m
  double force_max = 0.0;     ///< largest normal force on particle 0 [N]
  double force_min = 0.0;     ///< smallest one while overlapping (< 0: the contact pulled) [N]
  double duration = 0.0;      ///< time between the overlap's two zero crossings [s]
  double speed_before = 0.0;  ///< approach speed along the normal [m/s]
  double speed_after = 0.0;   ///< separation speed along the normal [m/s]
};

/// The impact geometry: particle 0 hits either the plane z = 0 (moving −z) or particle 1 (0 on
/// the left moving +x, 1 on the right moving −x; the normal from 1 to 0 is −x).
enum class Partner { plane, sphere };

/// Builds the world of an impact of sphere (r0, m0) on the plane (wall material m_wall) or on
/// sphere (r1, m1), at approach speed v, starting `gap` apart, with interaction `in`.
inline World impact_world(Partner partner, const Material& m0, double r0, const Material& m1,
                          double r1, const Interaction& in, double v, double gap) {
  World w;
  w.gravity = {0, 0, 0};
  w.rolling = NoRolling{};
  const MaterialId a = w.materials.add(m0);
  const MaterialId b = w.materials.add(m1);
  w.materials.set_interaction(a, b, in);
  if (partner == Partner::plane) {
    w.walls.push_back(PlaneWall{"plane", {0, 0, 0}, {0, 0, 1}, b});
    w.particles.add(ParticleSpec{{0, 0, r0 + gap}, {0, 0, -v}, {}, r0, a}, m0.density);
  } else {
    // Split v so that the total momentum is zero (any split gives the same relative motion).
    const double ma = sphere_mass(m0.density, r0), mb = sphere_mass(m1.density, r1);
    w.particles.add(ParticleSpec{{-r0, 0, 0}, {v * mb / (ma + mb), 0, 0}, {}, r0, a}, m0.density);
    w.particles.add(ParticleSpec{{r1 + gap, 0, 0}, {-v * ma / (ma + mb), 0, 0}, {}, r1, b},
                    m1.density);
  }
  return w;
}

/// Runs the impact with step dt until the contact has ended (at most max_steps).
inline ImpactRecord run_impact(Partner partner, World& w, double dt, int max_steps) {
  const Particles& p = w.particles;
  // Overlap, normal force on 0 (> 0 repulsive) and normal relative velocity (> 0 separating).
  auto overlap = [&] {
    return partner == Partner::plane ? p.radius[0] - p.x[0].z
                                     : p.radius[0] + p.radius[1] - (p.x[1].x - p.x[0].x);
  };
  auto normal_force = [&] { return partner == Partner::plane ? p.force[0].z : -p.force[0].x; };
  auto normal_velocity = [&] { return partner == Partner::plane ? p.v[0].z : p.v[1].x - p.v[0].x; };

  // A skin wider than the initial gap keeps the pair in the neighbour list from the start.
  Solver s(w, SolverSettings{dt, 2.0 * p.radius[0]});
  ImpactRecord r;
  r.speed_before = -normal_velocity();
  double previous = overlap();
  double t_in = -1.0;
  for (int k = 0; k < max_steps; ++k) {
    s.step();
    const double now = overlap();
    // Zero crossings by linear interpolation: outside the contact the motion is uniform, and
    // near δ = 0 the force (∝ δ^{3/2}) is negligible, so the error is far below one step.
    const bool crossed = (previous <= 0.0) != (now <= 0.0);
    const double t_cross = s.time() - dt * now / (now - previous);
    if (crossed && now > 0.0) t_in = t_cross;
    if (now > 0.0) {
      r.overlap_max = std::max(r.overlap_max, now);
      r.force_max = std::max(r.force_max, normal_force());
      r.force_min = std::min(r.force_min, normal_force());
    }
    if (crossed && now <= 0.0 && t_in >= 0.0) {
      r.completed = true;
      r.duration = t_cross - t_in;
      r.speed_after = normal_velocity();
      break;
    }
    previous = now;
  }
  return r;
}

}  // namespace chutewear::verification
