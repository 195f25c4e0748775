// SPDX-License-Identifier: MIT
// Infinite planar walls. Every wall kind reports contacts through WallContactPoint, so triangle
// meshes plug into the same force loop.
#pragma once

#include <string>

#include "core/ids.hpp"
#include "core/vec3.hpp"

namespace chutewear {

/// Where a sphere touches a wall, in the terms the contact kernel needs.
struct WallContactPoint {
  double overlap = 0.0;  ///< δ [m]; > 0 means contact
  Vec3 normal;           ///< unit, from the wall towards the sphere centre
  Vec3 wall_velocity;    ///< velocity of the wall's material point at the contact [m/s]
};

/// An infinite plane; particles live on the side the normal points to.
struct PlaneWall {
  std::string name;
  Vec3 point;   ///< any point of the plane [m]
  Vec3 normal;  ///< unit normal, into the particle side
  MaterialId material{};

  /// Contact of a sphere (centre c, radius r) with this plane.
  WallContactPoint contact(const Vec3& c, double r) const {
    return {r - dot(c - point, normal), normal, Vec3{}};
  }
};

}  // namespace chutewear
