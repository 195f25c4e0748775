// SPDX-License-Identifier: MIT
// Verification against plate and beam theory (PHYSICS.md C7).
#include "fem/constraints.hpp"
#include "fem/loads.hpp"
#include "fem/plate_mesh.hpp"
#include "fem/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace chutewear::fem {
namespace {

const ElasticMaterial kSteel{"steel", 206e9, 0.3};

// Deflection of the mid-plane node nearest point (x, y).
double mid_plane_uz(const Mesh& mesh, const Eigen::VectorXd& u, double x, double y, double z) {
  return u(3 * nearest_node(mesh, Eigen::Vector3d(x, y, z)) + 2);
}

struct PlateCase {
  double a;  // short side (y), m
  double b;  // long side (x), m
  bool clamped;
  double alpha;  // w_max = alpha q a^4 / D, PHYSICS.md C7
};

// Plate 10 mm thick under q = 1 kPa on the top face, default mesh: 50 mm hex20 elements in
// plane, 2 through the thickness. Supports:
//  - clamped: every node of the four side faces fixed (u = 0);
//  - simply supported: the mid-thickness line of each side face pinned (u = 0), a hinge. The
//    Kirchhoff plate's mid-surface has no in-plane displacement, so pinning the mid-plane line
//    adds no membrane restraint; pinning the bottom edge instead would (arching), and a roller
//    on the bottom edge would move the hinge line off the mid-plane.
double plate_alpha(const PlateCase& c, int per_metre, int through) {
  PlateSpec spec;
  spec.length = c.b;
  spec.width = c.a;
  spec.elements_x = static_cast<int>(std::lround(c.b * per_metre));
  spec.elements_y = static_cast<int>(std::lround(c.a * per_metre));
  const double h = 0.01;
  spec.layers = {{h, through, 0}};
  const Mesh mesh = generate_plate_mesh(spec);
  Constraints bc;
  for (const char* side : {"x_min", "x_max", "y_min", "y_max"})
    bc.fix(mesh.node_sets.at(c.clamped ? std::string(side) : std::string(side) + ".mid"));
  const std::vector<ElasticMaterial> materials = {kSteel};
  StaticSolver solver(mesh, materials, bc);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(mesh.nodes.size()));
  const double q = 1000.0;
  add_pressure(mesh, mesh.face_sets.at("top"), q, f);
  const Eigen::VectorXd u = solver.solve(f);
  const double d = kSteel.youngs_modulus * h * h * h / (12 * (1 - 0.09));
  const double w = -mid_plane_uz(mesh, u, c.b / 2, c.a / 2, h / 2);
  return w * d / (q * std::pow(c.a, 4));
}

// Tolerance 2 % (issue 5). At h/a = 0.01 transverse shear adds < 0.1 % to the Kirchhoff
// deflection, and the quoted alphas are good to 0.3 % (C7), so a 2 % band leaves the mesh's
// own discretisation error (measured 0.1-0.5 %, docs/validation-fem.md) well inside.
TEST(PlateTheory, SimplySupportedUniformPressureMatchesKirchhoff) {
  for (const PlateCase& c : {PlateCase{1.0, 1.5, false, 0.007724}, PlateCase{1.0, 1.0, false, 0.004062}}) {
    const double alpha = plate_alpha(c, 20, 2);
    EXPECT_NEAR(alpha / c.alpha, 1.0, 0.02) << "b/a = " << c.b / c.a << " alpha = " << alpha;
  }
}

TEST(PlateTheory, ClampedUniformPressureMatchesKirchhoff) {
  for (const PlateCase& c : {PlateCase{1.0, 1.5, true, 0.00220}, PlateCase{1.0, 1.0, true, 0.001265}}) {
    const double alpha = plate_alpha(c, 20, 2);
    EXPECT_NEAR(alpha / c.alpha, 1.0, 0.02) << "b/a = " << c.b / c.a << " alpha = " << alpha;
  }
}

}  // namespace
}  // namespace chutewear::fem
