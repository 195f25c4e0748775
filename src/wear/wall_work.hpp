// SPDX-License-Identifier: MIT
// What one particle–wall contact does to the wall over one step: Archard wear volume and the
// normal and tangential contact energies (PHYSICS.md B1, B3), as pure functions.
#pragma once

#include <cmath>

#include "core/vec3.hpp"

namespace chutewear {

/// A contact of the current step as the force pass leaves it for the commit (world frame unless
/// noted). The velocities are taken at the commit, after the step's second half kick, so the
/// energy sums pair the force of t_{n+1} with the velocity of t_{n+1}: a right-endpoint rule
/// whose error is confined to the contact's ends. Pairing it with the half-step velocity instead
/// biases every step by ½ Δt F·a, an O(Δt) error (0.3 % at 400 steps per contact, measured).
struct WallContactRecord {
  Vec3 normal;                 ///< unit, wall → particle centre
  Vec3 wall_velocity;          ///< of the wall's material at the contact point [m/s]
  double lever = 0.0;          ///< particle centre → contact point distance [m]
  double normal_force = 0.0;   ///< compressive (≥ 0), the one WearOptions selects [N]
  Vec3 tangential_force;       ///< on the particle [N]
  Vec3 force_on_wall;          ///< total, in the mesh's body frame [N]
  double archard = 0.0;        ///< W of the material pair [1/Pa]
  double impact_speed = -1.0;  ///< normal approach speed if the contact is a new impact [m/s]
};

/// Increments of the per-triangle sums.
struct WallWork {
  double wear_volume = 0.0;  ///< ΔQ = W Fn |vt| Δt, Fn ≥ 0 [m³] (PHYSICS.md B1, EDEM Archard)
  double normal_energy = 0.0;      ///< Fn |vn| Δt [J] (PHYSICS.md B3)
  double tangential_energy = 0.0;  ///< |Ft · vt| Δt [J] (PHYSICS.md B3)
};

/// The work of a contact over dt, for the particle's velocity v and spin ω: the relative
/// velocity of the contact point, v + ω × (−lever n) − v_wall, split into vn and vt.
inline WallWork wall_work(const WallContactRecord& r, const Vec3& v, const Vec3& omega, double dt) {
  const Vec3 v_rel = v + cross(omega, -r.lever * r.normal) - r.wall_velocity;
  const double vn = dot(v_rel, r.normal);
  const Vec3 vt = v_rel - vn * r.normal;
  return {r.archard * r.normal_force * norm(vt) * dt, r.normal_force * std::abs(vn) * dt,
          std::abs(dot(r.tangential_force, vt)) * dt};
}

}  // namespace chutewear
