// SPDX-License-Identifier: MIT
// ChuteFem, the plate FEM under a flat DEM chute mesh: the result does not depend on how the
// plate is placed in the world, a thin clamped square plate deflects as Kirchhoff theory says,
// the triangle loads reach the FEM with their total force intact, vertex displacements are the
// FEM's nodal ones where the nodes coincide, and a mesh that is not flat is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "coupling/chute_fem.hpp"
#include "fem/constraints.hpp"
#include "fem/plate_mesh.hpp"
#include "geometry/primitives.hpp"
#include "record.hpp"

namespace chutewear {
namespace {

// 1 m × 1 m × 10 mm steel, no liner, 20 × 20 cells (a/t = 100: thin).
constexpr double kSide = 1.0, kThickness = 0.01, kPressure = 1000.0;

TriangleMesh plate_mesh(const RigidTransform& placement = {}) {
  PlateSpec spec;
  spec.length = spec.width = kSide;
  spec.triangle_size = kSide / 20;
  spec.placement = placement;
  return make_plate(spec);
}

RigidTransform tilted(const Vec3& axis, double angle_deg) {
  RigidTransform r;
  r.axis = axis;
  r.angle_deg = angle_deg;
  return r;
}

ChuteFemSpec thin_steel_plate() {
  ChuteFemSpec spec;
  spec.plate_thickness = kThickness;
  spec.liner_thickness = 0.0;
  spec.elements_through = 2;
  spec.support = ChuteSupport::clamped_edges;
  return spec;
}

// Pressure p on the surface: force p·A·(−n) on each triangle, towards the plate.
std::vector<Vec3> uniform_pressure(const TriangleMesh& m, double p) {
  std::vector<Vec3> f;
  for (std::size_t t = 0; t < m.num_triangles(); ++t) {
    const auto id = TriangleId(static_cast<std::uint32_t>(t));
    f.push_back(-p * m.area(id) * m.normal(id));
  }
  return f;
}

double max_norm(const std::vector<Vec3>& v) {
  double m = 0.0;
  for (const Vec3& x : v) m = std::max(m, norm(x));
  return m;
}

// Index of the vertex of `m` at `p` (within 1e-9 m), or −1.
int vertex_at(const TriangleMesh& m, const Vec3& p) {
  for (std::size_t v = 0; v < m.num_vertices(); ++v)
    if (norm(m.vertices()[v] - p) < 1e-9) return static_cast<int>(v);
  return -1;
}

TEST(ChuteFem, InclinedPlateDeflectsAsTheLevelOne) {
  const TriangleMesh level = plate_mesh();
  const RigidTransform r = tilted({0, 1, 0}, 30);
  const TriangleMesh inclined = plate_mesh(r);
  ChuteFem fem_level(level, thin_steel_plate(), "level");
  ChuteFem fem_inclined(inclined, thin_steel_plate(), "inclined");
  const ChuteFemSolution a = fem_level.solve(uniform_pressure(level, kPressure));
  const ChuteFemSolution b = fem_inclined.solve(uniform_pressure(inclined, kPressure));
  // Same plate, same load in its own frame: only rounding differs (the stiffness is the same
  // matrix; 1e-9 leaves six orders of magnitude above it).
  const double w = a.extremes.displacement.value;
  EXPECT_NEAR(b.extremes.displacement.value / w, 1.0, 1e-9);
  // Vertex by vertex: the inclined plate's displacement is the level one rotated.
  double worst = 0.0;
  for (std::size_t v = 0; v < level.num_vertices(); ++v) {
    const int u = vertex_at(inclined, r.apply(level.vertices()[v]));
    ASSERT_GE(u, 0) << "vertex " << v;
    worst = std::max(worst, norm(b.vertex_displacement[static_cast<std::size_t>(u)] -
                                 r.rotate(a.vertex_displacement[v])));
  }
  EXPECT_LT(worst / w, 1e-9);
  test::record("max_displacement_level_m", w);
  test::record("relative_difference", std::abs(b.extremes.displacement.value / w - 1));
  test::record("vertex_field_difference", worst / w);
}

TEST(ChuteFem, PlateTurnedInItsPlaneDeflectsAsTheAxisAlignedOne) {
  // A square has no principal axis (equal second moments): the plate frame must still follow
  // the mesh's edges, or the FEM plate is the square's bounding box at another angle.
  const TriangleMesh aligned = plate_mesh();
  const TriangleMesh turned = plate_mesh(tilted({0, 0, 1}, 30));
  ChuteFem fem_aligned(aligned, thin_steel_plate(), "aligned");
  ChuteFem fem_turned(turned, thin_steel_plate(), "turned");
  const double w =
      fem_aligned.solve(uniform_pressure(aligned, kPressure)).extremes.displacement.value;
  const double w_turned =
      fem_turned.solve(uniform_pressure(turned, kPressure)).extremes.displacement.value;
  test::record("turned_over_aligned", w_turned / w);
  EXPECT_TRUE(fem_turned.nodes_coincide());
  EXPECT_NEAR(w_turned / w, 1.0, 1e-9);
}

TEST(ChuteFem, ClampedSquarePlateMatchesKirchhoff) {
  const TriangleMesh m = plate_mesh();
  const ChuteFemSpec spec = thin_steel_plate();
  ChuteFem fem(m, spec, "plate");
  const ChuteFemSolution s = fem.solve(uniform_pressure(m, kPressure));
  const int centre = vertex_at(m, {0.5 * kSide, 0.5 * kSide, 0.0});
  ASSERT_GE(centre, 0);
  const double w = -s.vertex_displacement[static_cast<std::size_t>(centre)].z;
  // Timoshenko & Woinowsky-Krieger, Theory of Plates and Shells (1959), Table 35: clamped
  // square plate, w_max = 0.00126 q a⁴ / D, D = E t³ / (12 (1 − ν²)). At t/a = 0.01 shear
  // deformation adds < 0.1 %, the table's value is rounded (0.001265, PHYSICS.md C7: 0.4 %),
  // and 50 mm hex20 elements, 2 through the thickness, come out 1.5 % below 0.001265
  // (docs/validation-fem.md): 3 % holds all of it.
  const double e = spec.plate.youngs_modulus, nu = spec.plate.poisson_ratio;
  const double d = e * std::pow(kThickness, 3) / (12 * (1 - nu * nu));
  const double kirchhoff = 0.00126 * kPressure * std::pow(kSide, 4) / d;
  EXPECT_NEAR(w / kirchhoff, 1.0, 0.03);
  // The centre is the deepest point.
  EXPECT_NEAR(s.extremes.displacement.value / w, 1.0, 1e-3);
  test::record("centre_deflection_m", w);
  test::record("kirchhoff_m", kirchhoff);
  test::record("ratio", w / kirchhoff);
}

TEST(ChuteFem, AppliedForceIsTheSumOfTheTriangleForces) {
  const RigidTransform r = tilted({0, 1, 0}, 30);
  const TriangleMesh m = plate_mesh(r);
  ChuteFem fem(m, thin_steel_plate(), "plate");
  // Pressure plus a shear traction down the slope that grows along the plate.
  std::vector<Vec3> f = uniform_pressure(m, kPressure);
  const Vec3 downhill = r.rotate({1, 0, 0});
  Vec3 total;
  for (std::size_t t = 0; t < f.size(); ++t) {
    const auto id = TriangleId(static_cast<std::uint32_t>(t));
    const auto c = m.corners(id);
    const double x = dot((c[0] + c[1] + c[2]) / 3, downhill);
    f[t] += 300.0 * x * m.area(id) * downhill;
    total += f[t];
  }
  const ChuteFemSolution s = fem.solve(f);
  // add_triangle_loads preserves each triangle's total exactly up to rounding of 800 sums.
  EXPECT_LT(norm(s.applied_force - total), 1e-12 * norm(total));
  test::record("relative_force_error", norm(s.applied_force - total) / norm(total));
}

TEST(ChuteFem, CoincidentVerticesTakeTheNodalDisplacement) {
  const TriangleMesh m = plate_mesh(tilted({0, 1, 0}, 30));
  ChuteFem fem(m, thin_steel_plate(), "plate");
  ASSERT_TRUE(fem.nodes_coincide());
  EXPECT_EQ(fem.elements_x(), 20);
  EXPECT_EQ(fem.elements_y(), 20);
  const ChuteFemSolution s = fem.solve(uniform_pressure(m, kPressure));
  const fem::Mesh world = fem.world_mesh();
  const fem::NodalFields fields = fem.world_fields(s.fields);
  const double w = max_norm(s.vertex_displacement);
  ASSERT_GT(w, 0.0);
  // At a node every other shape function vanishes: the interpolation is the nodal value up to
  // rounding of the natural coordinates (±1 to a few ulps), hence 1e-12 relative.
  double worst = 0.0;
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    const Vec3& p = m.vertices()[v];
    const Eigen::Vector3d q(p.x, p.y, p.z);
    int node = -1;
    for (std::size_t n = 0; n < world.nodes.size(); ++n)
      if ((world.nodes[n] - q).norm() < 1e-9) node = static_cast<int>(n);
    ASSERT_GE(node, 0) << "no FEM node at DEM vertex " << v;
    const Eigen::Vector3d& u = fields.displacement[static_cast<std::size_t>(node)];
    const Vec3 nodal{u.x(), u.y(), u.z()};
    EXPECT_LT(norm(s.vertex_displacement[v] - nodal), 1e-12 * w) << "vertex " << v;
    worst = std::max(worst, norm(s.vertex_displacement[v] - nodal) / w);
  }
  test::record("relative_vertex_node_difference", worst);
}

// Centre deflection (at the DEM vertex there) and centre stresses (plate frame, bottom face) of
// a chute plate of `length` × `width` under the uniform pressure.
struct CentreValues {
  double w, sxx, syy;  // m, Pa, Pa
};

CentreValues centre_values(ChuteFem& fem, const TriangleMesh& m, double length, double width) {
  const ChuteFemSolution s = fem.solve(uniform_pressure(m, kPressure));
  const int centre = vertex_at(m, {0.5 * length, 0.5 * width, 0.0});
  EXPECT_GE(centre, 0);
  const fem::Mesh& plate = fem.fem_mesh();
  const int bottom = fem::nearest_node(plate, Eigen::Vector3d(0.5 * length, 0.5 * width, 0.0));
  EXPECT_LT((plate.nodes[static_cast<std::size_t>(bottom)] -
             Eigen::Vector3d(0.5 * length, 0.5 * width, 0.0))
                .norm(),
            1e-9);
  const fem::Voigt& sigma = s.fields.stress[static_cast<std::size_t>(bottom)];
  return {-s.vertex_displacement[static_cast<std::size_t>(std::max(centre, 0))].z, sigma(0),
          sigma(1)};
}

TEST(ChuteFem, CoarseDemMeshIsRefinedToTheDefaultFemMesh) {
  // The transfer chute's plate (1.0 m × 0.6 m, 8 mm steel under a 10 mm liner, one hex20 through
  // each, clamped edges) under DEM triangles of 100 mm, the size coarse-grained 20–30 mm
  // particles call for: 6 cells across the 0.6 m span. The FEM splits each DEM cell so the span
  // has the default mesh's element count, and every DEM vertex stays an FEM node.
  const double length = 1.0, width = 0.6;
  PlateSpec coarse;
  coarse.length = length;
  coarse.width = width;
  coarse.triangle_size = 0.1;
  const TriangleMesh m = make_plate(coarse);
  ChuteFemSpec spec;
  ChuteFem fem(m, spec, "coarse");
  EXPECT_TRUE(fem.nodes_coincide());
  EXPECT_GE(fem.elements_y(), fem::kElementsAcrossShortestSide);
  const CentreValues v = centre_values(fem, m, length, width);
  // The same plate solved fine: 60 × 36 elements (16.7 mm), 1.5 times finer, whose own error
  // is about 0.6 times the default mesh's (observed order 1.3-2, docs/validation-fem.md); the
  // default mesh's 2 % (issue 20) then holds against the converged plate too. Measured:
  // -0.4 % deflection, -0.1 % stress; 10 × 6 elements (the DEM cells) gave -8.7 % and -5 %.
  spec.elements_x = 60;
  spec.elements_y = 36;
  ChuteFem fine(m, spec, "fine");
  const CentreValues ref = centre_values(fine, m, length, width);
  EXPECT_NEAR(v.w / ref.w, 1.0, 0.02);
  EXPECT_NEAR(v.sxx / ref.sxx, 1.0, 0.02);
  EXPECT_NEAR(v.syy / ref.syy, 1.0, 0.02);
  test::record("elements", fem.elements_x() * 1000 + fem.elements_y());
  test::record("deflection_ratio", v.w / ref.w);
  test::record("sxx_ratio", v.sxx / ref.sxx);
  test::record("syy_ratio", v.syy / ref.syy);
  // The total force of the coarse triangles reaches the refined FEM exactly (rounding only).
  std::vector<Vec3> f = uniform_pressure(m, kPressure);
  Vec3 total;
  for (std::size_t t = 0; t < f.size(); ++t) {
    f[t] += Vec3{40.0 * static_cast<double>(t % 7), -15.0, 0.0};
    total += f[t];
  }
  EXPECT_LT(norm(fem.solve(f).applied_force - total), 1e-12 * norm(total));
}

TEST(ChuteFem, RefusesAMeshThatIsNotFlat) {
  OpenBoxSpec box;
  box.triangle_size = 0.25;
  EXPECT_THROW(ChuteFem(make_open_box(box), thin_steel_plate(), "box"), InputError);
}

TEST(ChuteFem, WrongForceCountThrowsRunError) {
  const TriangleMesh m = plate_mesh();
  ChuteFem fem(m, thin_steel_plate(), "plate");
  EXPECT_THROW(fem.solve(std::vector<Vec3>(m.num_triangles() - 1)), RunError);
}

}  // namespace
}  // namespace chutewear
