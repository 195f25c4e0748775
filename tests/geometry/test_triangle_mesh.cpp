// SPDX-License-Identifier: MIT
// build_mesh: vertex merging, validation messages, adjacency, and edge/vertex ownership.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "geometry/primitives.hpp"
#include "geometry/triangle_mesh.hpp"
#include "mesh_checks.hpp"

namespace chutewear {
namespace {

using test::expect_input_error;
using test::expect_ownership_invariants;

TriangleId tid(std::uint32_t i) {
  return TriangleId(i);
}

// Unit square in z = 0 as two triangles sharing the diagonal 0–2.
TriangleMesh unit_square() {
  return build_mesh("square", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}});
}

TEST(TriangleMesh, NormalsAreasAndAdjacency) {
  const TriangleMesh m = unit_square();
  ASSERT_EQ(m.num_vertices(), 4u);
  ASSERT_EQ(m.num_triangles(), 2u);
  for (std::uint32_t t = 0; t < 2; ++t) {
    EXPECT_EQ(m.normal(tid(t)), (Vec3{0, 0, 1}));
    EXPECT_DOUBLE_EQ(m.area(tid(t)), 0.5);
  }
  EXPECT_DOUBLE_EQ(m.total_area(), 1.0);
  // Edge 2 of triangle 0 (2→0) is edge 0 of triangle 1 (0→2).
  ASSERT_EQ(m.edge_neighbours(tid(0), 2).size(), 1u);
  EXPECT_EQ(m.edge_neighbours(tid(0), 2)[0], tid(1));
  EXPECT_EQ(m.edge_neighbours(tid(1), 0)[0], tid(0));
  EXPECT_TRUE(m.edge_neighbours(tid(0), 0).empty());
  EXPECT_EQ(m.vertex_triangles(0).size(), 2u);
  EXPECT_EQ(m.vertex_triangles(1).size(), 1u);
  EXPECT_EQ(m.vertex_neighbours(0).size(), 3u);
  EXPECT_EQ(m.edge_kind(tid(0), 2), EdgeKind::coplanar);
  EXPECT_EQ(m.edge_kind(tid(0), 0), EdgeKind::boundary);
  EXPECT_FALSE(m.edge_active(tid(0), 2));
  EXPECT_FALSE(m.edge_active(tid(1), 0));
  EXPECT_TRUE(m.edge_active(tid(0), 0));
  EXPECT_EQ(m.num_boundary_edges(), 4u);
  EXPECT_DOUBLE_EQ(m.boundary_length(), 4.0);
  EXPECT_TRUE(m.is_consistently_oriented());
  EXPECT_TRUE(m.is_coplanar_neighbour(tid(0), tid(1)));
  EXPECT_FALSE(m.is_coplanar_neighbour(tid(0), tid(0)));
  expect_ownership_invariants(m);
}

TEST(TriangleMesh, MergesDuplicateVerticesOfATriangleSoup) {
  const TriangleMesh m = build_mesh_from_facets(
      "soup", {{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}}, {{{0, 0, 0}, {1, 1, 0}, {0, 1, 0}}}});
  EXPECT_EQ(m.num_vertices(), 4u);
  EXPECT_EQ(m.edge_kind(tid(0), 2), EdgeKind::coplanar);
}

TEST(TriangleMesh, MergeToleranceIsRelativeToTheMeshSize) {
  // A 1 mm square whose shared corners differ by 1e-10 m (1e-7 of the size): merged.
  const double s = 1e-3;
  auto soup = [&](double eps) {
    return std::vector<std::array<Vec3, 3>>{{{{0, 0, 0}, {s, 0, 0}, {s, s, 0}}},
                                            {{{eps, 0, 0}, {s, s + eps, 0}, {0, s, 0}}}};
  };
  EXPECT_EQ(build_mesh_from_facets("fine", soup(1e-10)).num_vertices(), 4u);
  // 1e-8 m is 1e-5 of the size, above the default 1e-6: kept apart.
  EXPECT_EQ(build_mesh_from_facets("apart", soup(1e-8)).num_vertices(), 6u);
  MeshOptions loose;
  loose.merge_tolerance = 1e-4;
  EXPECT_EQ(build_mesh_from_facets("loose", soup(1e-8), loose).num_vertices(), 4u);
}

TEST(TriangleMesh, RejectsBadInputNamingTheSource) {
  MeshOptions opt;
  opt.source = "walls.stl";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expect_input_error([&] { build_mesh("m", {{0, 0, 0}}, {}, opt); }, {"walls.stl", "no triangles"});
  expect_input_error(
      [&] {
        build_mesh("m", {{0, 0, 0}, {1, 0, 0}, {0, nan, 0}}, {{0, 1, 2}}, opt);
      },
      {"walls.stl", "vertex 2", "non-finite"});
  expect_input_error(
      [&] {
        build_mesh("m", {{0, 0, 0}, {inf, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}, opt);
      },
      {"walls.stl", "non-finite"});
  expect_input_error(
      [&] {
        build_mesh("m", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{0, 1, 2}}, opt);
      },
      {"walls.stl", "triangle 0", "degenerate"});
  expect_input_error(
      [&] {
        build_mesh("m", {{0, 0, 0}, {1, 0, 0}}, {{0, 1, 1}}, opt);
      },
      {"walls.stl", "degenerate"});
  expect_input_error(
      [&] {
        build_mesh("m", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 3}}, opt);
      },
      {"walls.stl", "vertex 3"});
  expect_input_error(
      [&] {
        build_mesh("m", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {1, 2, 0}}, opt);
      },
      {"walls.stl", "triangles 0 and 1", "same three vertices"});
  // A sliver whose short edge is below the merge tolerance collapses when merged.
  expect_input_error(
      [&] {
        build_mesh("m", {{0, 0, 0}, {1, 0, 0}, {1, 1e-9, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}},
                   opt);
      },
      {"walls.stl", "triangle 0", "merge"});
  // Without a source, the mesh name is used.
  expect_input_error([&] { build_mesh("chute", {}, {}); }, {"mesh 'chute'"});
}

TEST(TriangleMesh, CreaseEdgeIsActiveOnExactlyOneTriangle) {
  // Two triangles folded at 90° along the x axis.
  const TriangleMesh m =
      build_mesh("fold", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 1, 2}, {1, 0, 3}});
  EXPECT_EQ(m.edge_kind(tid(0), 0), EdgeKind::crease);
  EXPECT_FALSE(m.edge_active(tid(0), 0));
  EXPECT_TRUE(m.edge_active(tid(1), 0));  // the larger id owns it
  EXPECT_FALSE(m.is_coplanar_neighbour(tid(0), tid(1)));
  expect_ownership_invariants(m);
}

TEST(TriangleMesh, CoplanarDespiteInconsistentWindingButNotWhenFoldedBack) {
  // Second triangle wound the other way (normal −z), still in the plane on the other side.
  const TriangleMesh flipped =
      build_mesh("flip", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 3, 2}});
  EXPECT_EQ(flipped.edge_kind(tid(0), 2), EdgeKind::coplanar);
  EXPECT_FALSE(flipped.is_consistently_oriented());
  // Second triangle folded back onto the first (same side of the shared edge): a knife edge.
  const TriangleMesh folded =
      build_mesh("fold", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 0.5, 0}}, {{0, 1, 2}, {0, 2, 3}});
  EXPECT_EQ(folded.edge_kind(tid(0), 2), EdgeKind::crease);
  expect_ownership_invariants(folded);
}

TEST(TriangleMesh, CoplanarToleranceIsConfigurable) {
  // Two triangles sharing the y axis, at an angle θ with 1 − cos θ = 2e-5.
  const double theta = std::acos(1.0 - 2e-5);
  const std::vector<Vec3> verts = {
      {0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {-std::cos(theta), 0, std::sin(theta)}};
  const TriangleMesh strict = build_mesh("a", verts, {{0, 2, 1}, {0, 1, 3}});
  EXPECT_EQ(strict.edge_kind(tid(0), 2), EdgeKind::crease);
  MeshOptions loose;
  loose.coplanar_tolerance = 1e-4;
  const TriangleMesh relaxed = build_mesh("b", verts, {{0, 2, 1}, {0, 1, 3}}, loose);
  EXPECT_EQ(relaxed.edge_kind(tid(0), 2), EdgeKind::coplanar);
  EXPECT_TRUE(relaxed.is_coplanar_neighbour(tid(0), tid(1)));
}

TEST(TriangleMesh, ClosedCubeHasNoBoundaryAndOneOwnerPerFeature) {
  const std::vector<Vec3> v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                               {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  // Outward normals, counter-clockwise seen from outside.
  const std::vector<Triangle> t = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7},
                                   {0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5},
                                   {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  const TriangleMesh cube = build_mesh("cube", v, t);
  EXPECT_EQ(cube.num_boundary_edges(), 0u);
  EXPECT_TRUE(cube.is_consistently_oriented());
  EXPECT_DOUBLE_EQ(cube.total_area(), 6.0);
  int coplanar = 0, crease = 0;
  for (std::uint32_t i = 0; i < 12; ++i) {
    for (int k = 0; k < 3; ++k) {
      (cube.edge_kind(tid(i), k) == EdgeKind::coplanar ? coplanar : crease)++;
    }
  }
  EXPECT_EQ(coplanar, 12);  // 6 face diagonals, seen from both sides
  EXPECT_EQ(crease, 24);    // 12 cube edges, seen from both sides
  expect_ownership_invariants(cube);
  for (std::uint32_t i = 0; i < 8; ++i) EXPECT_FALSE(cube.vertex_flat(i));
}

TEST(TriangleMesh, OwnershipInvariantsHoldOnEveryPrimitive) {
  PlateSpec plate;
  plate.length = 0.3;
  plate.width = 0.15;
  plate.triangle_size = 0.02;
  expect_ownership_invariants(make_plate(plate));
  OpenBoxSpec box;
  box.triangle_size = 0.3;
  expect_ownership_invariants(make_open_box(box));
  RectangularHopperSpec hopper;
  hopper.triangle_size = 0.25;
  expect_ownership_invariants(make_hopper(hopper));
  expect_ownership_invariants(make_hopper(ConicalHopperSpec{}));
  CylinderSpec cyl;
  cyl.axial_segments = 3;
  expect_ownership_invariants(make_cylinder(cyl));
  DiscSpec disc;
  disc.radial_segments = 3;
  expect_ownership_invariants(make_disc(disc));
  disc.hole_radius = 0.1;
  expect_ownership_invariants(make_disc(disc));
}

TEST(TriangleMesh, FlatInteriorVertexIsOwnedByNoTriangle) {
  PlateSpec plate;
  plate.length = 1.0;
  plate.width = 1.0;
  plate.triangle_size = 0.5;
  const TriangleMesh m = make_plate(plate);
  // The centre vertex (0.5, 0.5, 0) is inside the flat plate.
  for (std::uint32_t v = 0; v < m.num_vertices(); ++v) {
    if (m.vertices()[v] == Vec3{0.5, 0.5, 0}) {
      EXPECT_TRUE(m.vertex_flat(v));
      for (TriangleId t : m.vertex_triangles(v)) {
        for (int j = 0; j < 3; ++j) {
          if (m.triangle(t)[j] == v) {
            EXPECT_FALSE(m.vertex_active(t, j));
          }
        }
      }
      return;
    }
  }
  ADD_FAILURE() << "centre vertex not found";
}

}  // namespace
}  // namespace chutewear
