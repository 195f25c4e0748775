// SPDX-License-Identifier: MIT
#include "dem/region_walls.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/closest_point.hpp"

namespace chutewear {

RegionWalls::RegionWalls(const World& world, double time, const Box& bounds, double reach)
    : world_(&world) {
  for (const MeshWall& m : world.meshes) {
    NearMesh near{&m.mesh(), m.pose(time), {}};
    // The body-frame box of the region's corners holds every body-frame point of the region
    // (a rigid motion is affine, the box convex).
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner{(k & 1) ? bounds.max.x : bounds.min.x,
                        (k & 2) ? bounds.max.y : bounds.min.y,
                        (k & 4) ? bounds.max.z : bounds.min.z};
      const Vec3 b = near.pose.to_body(corner);
      for (int d = 0; d < 3; ++d) {
        lo[d] = std::min(lo[d], b[d]);
        hi[d] = std::max(hi[d], b[d]);
      }
    }
    // A triangle's closest point to a centre lies in the triangle's bounding box, so a box
    // farther than `reach` from the region's cannot be touched; the margin covers the rounding
    // of the transforms and of the closest-point search.
    double scale = 1.0;
    for (int d = 0; d < 3; ++d) scale = std::max({scale, std::abs(lo[d]), std::abs(hi[d])});
    const double margin = reach * (1.0 + 1e-6) + 1e-9 * scale;
    const TriangleMesh& mesh = m.mesh();
    for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
      const auto c = mesh.corners(TriangleId(t));
      double gap2 = 0.0;
      for (int d = 0; d < 3; ++d) {
        const double t_lo = std::min({c[0][d], c[1][d], c[2][d]});
        const double t_hi = std::max({c[0][d], c[1][d], c[2][d]});
        const double gap = std::max({0.0, t_lo - hi[d], lo[d] - t_hi});
        gap2 += gap * gap;
      }
      if (gap2 < margin * margin) near.triangles.push_back(static_cast<std::uint32_t>(t));
    }
    meshes_.push_back(std::move(near));
  }
}

bool RegionWalls::overlaps(const Vec3& c, double r) const {
  for (const PlaneWall& w : world_->walls)
    if (dot(c - w.point, w.normal) < r) return true;
  for (const NearMesh& m : meshes_) {
    const Vec3 cb = m.pose.to_body(c);
    for (std::uint32_t t : m.triangles) {
      const auto k = m.mesh->corners(TriangleId(t));
      if (norm2(closest_point_on_triangle(cb, k[0], k[1], k[2]).point - cb) < r * r) return true;
    }
  }
  return false;
}

}  // namespace chutewear
