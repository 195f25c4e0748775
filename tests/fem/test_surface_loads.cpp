// SPDX-License-Identifier: MIT
// Mapping per-triangle forces (the DEM coupling input) to nodal forces.
#include "core/error.hpp"
#include "fem/loads.hpp"
#include "fem/plate_mesh.hpp"
#include "fem/surface_loads.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <random>

namespace chutewear::fem {
namespace {

// A DEM-like triangulation of the plate top (z = top) that does not follow the FEM faces:
// an m x n grid of quads split along a diagonal, with jittered inner vertices.
SurfaceTriangleLoads random_top_loads(double length, double width, double z, int m, int n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= m; ++i) {
      const bool inner = i > 0 && i < m && j > 0 && j < n;
      v.emplace_back(length * (i + (inner ? 0.3 * u(rng) : 0)) / m,
                     width * (j + (inner ? 0.3 * u(rng) : 0)) / n, z);
    }
  SurfaceTriangleLoads loads;
  auto id = [&](int i, int j) { return j * (m + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) {
      loads.triangles.push_back({v[id(i, j)], v[id(i + 1, j)], v[id(i + 1, j + 1)]});
      loads.triangles.push_back({v[id(i, j)], v[id(i + 1, j + 1)], v[id(i, j + 1)]});
    }
  for (size_t t = 0; t < loads.triangles.size(); ++t)
    loads.force.emplace_back(20 * u(rng), 20 * u(rng), -100 + 50 * u(rng));
  return loads;
}

TEST(TriangleLoads, PreserveTotalForceAndMomentExactly) {
  PlateSpec spec;
  spec.length = 1.5;
  spec.width = 1.0;
  spec.elements_x = 15;
  spec.elements_y = 10;
  spec.layers = {{0.01, 2, 0}};
  for (ElementType type : {ElementType::Hex20, ElementType::Hex8}) {
    spec.type = type;
    const Mesh mesh = generate_plate_mesh(spec);
    const SurfaceTriangleLoads loads = random_top_loads(1.5, 1.0, 0.01, 23, 17);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(mesh.nodes.size()));
    const TriangleMapReport r = add_triangle_loads(mesh, mesh.face_sets.at("top"), loads, f);
    EXPECT_EQ(r.triangles, static_cast<int>(loads.triangles.size()));
    EXPECT_LT(r.max_distance, 1e-12);
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
    const Eigen::Vector3d o(0.3, -0.2, 0.05);  // any reference point
    for (size_t t = 0; t < loads.triangles.size(); ++t) {
      const auto& v = loads.triangles[t];
      force += loads.force[t];
      moment += ((v[0] + v[1] + v[2]) / 3 - o).cross(loads.force[t]);
    }
    // Exact up to round-off: sums of ~1e4 terms of size ~100 N (and N m).
    EXPECT_LT((total_force(f) - force).norm(), 1e-10 * force.norm());
    EXPECT_LT((total_moment(mesh, f, o) - moment).norm(), 1e-10 * moment.norm());
    // Every loaded node is on the top surface.
    for (size_t n = 0; n < mesh.nodes.size(); ++n)
      if (f.segment<3>(3 * static_cast<Eigen::Index>(n)).norm() > 0) {
        EXPECT_NEAR(mesh.nodes[n].z(), 0.01, 1e-12);
      }
  }
}

TEST(TriangleLoads, UniformTriangleLoadEqualsTheConsistentPressureLoad) {
  // Two triangles covering the whole top with a uniform downward force per area: the mapped
  // nodal forces must be the consistent pressure load, node by node.
  PlateSpec spec;
  spec.length = 0.4;
  spec.width = 0.3;
  spec.elements_x = 4;
  spec.elements_y = 3;
  spec.layers = {{0.01, 1, 0}};
  const Mesh mesh = generate_plate_mesh(spec);
  const double p = 1000, area = 0.4 * 0.3;
  SurfaceTriangleLoads loads;
  const Eigen::Vector3d a(0, 0, 0.01), b(0.4, 0, 0.01), c(0.4, 0.3, 0.01), d(0, 0.3, 0.01);
  loads.triangles = {{a, b, c}, {a, c, d}};
  loads.force = {Eigen::Vector3d(0, 0, -p * area / 2), Eigen::Vector3d(0, 0, -p * area / 2)};
  Eigen::VectorXd f_tri = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(mesh.nodes.size()));
  add_triangle_loads(mesh, mesh.face_sets.at("top"), loads, f_tri);
  Eigen::VectorXd f_p = Eigen::VectorXd::Zero(f_tri.size());
  add_pressure(mesh, mesh.face_sets.at("top"), p, f_p);
  // The sub-triangle rule is not exact for the piecewise-quadratic shape functions across face
  // boundaries, so node by node agreement is to the quadrature error: 2 % of the largest nodal
  // force at 64 sub-triangles per triangle.
  EXPECT_LT((f_tri - f_p).cwiseAbs().maxCoeff(), 0.02 * f_p.cwiseAbs().maxCoeff());
}

TEST(TriangleLoads, RejectsMismatchedInput) {
  const Mesh mesh = generate_plate_mesh(PlateSpec{});
  SurfaceTriangleLoads loads;
  loads.triangles.resize(2);
  loads.force.resize(1);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(mesh.nodes.size()));
  EXPECT_THROW(add_triangle_loads(mesh, mesh.face_sets.at("top"), loads, f), InputError);
}

}  // namespace
}  // namespace chutewear::fem
