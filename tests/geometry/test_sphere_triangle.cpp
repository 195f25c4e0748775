// SPDX-License-Identifier: MIT
// Sphere–mesh contacts (PHYSICS.md A7): one contact on a flat triangulated plate everywhere,
// including exactly over shared edges and vertices; single contacts on a convex box edge and
// corner; one contact per wall in a concave corner.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "geometry/primitives.hpp"
#include "geometry/sphere_triangle.hpp"
#include "mesh_checks.hpp"

namespace chutewear {
namespace {

using test::all_contacts;

constexpr double kRadius = 0.005;

// Sample positions on a mesh: every vertex, points at 1/2 and 1/3 of every edge, every centroid.
std::vector<Vec3> feature_points(const TriangleMesh& m) {
  std::vector<Vec3> out(m.vertices().begin(), m.vertices().end());
  for (std::size_t t = 0; t < m.num_triangles(); ++t) {
    const auto [a, b, c] = m.corners(TriangleId(static_cast<std::uint32_t>(t)));
    out.push_back((a + b + c) / 3.0);
    const Vec3 corner[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
      out.push_back(0.5 * corner[k] + 0.5 * corner[(k + 1) % 3]);
      out.push_back((2.0 * corner[k] + corner[(k + 1) % 3]) / 3.0);
    }
  }
  return out;
}

// A sphere at height h over every sample point of a flat mesh with unit normal n through p0:
// exactly one contact, the plane's normal and the plane's overlap.
void expect_plane_behaviour(const TriangleMesh& m, const std::vector<Vec3>& points, const Vec3& n,
                            const Vec3& p0) {
  for (const Vec3& p : points) {
    for (double h : {0.001, 0.004, 0.00499}) {
      const Vec3 c = p + h * n;
      const auto contacts = all_contacts(m, c, kRadius);
      ASSERT_EQ(contacts.size(), 1u) << "at (" << p.x << ", " << p.y << ", " << p.z << ") h " << h;
      const SphereTriangleContact& k = contacts[0].second;
      EXPECT_NEAR(k.overlap, kRadius - dot(c - p0, n), 1e-13);
      EXPECT_NEAR(norm(k.normal - n), 0.0, 1e-9);
    }
  }
}

PlateSpec chute_plate() {
  PlateSpec s;
  s.length = 0.3;
  s.width = 0.15;
  s.triangle_size = 0.0125;  // 24 × 12 cells, 576 triangles
  return s;
}

TEST(SphereTriangle, FlatPlateGivesOneContactOverEveryEdgeVertexAndFace) {
  const TriangleMesh m = make_plate(chute_plate());
  ASSERT_EQ(m.num_triangles(), 576u);
  expect_plane_behaviour(m, feature_points(m), {0, 0, 1}, {0, 0, 0});
}

TEST(SphereTriangle, FlatPlateGivesOneContactOnARegularGrid) {
  const TriangleMesh m = make_plate(chute_plate());
  std::vector<Vec3> grid;
  // 1/4 of the cell size: every fourth line runs exactly along the mesh's grid lines.
  for (int i = 0; i <= 96; ++i) {
    for (int j = 0; j <= 48; ++j) grid.push_back({0.3 * i / 96, 0.15 * j / 48, 0.0});
  }
  expect_plane_behaviour(m, grid, {0, 0, 1}, {0, 0, 0});
}

TEST(SphereTriangle, InclinedPlateGivesOneContactEverywhere) {
  // The chute of the benchmark: 45°, normal (1, 0, 1)/√2.
  PlateSpec s = chute_plate();
  s.placement.axis = {0, 1, 0};
  s.placement.angle_deg = 45.0;
  s.placement.translation = {0.1, -0.2, 0.3};
  const TriangleMesh m = make_plate(s);
  const Vec3 n{std::sqrt(0.5), 0, std::sqrt(0.5)};
  expect_plane_behaviour(m, feature_points(m), n, m.vertices()[0]);
}

TEST(SphereTriangle, InclinedPlateGivesOneContactWhateverTheTriangleOrder) {
  PlateSpec s = chute_plate();
  s.placement.axis = {0, 1, 0};
  s.placement.angle_deg = 45.0;
  const TriangleMesh plate = make_plate(s);
  const Vec3 n{std::sqrt(0.5), 0, std::sqrt(0.5)};
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<Triangle> tris(plate.triangles().begin(), plate.triangles().end());
    std::shuffle(tris.begin(), tris.end(), rng);
    for (auto& t : tris) std::rotate(t.begin(), t.begin() + trial % 3, t.end());
    const TriangleMesh m = build_mesh(
        "shuffled", std::vector<Vec3>(plate.vertices().begin(), plate.vertices().end()), tris);
    expect_plane_behaviour(m, feature_points(m), n, m.vertices()[0]);
  }
}

TEST(SphereTriangle, SphereRollingAlongSharedEdgesKeepsOneContact) {
  const TriangleMesh m = make_plate(chute_plate());
  std::vector<Vec3> path;
  // Along a row of shared edges (y = 5 cells), along the diagonals of a row of cells, and
  // along a random-looking line crossing many edges and vertices.
  for (int i = 0; i <= 3000; ++i) {
    const double s = i / 3000.0;
    path.push_back({0.3 * s, 0.0125 * 5, 0});
    path.push_back({0.0125 * 3 + 0.0125 * 8 * s, 0.0125 * 2 + 0.0125 * 8 * s, 0});
    path.push_back({0.3 * s, 0.15 * (0.1 + 0.8 * s * s), 0});
  }
  expect_plane_behaviour(m, path, {0, 0, 1}, {0, 0, 0});
}

TEST(SphereTriangle, NoContactWhenApartOrBeyondTheRim) {
  const TriangleMesh m = make_plate(chute_plate());
  EXPECT_TRUE(all_contacts(m, {0.1, 0.1, 0.006}, kRadius).empty());
  EXPECT_TRUE(all_contacts(m, {0.1, 0.1, 0.005}, kRadius).empty());     // just touching
  EXPECT_TRUE(all_contacts(m, {-0.004, 0.1, 0.004}, kRadius).empty());  // 5.66 mm from the rim
}

TEST(SphereTriangle, SphereBeyondThePlateRimTouchesTheRimOnce) {
  const TriangleMesh m = make_plate(chute_plate());
  // Beside the edge x = 0, at the height of the plate, at and between rim vertices.
  for (int j = 0; j <= 120; ++j) {
    const Vec3 c{-0.003, 0.15 * j / 120, 0.0};
    const auto contacts = all_contacts(m, c, kRadius);
    ASSERT_EQ(contacts.size(), 1u) << j;
    EXPECT_NEAR(contacts[0].second.overlap, kRadius - 0.003, 1e-13);
    EXPECT_NEAR(norm(contacts[0].second.normal - Vec3{-1, 0, 0}), 0.0, 1e-12);
  }
  // Diagonally off the plate corner (0, 0): the corner vertex.
  const Vec3 c{-0.002, -0.002, 0.001};
  const auto contacts = all_contacts(m, c, kRadius);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_NEAR(contacts[0].second.overlap, kRadius - norm(c), 1e-13);
  EXPECT_GE(static_cast<int>(contacts[0].second.region), 4);  // a vertex region
}

OpenBoxSpec unit_box() {
  OpenBoxSpec s;  // x, y ∈ [−0.5, 0.5], z ∈ [0, 1], open top
  s.triangle_size = 0.25;
  return s;
}

// Closest point of the solid box [−0.5, 0.5]² × [0, 1] to a point outside it.
Vec3 clamp_to_box(const Vec3& c) {
  return {std::clamp(c.x, -0.5, 0.5), std::clamp(c.y, -0.5, 0.5), std::clamp(c.z, 0.0, 1.0)};
}

TEST(SphereTriangle, ConvexBoxEdgeGivesOneContactPointingFromTheEdge) {
  const TriangleMesh m = make_open_box(unit_box());
  const double r = 0.1, d = 0.05;
  // Around the bottom edge y = −0.5, z = 0, from below the floor (φ < 0) over the edge to
  // beside the wall (φ > 90°), at and between the edge's vertices.
  for (int i = 0; i <= 40; ++i) {
    const double x = -0.5 + i / 40.0;
    for (int a = -40; a <= 130; a += 5) {
      const double phi = a * std::numbers::pi / 180.0;
      const Vec3 c{x, -0.5 - d * std::sin(phi), -d * std::cos(phi)};
      const auto contacts = all_contacts(m, c, r);
      ASSERT_EQ(contacts.size(), 1u) << "x " << x << " phi " << a;
      const Vec3 q = clamp_to_box(c);
      const double dist = norm(c - q);
      EXPECT_NEAR(contacts[0].second.overlap, r - dist, 1e-12);
      EXPECT_NEAR(norm(contacts[0].second.normal - (c - q) / dist), 0.0, 1e-9);
      if (a > 0 && a < 90) {
        EXPECT_NE(contacts[0].second.region, TriangleRegion::face);
      }
    }
  }
}

TEST(SphereTriangle, ConvexBoxCornerGivesOneContact) {
  const TriangleMesh m = make_open_box(unit_box());
  const double r = 0.1;
  const Vec3 corner{-0.5, -0.5, 0.0};
  const Vec3 u = Vec3{-1, -1, -1} / std::sqrt(3.0);
  const Vec3 c = corner + 0.05 * u;
  const auto contacts = all_contacts(m, c, r);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_NEAR(contacts[0].second.overlap, 0.05, 1e-12);
  EXPECT_NEAR(norm(contacts[0].second.normal - u), 0.0, 1e-12);
  EXPECT_EQ(norm(contacts[0].second.point - corner), 0.0);
}

// Random centres outside the unit box within reach: one contact, at the nearest surface point.
void expect_outside_behaviour(const TriangleMesh& m, int count, unsigned seed) {
  const double r = 0.1;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uxy(-0.62, 0.62), uz(-0.12, 0.85);
  int tested = 0;
  while (tested < count) {
    const Vec3 c{uxy(rng), uxy(rng), uz(rng)};
    const Vec3 q = clamp_to_box(c);
    const double dist = norm(c - q);
    if (dist < 1e-6 || dist >= r) continue;  // inside the box, on it, or out of reach
    ++tested;
    const auto contacts = all_contacts(m, c, r);
    ASSERT_EQ(contacts.size(), 1u) << c.x << " " << c.y << " " << c.z;
    EXPECT_NEAR(contacts[0].second.overlap, r - dist, 1e-12);
    EXPECT_NEAR(norm(contacts[0].second.normal - (c - q) / dist), 0.0, 1e-9);
  }
}

// Random centres inside the unit box: one contact per wall within reach, with its normal.
void expect_inside_behaviour(const TriangleMesh& m, int count, unsigned seed) {
  const double r = 0.1;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uxy(-0.499, 0.499), uz(0.001, 0.9);
  for (int i = 0; i < count; ++i) {
    const Vec3 c{uxy(rng), uxy(rng), uz(rng)};
    // Distances to the five walls and their inward normals.
    const std::pair<double, Vec3> walls[5] = {{c.z, {0, 0, 1}},
                                              {c.x + 0.5, {1, 0, 0}},
                                              {0.5 - c.x, {-1, 0, 0}},
                                              {c.y + 0.5, {0, 1, 0}},
                                              {0.5 - c.y, {0, -1, 0}}};
    std::size_t expected = 0;
    for (const auto& w : walls) expected += w.first < r ? 1 : 0;
    const auto contacts = all_contacts(m, c, r);
    ASSERT_EQ(contacts.size(), expected) << c.x << " " << c.y << " " << c.z;
    for (const auto& [t, k] : contacts) {
      const auto* w = std::find_if(std::begin(walls), std::end(walls), [&](const auto& wall) {
        return norm(wall.second - k.normal) < 1e-12;
      });
      ASSERT_NE(w, std::end(walls));
      EXPECT_NEAR(k.overlap, r - w->first, 1e-12);
    }
  }
}

TEST(SphereTriangle, RandomPointsOutsideTheBoxGetOneContactWithTheNearestSurfacePoint) {
  expect_outside_behaviour(make_open_box(unit_box()), 4000, 7);
}

TEST(SphereTriangle, ConcaveCornerInsideTheBoxGivesOneContactPerWall) {
  const TriangleMesh m = make_open_box(unit_box());
  expect_inside_behaviour(m, 4000, 11);
  // In the corner itself: floor and two walls.
  EXPECT_EQ(all_contacts(m, {-0.45, -0.45, 0.05}, 0.1).size(), 3u);
}

TEST(SphereTriangle, ConvexEdgeTiesGiveOneContactWhateverTheTriangleOrder) {
  // Owners are the largest ids, so a different triangle order moves every tie to another
  // triangle. Centres exactly below / beside the edge's vertices are the hardest ties.
  const TriangleMesh box = make_open_box(unit_box());
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Triangle> tris(box.triangles().begin(), box.triangles().end());
    std::shuffle(tris.begin(), tris.end(), rng);
    for (auto& t : tris) std::rotate(t.begin(), t.begin() + trial % 3, t.end());
    const TriangleMesh m = build_mesh(
        "shuffled", std::vector<Vec3>(box.vertices().begin(), box.vertices().end()), tris);
    for (int i = 0; i <= 4; ++i) {
      const double x = -0.5 + 0.25 * i;
      for (const Vec3& c : {Vec3{x, -0.5, -0.05}, Vec3{x, -0.55, 0.0}, Vec3{x, -0.55, 0.25},
                            Vec3{x, -0.5 - 0.05 * std::sqrt(0.5), -0.05 * std::sqrt(0.5)},
                            Vec3{x, 0.0, -0.05}, Vec3{-0.55, x, 0.5}}) {
        const auto contacts = all_contacts(m, c, 0.1);
        ASSERT_EQ(contacts.size(), 1u) << trial << ": " << c.x << " " << c.y << " " << c.z;
        EXPECT_NEAR(contacts[0].second.overlap, 0.05, 1e-12);
      }
    }
    expect_outside_behaviour(m, 300, 100 + trial);
    expect_inside_behaviour(m, 300, 200 + trial);
  }
}

TEST(SphereTriangle, ExactlyOverAFloorVertexBesideAWallGivesFloorAndWall) {
  OpenBoxSpec s = unit_box();
  s.triangle_size = 0.05;
  const TriangleMesh m = make_open_box(s);
  const double r = 0.1;
  int tested = 0;
  for (std::uint32_t v = 0; v < m.num_vertices(); ++v) {
    const Vec3& p = m.vertices()[v];
    // Floor vertices one row from the wall y = −0.5, away from the other walls.
    if (p.z != 0.0 || std::abs(p.x) > 0.31 || p.y > -0.44 || p.y < -0.46) continue;
    ++tested;
    const auto contacts = all_contacts(m, p + Vec3{0, 0, 0.05}, r);
    ASSERT_EQ(contacts.size(), 2u) << p.x << " " << p.y;
    for (const auto& [t, k] : contacts) {
      const bool floor = norm(k.normal - Vec3{0, 0, 1}) < 1e-12;
      const bool wall = norm(k.normal - Vec3{0, 1, 0}) < 1e-12;
      EXPECT_TRUE(floor || wall);
      EXPECT_NEAR(k.overlap, floor ? 0.05 : r - (p.y + 0.5), 1e-12);
    }
  }
  EXPECT_EQ(tested, 13);  // x = −0.3, −0.25, …, 0.3 on the 0.05 grid
}

TEST(SphereTriangle, FaceContactFromTheBackSideHasTheReversedNormal) {
  const TriangleMesh m = make_plate(chute_plate());
  const auto contacts = all_contacts(m, {0.1, 0.1, -0.003}, kRadius);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].second.normal, (Vec3{0, 0, -1}));
  EXPECT_NEAR(contacts[0].second.overlap, 0.002, 1e-15);
}

}  // namespace
}  // namespace chutewear
