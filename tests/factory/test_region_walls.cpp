// SPDX-License-Identifier: MIT
// RegionWalls keeps only the triangles an insertion region's newcomers can reach: its answer
// for centres inside the region must be that of a test against every wall triangle, also for a
// turning, travelling mesh and a region that reaches through the mesh.
#include <gtest/gtest.h>

#include "dem/fill.hpp"
#include "dem/region_walls.hpp"
#include "geometry/closest_point.hpp"
#include "scenarios/case_file.hpp"

namespace chutewear {
namespace {

// A conical hopper (r = 0.06 m at its top, z = 0.15, to 0.015 m at z = 0.03) and a plane wall.
const char* kHopper = R"(name: region_walls
materials:
  - {name: bead, density: 2500, shear_modulus: 1.0e6, poisson_ratio: 0.25}
  - {name: steel, density: 7800, shear_modulus: 1.0e6, poisson_ratio: 0.3}
interactions:
  - {materials: [bead, bead], restitution: 0.5, sliding_friction: 0.5}
  - {materials: [bead, steel], restitution: 0.5, sliding_friction: 0.4}
time_step: {rayleigh_fraction: 0.15}
end_time: 0.1
factories:
  - {name: feed, region: {box: {min: [0.02, 0.02, 0.12], max: [0.08, 0.08, 0.15]}}, material: bead,
     size: {uniform: [0.002, 0.003]}, count: 10}
walls:
  - {kind: plane, name: floor, material: steel, point: [0, 0, 0], normal: [0, 0, 1]}
  - kind: conical_hopper
    name: hopper
    material: steel
    top_radius: 0.06
    outlet_radius: 0.015
    height: 0.12
    segments: 24
    placement: {translate: [0.05, 0.05, 0.03]}
)";

bool every_wall(const World& w, double time, const Vec3& c, double r) {
  for (const PlaneWall& p : w.walls)
    if (dot(c - p.point, p.normal) < r) return true;
  for (const MeshWall& m : w.meshes) {
    const Vec3 cb = m.pose(time).to_body(c);
    for (std::size_t t = 0; t < m.mesh().num_triangles(); ++t) {
      const auto k = m.mesh().corners(TriangleId(t));
      if (norm2(closest_point_on_triangle(cb, k[0], k[1], k[2]).point - cb) < r * r) return true;
    }
  }
  return false;
}

TEST(RegionWalls, AnswersAsATestOfEveryTriangle) {
  Case c = read_case_text(kHopper, "region_walls.yaml");
  World& w = c.world;
  ASSERT_EQ(w.meshes.size(), 1u);
  // The hopper turns about a tilted axis and travels, so the body frame is not the world's.
  RigidMotion motion;
  motion.velocity = {0.1, -0.05, 0.02};
  motion.axis_point = {0.05, 0.05, 0.0};
  const Vec3 axis{0.3, 0.2, 1.0};
  motion.axis = (1.0 / norm(axis)) * axis;
  motion.angular_speed = 2.0;
  w.meshes[0] = MeshWall(w.meshes[0].mesh(), w.meshes[0].material(), motion);
  const double time = 0.3, reach = 0.004;
  // Boxes across the hopper's wall, inside it, above it, and one beside it that only the
  // rounding margin could keep triangles for.
  const Box boxes[] = {{{0.0, 0.0, 0.10}, {0.1, 0.1, 0.16}},
                       {{0.04, 0.04, 0.08}, {0.06, 0.06, 0.10}},
                       {{0.0, 0.0, 0.20}, {0.1, 0.1, 0.25}},
                       {{0.2, 0.2, 0.0}, {0.3, 0.3, 0.05}}};
  std::uint64_t rng = 7;
  std::size_t hits = 0, misses = 0;
  for (const Box& b : boxes) {
    const RegionWalls walls(w, time, b, reach);
    for (int k = 0; k < 4000; ++k) {
      Vec3 x{b.min.x + (b.max.x - b.min.x) * uniform01(rng),
             b.min.y + (b.max.y - b.min.y) * uniform01(rng),
             b.min.z + (b.max.z - b.min.z) * uniform01(rng)};
      // Most centres on a face of the box and radii near `reach`, where a triangle just
      // outside the box is within reach.
      const int face = static_cast<int>(8.0 * uniform01(rng));
      if (face < 6) x[face / 2] = face % 2 ? b.max[face / 2] : b.min[face / 2];
      const double r = reach * (0.8 + 0.2 * uniform01(rng));
      const bool all = every_wall(w, time, x, r);
      ASSERT_EQ(walls.overlaps(x, r), all) << "centre " << x.x << " " << x.y << " " << x.z;
      ++(all ? hits : misses);
    }
  }
  // Both answers were exercised.
  EXPECT_GT(hits, 100u);
  EXPECT_GT(misses, 100u);
}

}  // namespace
}  // namespace chutewear
