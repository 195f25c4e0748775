// SPDX-License-Identifier: MIT
// Primitives: open borders where designed, areas against the exact (polygon) formulas and the
// smooth shapes, normals on the particle side and consistently oriented, bad specs rejected.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "geometry/primitives.hpp"
#include "mesh_checks.hpp"

namespace chutewear {
namespace {

using std::numbers::pi;
using test::expect_input_error;

Vec3 centroid(const TriangleMesh& m, std::uint32_t t) {
  const auto [a, b, c] = m.corners(TriangleId(t));
  return (a + b + c) / 3.0;
}

TEST(Primitives, PlateIsExactlyItsRectangle) {
  PlateSpec s;
  s.length = 1.0;
  s.width = 0.4;
  s.triangle_size = 0.3;  // 4 × 2 cells, none longer than 0.3
  const TriangleMesh m = make_plate(s);
  EXPECT_EQ(m.num_triangles(), 2u * 4u * 2u);
  EXPECT_EQ(m.num_vertices(), 5u * 3u);
  EXPECT_NEAR(m.total_area(), 0.4, 1e-15);
  EXPECT_NEAR(m.boundary_length(), 2.8, 1e-15);
  EXPECT_TRUE(m.is_consistently_oriented());
  for (std::uint32_t t = 0; t < m.num_triangles(); ++t) {
    EXPECT_EQ(m.normal(TriangleId(t)), (Vec3{0, 0, 1}));
  }
}

TEST(Primitives, PlacedPlateTurnsItsNormal) {
  PlateSpec s;
  s.triangle_size = 0.25;
  s.placement.axis = {1, 0, 0};
  s.placement.angle_deg = 90.0;  // +z turns to −y
  s.placement.translation = {0, 0, 2};
  const TriangleMesh m = make_plate(s);
  EXPECT_NEAR(m.total_area(), 1.0, 1e-14);
  for (std::uint32_t t = 0; t < m.num_triangles(); ++t) {
    EXPECT_NEAR(norm(m.normal(TriangleId(t)) - Vec3{0, -1, 0}), 0.0, 1e-15);
    EXPECT_NEAR(centroid(m, t).y, 0.0, 1e-15);
    EXPECT_GE(centroid(m, t).z, 2.0);
  }
}

TEST(Primitives, OpenBoxHasInwardNormalsAndAnOpenTop) {
  OpenBoxSpec s;
  s.length = 1.2;
  s.width = 0.8;
  s.height = 0.5;
  s.triangle_size = 0.2;
  const TriangleMesh m = make_open_box(s);
  EXPECT_NEAR(m.total_area(), 1.2 * 0.8 + 2 * 0.5 * (1.2 + 0.8), 1e-13);
  EXPECT_NEAR(m.boundary_length(), 2 * (1.2 + 0.8), 1e-13);  // the rim only: walls are joined
  EXPECT_TRUE(m.is_consistently_oriented());
  const Vec3 inside{0, 0, 0.25};
  for (std::uint32_t t = 0; t < m.num_triangles(); ++t) {
    EXPECT_GT(dot(m.normal(TriangleId(t)), inside - centroid(m, t)), 0.0);
  }
  s.normals = NormalSide::outside;
  const TriangleMesh out = make_open_box(s);
  for (std::uint32_t t = 0; t < out.num_triangles(); ++t) {
    EXPECT_LT(dot(out.normal(TriangleId(t)), inside - centroid(out, t)), 0.0);
  }
  EXPECT_TRUE(out.is_consistently_oriented());
}

TEST(Primitives, RectangularHopperAreaIsFourTrapezoids) {
  RectangularHopperSpec s;
  s.top_length = 1.0;
  s.top_width = 0.6;
  s.outlet_length = 0.2;
  s.outlet_width = 0.1;
  s.height = 0.8;
  s.triangle_size = 0.1;
  const TriangleMesh m = make_hopper(s);
  const double slant_x = std::hypot(0.8, (0.6 - 0.1) / 2),
               slant_y = std::hypot(0.8, (1.0 - 0.2) / 2);
  const double area = (1.0 + 0.2) * slant_x + (0.6 + 0.1) * slant_y;  // 2 × ½(a + b) h each
  EXPECT_NEAR(m.total_area(), area, 1e-12);
  EXPECT_NEAR(m.boundary_length(), 2 * (1.0 + 0.6) + 2 * (0.2 + 0.1), 1e-12);  // top and outlet
  EXPECT_TRUE(m.is_consistently_oriented());
  for (std::uint32_t t = 0; t < m.num_triangles(); ++t) {
    const Vec3 c = centroid(m, t), n = m.normal(TriangleId(t));
    EXPECT_LT(dot(n, Vec3{c.x, c.y, 0}), 0.0);  // towards the axis
    EXPECT_GT(n.z, 0.0);                        // and up: particles rest on the walls
  }
  test::expect_ownership_invariants(m);
}

TEST(Primitives, ConicalHopperAreaMatchesThePolygonalFrustum) {
  ConicalHopperSpec s;
  s.top_radius = 0.5;
  s.outlet_radius = 0.1;
  s.height = 0.6;
  s.segments = 64;
  s.slant_segments = 4;
  const TriangleMesh m = make_hopper(s);
  const double half = pi / s.segments;
  // n trapezoids with parallel sides 2R sin(π/n), slant height between the chord midpoints.
  const double polygon = s.segments * (s.top_radius + s.outlet_radius) * std::sin(half) *
                         std::hypot(s.height, (s.top_radius - s.outlet_radius) * std::cos(half));
  EXPECT_NEAR(m.total_area(), polygon, 1e-12);
  const double cone =
      pi * (s.top_radius + s.outlet_radius) * std::hypot(s.height, s.top_radius - s.outlet_radius);
  EXPECT_NEAR(m.total_area() / cone, 1.0, 2e-3);
  EXPECT_NEAR(m.boundary_length(), 2 * s.segments * (0.5 + 0.1) * std::sin(half), 1e-12);
  EXPECT_TRUE(m.is_consistently_oriented());
  for (std::uint32_t t = 0; t < m.num_triangles(); ++t) {
    const Vec3 c = centroid(m, t), n = m.normal(TriangleId(t));
    EXPECT_LT(dot(n, Vec3{c.x, c.y, 0}), 0.0);
    EXPECT_GT(n.z, 0.0);
  }
}

TEST(Primitives, CylinderAreaFollowsThePolygonApproximation) {
  for (int n : {6, 24, 200}) {
    CylinderSpec s;
    s.radius = 0.3;
    s.height = 1.1;
    s.segments = n;
    s.axial_segments = 5;
    const TriangleMesh m = make_cylinder(s);
    EXPECT_EQ(m.num_triangles(), 2u * 5u * static_cast<unsigned>(n));
    EXPECT_EQ(m.num_vertices(), 6u * static_cast<unsigned>(n));
    const double polygon = n * 2 * 0.3 * std::sin(pi / n) * 1.1;
    EXPECT_NEAR(m.total_area(), polygon, 1e-12);
    // Relative shortfall against 2πRH: 1 − sin(x)/x, x = π/n, ≈ π²/(6n²).
    const double deficit = 1.0 - m.total_area() / (2 * pi * 0.3 * 1.1);
    EXPECT_NEAR(deficit, 1.0 - std::sin(pi / n) / (pi / n), 1e-12);
    EXPECT_NEAR(deficit, pi * pi / (6.0 * n * n), 0.1 * pi * pi / (6.0 * n * n));
    EXPECT_NEAR(m.boundary_length(), 2 * n * 2 * 0.3 * std::sin(pi / n), 1e-12);  // two rims
    EXPECT_TRUE(m.is_consistently_oriented());
    for (std::uint32_t t = 0; t < m.num_triangles(); ++t) {
      const Vec3 c = centroid(m, t);
      EXPECT_LT(dot(m.normal(TriangleId(t)), Vec3{c.x, c.y, 0}), 0.0);
      EXPECT_NEAR(m.normal(TriangleId(t)).z, 0.0, 1e-12);
    }
    s.normals = NormalSide::outside;
    const TriangleMesh roller = make_cylinder(s);
    for (std::uint32_t t = 0; t < roller.num_triangles(); ++t) {
      const Vec3 c = centroid(roller, t);
      EXPECT_GT(dot(roller.normal(TriangleId(t)), Vec3{c.x, c.y, 0}), 0.0);
    }
  }
}

TEST(Primitives, DiscWithAndWithoutHole) {
  DiscSpec s;
  s.radius = 0.4;
  s.segments = 48;
  s.radial_segments = 3;
  const double polygon = 0.5 * s.segments * std::sin(2 * pi / s.segments);
  const TriangleMesh full = make_disc(s);
  EXPECT_NEAR(full.total_area(), polygon * 0.4 * 0.4, 1e-13);
  EXPECT_NEAR(full.boundary_length(), 2 * 48 * 0.4 * std::sin(pi / 48), 1e-13);
  EXPECT_EQ(full.num_vertices(), 1u + 3u * 48u);
  s.hole_radius = 0.1;
  const TriangleMesh ring = make_disc(s);
  EXPECT_NEAR(ring.total_area(), polygon * (0.4 * 0.4 - 0.1 * 0.1), 1e-13);
  EXPECT_NEAR(ring.boundary_length(), 2 * 48 * (0.4 + 0.1) * std::sin(pi / 48), 1e-13);
  for (const TriangleMesh* m : {&full, &ring}) {
    EXPECT_TRUE(m->is_consistently_oriented());
    for (std::uint32_t t = 0; t < m->num_triangles(); ++t) {
      EXPECT_EQ(m->normal(TriangleId(t)), (Vec3{0, 0, 1}));
    }
    test::expect_ownership_invariants(*m);
  }
  // A sphere resting on the centre of the full disc (where 48 triangles meet): one contact.
  EXPECT_EQ(test::all_contacts(full, {0, 0, 0.01}, 0.02).size(), 1u);
}

TEST(Primitives, BadSpecsAreInputErrors) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  PlateSpec plate;
  plate.name = "chute";
  plate.length = -1;
  expect_input_error([&] { make_plate(plate); }, {"plate 'chute'", "length"});
  plate.length = nan;
  expect_input_error([&] { make_plate(plate); }, {"length"});
  plate.length = 1;
  plate.triangle_size = 1e-9;
  expect_input_error([&] { make_plate(plate); }, {"triangle_size"});
  plate.triangle_size = 0.5;
  plate.placement.angle_deg = 30;
  plate.placement.axis = {0, 0, 0};
  expect_input_error([&] { make_plate(plate); }, {"plate 'chute'", "axis"});
  OpenBoxSpec box;
  box.height = 0;
  expect_input_error([&] { make_open_box(box); }, {"box", "height"});
  RectangularHopperSpec hopper;
  hopper.outlet_length = 2.0;
  expect_input_error([&] { make_hopper(hopper); }, {"hopper", "outlet"});
  ConicalHopperSpec cone;
  cone.outlet_radius = 1.0;
  expect_input_error([&] { make_hopper(cone); }, {"outlet_radius"});
  cone.outlet_radius = 0.1;
  cone.segments = 2;
  expect_input_error([&] { make_hopper(cone); }, {"segments"});
  CylinderSpec cyl;
  cyl.axial_segments = 0;
  expect_input_error([&] { make_cylinder(cyl); }, {"cylinder", "axial_segments"});
  DiscSpec disc;
  disc.hole_radius = disc.radius;
  expect_input_error([&] { make_disc(disc); }, {"disc", "hole_radius"});
}

}  // namespace
}  // namespace chutewear
