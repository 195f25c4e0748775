// SPDX-License-Identifier: MIT
// Rigid multi-sphere bodies (clumps, PHYSICS.md A8): the rigid-body state per body, structure
// of arrays. Each body owns a contiguous run of spheres in Particles (its sub-spheres, in its
// template's order); the contact loop sees only spheres, and the solver sums their forces and
// torques onto the body about its centre of mass.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/ids.hpp"
#include "core/quaternion.hpp"
#include "core/vec3.hpp"
#include "dem/clump_template.hpp"
#include "dem/particles.hpp"

namespace chutewear {

/// All clumps of a world. Every array has size() entries (and is carried by apply_order); the
/// bodies are in the order of their sub-spheres (first ascending).
struct Bodies {
  std::vector<std::uint64_t> id;              ///< user-visible id (1-based, never reused)
  std::vector<Vec3> x;                        ///< centre of mass [m]
  std::vector<Vec3> v;                        ///< velocity of the centre of mass [m/s]
  std::vector<Quaternion> q;                  ///< orientation, principal (template) frame → world
  std::vector<Vec3> angular_momentum;         ///< L, world frame [kg·m²/s]
  std::vector<Vec3> omega;                    ///< angular velocity, world frame [rad/s] (from q, L)
  std::vector<Vec3> force;                    ///< total force of the last evaluation [N]
  std::vector<Vec3> torque;                   ///< total torque about the centre of mass [N·m]
  std::vector<double> mass;                   ///< kg
  std::vector<Vec3> inv_inertia;              ///< 1 / principal moments [1/(kg·m²)]
  std::vector<std::uint32_t> first;           ///< storage index of the first sub-sphere
  std::vector<std::uint32_t> count;           ///< number of sub-spheres
  std::vector<std::uint32_t> template_index;  ///< into World::clump_templates
  std::uint64_t next_id = 1;

  std::size_t size() const { return x.size(); }
};

/// Every per-body value of Bodies but its first sphere's index: one clump as a value (as it
/// travels between the ranks of a decomposed run, with its first sub-sphere).
struct BodyState {
  std::uint64_t id;
  Vec3 x, v;
  Quaternion q;
  Vec3 angular_momentum, omega, force, torque;
  double mass;
  Vec3 inv_inertia;
  std::uint32_t count, template_index;
};

/// Body k of `b`.
BodyState body_state(const Bodies& b, std::size_t k);
/// Appends a clump whose sub-spheres start at storage index `first`.
void append_body(Bodies& b, const BodyState& s, std::uint32_t first);

/// Appends a clump of `tmpl` (index template_index of the world's templates) with its centre of
/// mass at x, orientation q, velocity v and angular velocity omega: one body and its sub-spheres
/// (material, density). The sub-spheres carry the clump's mass for the contact law's m*
/// (PHYSICS.md A8) and zero inverse mass and inertia (the body integrates them).
void add_clump(Bodies& bodies, Particles& particles, const ClumpTemplate& tmpl,
               std::uint32_t template_index, const Vec3& x, const Quaternion& q, const Vec3& v,
               const Vec3& omega, MaterialId material, double density);

/// Puts every sub-sphere of body b where the body's pose says, with the rigid velocity field.
void place_sub_spheres(const Bodies& bodies, std::size_t b, const ClumpTemplate& tmpl,
                       Particles& particles);

/// Widens a set of sphere indices (ascending) to whole clumps: a sub-sphere brings all its
/// siblings. Returns the ascending result.
std::vector<std::uint32_t> whole_clumps(std::span<const std::uint32_t> spheres,
                                        const Bodies& bodies, const Particles& particles);

/// Deletes the bodies whose sub-spheres are all in `spheres` (ascending storage indices, whole
/// clumps) and renumbers the rest, to match particles.remove(spheres) done afterwards.
void remove_bodies_of(std::span<const std::uint32_t> spheres, Bodies& bodies, Particles& particles);

}  // namespace chutewear
