// SPDX-License-Identifier: MIT
// The walls an insertion event's newcomers could touch. A factory tests each attempted position
// against the walls; a test against every triangle of every mesh made the attempts of a large
// mesh one thread's work of thousands of closest-point searches per event.
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "dem/fill.hpp"
#include "dem/world.hpp"
#include "geometry/mesh_motion.hpp"

namespace chutewear {

/// The world's plane walls and, of each mesh at `time`, the triangles whose bounding box comes
/// within `reach` of the box `bounds` (in the mesh's body frame; a little more for rounding).
/// For a centre inside `bounds` and r ≤ reach, overlaps(c, r) is what a test against every wall
/// and every triangle gives.
class RegionWalls {
 public:
  RegionWalls(const World& world, double time, const Box& bounds, double reach);

  /// True when the sphere (c, r) reaches into a plane wall (its centre closer than r to the
  /// plane or behind it) or comes closer than r to a triangle of a mesh.
  bool overlaps(const Vec3& c, double r) const;

 private:
  struct NearMesh {
    const TriangleMesh* mesh = nullptr;
    MeshPose pose;
    std::vector<std::uint32_t> triangles;
  };
  const World* world_;
  std::vector<NearMesh> meshes_;
};

}  // namespace chutewear
