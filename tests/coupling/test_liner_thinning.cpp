// SPDX-License-Identifier: MIT
// The worn liner in the FEM (ChuteFem::set_worn_depth): a liner worn uniformly by d deflects and
// is stressed exactly as a plate built with the liner d thinner (the same solver on the same
// mesh pattern), and, by Kirchhoff theory (D ∝ t³ for a bonded plate of one material), the
// deflection grows by (t / (t − d))³; a depth at the liner thickness is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "coupling/chute_fem.hpp"
#include "geometry/primitives.hpp"
#include "record.hpp"

namespace chutewear {
namespace {

// The default chute plate: 1 m × 0.6 m under 50 mm DEM triangles, 8 mm steel plate + 10 mm
// steel liner, clamped all round.
TriangleMesh chute_mesh() {
  PlateSpec spec;
  spec.length = 1.0;
  spec.width = 0.6;
  spec.triangle_size = 0.05;
  return make_plate(spec);
}

ChuteFemSpec chute_spec(double liner) {
  ChuteFemSpec spec;
  spec.plate_thickness = 0.008;
  spec.liner_thickness = liner;
  spec.elements_x = 20;  // coarser than the default 40 × 24: four factorisations stay fast
  spec.elements_y = 12;
  return spec;
}

std::vector<Vec3> pressure_load(const TriangleMesh& m, double p) {
  std::vector<Vec3> f;
  for (std::size_t t = 0; t < m.num_triangles(); ++t) {
    const auto id = TriangleId(static_cast<std::uint32_t>(t));
    f.push_back(-p * m.area(id) * m.normal(id));
  }
  return f;
}

double max_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, norm(a[i] - b[i]));
  return m;
}

TEST(LinerThinning, UniformWearEqualsAThinnerLiner) {
  const TriangleMesh mesh = chute_mesh();
  const double worn = 0.004;
  ChuteFem thinned(mesh, chute_spec(0.010), "test");
  thinned.set_worn_depth(std::vector<double>(mesh.num_vertices(), worn));
  ChuteFem thinner(mesh, chute_spec(0.010 - worn), "test");
  const auto load = pressure_load(mesh, 1000.0);
  const ChuteFemSolution a = thinned.solve(load), b = thinner.solve(load);
  // The two meshes have the same nodes to round-off (z = 8 mm + fraction × 6 mm either way),
  // so the solutions agree to the solver's round-off: 1e-9 relative is far above it.
  const double u = b.extremes.displacement.value;
  EXPECT_LT(max_difference(a.vertex_displacement, b.vertex_displacement), 1e-9 * u);
  EXPECT_NEAR(a.extremes.von_mises.value / b.extremes.von_mises.value, 1.0, 1e-9);
  test::record("thinned_vs_thinner_displacement_difference_over_max",
               max_difference(a.vertex_displacement, b.vertex_displacement) / u);
}

TEST(LinerThinning, DeflectionGrowsAsTheCubeOfTheThicknessRatio) {
  const TriangleMesh mesh = chute_mesh();
  ChuteFem fem(mesh, chute_spec(0.010), "test");
  const auto load = pressure_load(mesh, 1000.0);
  const double w0 = fem.solve(load).extremes.displacement.value;
  fem.set_worn_depth(std::vector<double>(mesh.num_vertices(), 0.004));
  const double w1 = fem.solve(load).extremes.displacement.value;
  // Kirchhoff: w ∝ 1/D ∝ t⁻³, (18/14)³ = 2.125. The FEM's solid elements include transverse
  // shear, which adds to w by a share ∝ (t/a)² (Mindlin): ~1 % at t/a = 0.03 and less at 0.023,
  // so the ratio sits ~1 % below the cube; 2 % is the bound.
  const double expected = std::pow(0.018 / 0.014, 3);
  EXPECT_NEAR(w1 / w0 / expected, 1.0, 0.02);
  test::record("deflection_ratio_over_cube", w1 / w0 / expected);
}

TEST(LinerThinning, LocalWearLowersOnlyTheLinerUnderIt) {
  const TriangleMesh mesh = chute_mesh();
  ChuteFem fem(mesh, chute_spec(0.010), "test");
  std::vector<double> depth(mesh.num_vertices(), 0.0);
  depth[0] = 0.005;  // one corner vertex
  fem.set_worn_depth(depth);
  const ChuteFem rest(mesh, chute_spec(0.010), "test");
  int moved = 0;
  for (std::size_t n = 0; n < fem.fem_mesh().nodes.size(); ++n) {
    const double dz = fem.fem_mesh().nodes[n].z() - rest.fem_mesh().nodes[n].z();
    EXPECT_LE(dz, 0.0);
    if (dz < 0.0) {
      ++moved;
      EXPECT_GT(rest.fem_mesh().nodes[n].z(), 0.008);  // a liner node
    }
  }
  EXPECT_GT(moved, 0);
}

TEST(LinerThinning, WornThroughIsRefused) {
  const TriangleMesh mesh = chute_mesh();
  ChuteFem fem(mesh, chute_spec(0.010), "test");
  EXPECT_THROW(fem.set_worn_depth(std::vector<double>(mesh.num_vertices(), 0.010)), RunError);
  EXPECT_THROW(fem.set_worn_depth(std::vector<double>(3, 0.0)), RunError);
}

}  // namespace
}  // namespace chutewear
