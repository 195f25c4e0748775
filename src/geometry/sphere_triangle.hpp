// SPDX-License-Identifier: MIT
// Sphere–triangle contact on a mesh, with edge and vertex ownership (PHYSICS.md A7): summed over
// all triangles of a mesh, a sphere gets one contact per touched surface feature, also exactly on
// shared edges and vertices.
#pragma once

#include <optional>

#include "core/vec3.hpp"
#include "geometry/closest_point.hpp"
#include "geometry/triangle_mesh.hpp"

namespace chutewear {

/// A sphere touching one triangle of a mesh.
struct SphereTriangleContact {
  double overlap = 0.0;     ///< radius − distance to the contact point [m], > 0
  Vec3 normal;              ///< unit, from the triangle towards the sphere centre
  Vec3 point;               ///< the closest point of the triangle (contact point on the wall) [m]
  TriangleRegion region{};  ///< the feature of the triangle the contact is on
};

/// Contact of the sphere (centre [m], radius [m] > 0) with triangle t of mesh, or nothing when
/// they do not overlap or when the closest feature is an edge or vertex t does not own (another
/// triangle reports it, or the neighbouring faces cover it). Pure. Both sides of a triangle are
/// solid; a face contact's normal is ±normal(t), whichever side the centre is on. Rules and
/// tie-breaking: docs/geometry.md "Ownership".
std::optional<SphereTriangleContact> sphere_triangle_contact(const Vec3& centre, double radius,
                                                             const TriangleMesh& mesh,
                                                             TriangleId t);

}  // namespace chutewear
