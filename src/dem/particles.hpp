// SPDX-License-Identifier: MIT
// Sphere particle store, structure of arrays (STYLE.md §7.6). Index i is the storage slot (the
// solver re-sorts the slots in space, spatial_order.hpp); ParticleId is the user-visible
// identity written to every output.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/ids.hpp"
#include "core/vec3.hpp"

namespace chutewear {

/// Initial state of one sphere, as a case file gives it.
struct ParticleSpec {
  Vec3 position;          ///< m
  Vec3 velocity;          ///< m/s
  Vec3 angular_velocity;  ///< rad/s
  double radius = 0.0;    ///< m
  MaterialId material{};
};

/// All spheres of a world. Every array has size() entries (and is carried by apply_order).
struct Particles {
  std::vector<ParticleId> id;
  std::vector<Vec3> x;              ///< centre position [m]
  std::vector<Vec3> v;              ///< velocity [m/s]
  std::vector<Vec3> omega;          ///< angular velocity [rad/s]
  std::vector<Vec3> force;          ///< total force of the last evaluation [N]
  std::vector<Vec3> torque;         ///< total torque about the centre [N·m]
  std::vector<double> radius;       ///< m
  std::vector<double> mass;         ///< kg
  std::vector<double> inv_mass;     ///< 1/kg
  std::vector<double> inv_inertia;  ///< 1/(kg·m²), solid sphere I = 2/5 m r²
  std::vector<MaterialId> material;
  /// The clump (Bodies index) a sphere belongs to, or kFreeBody for a sphere of its own.
  std::vector<std::uint32_t> body;
  /// The id the next added sphere gets (ids are never reused).
  std::uint64_t next_id = 1;

  std::size_t size() const { return x.size(); }
  /// Appends a sphere of the given density [kg/m³]; its id is the next free one (1-based).
  void add(const ParticleSpec& spec, double density);
  /// Deletes the spheres at the given storage indices (ascending), keeping the others' order.
  void remove(std::span<const std::uint32_t> indices);
  void reserve(std::size_t n);
};

}  // namespace chutewear
