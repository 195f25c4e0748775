// SPDX-License-Identifier: MIT
// Verification against plate and beam theory (PHYSICS.md C7).
#include "fem/constraints.hpp"
#include "fem/loads.hpp"
#include "fem/plate_mesh.hpp"
#include "fem/recovery.hpp"
#include "fem/solver.hpp"
#include "fem/surface_loads.hpp"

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
  for (const PlateCase& c :
       {PlateCase{1.0, 1.5, false, 0.007724}, PlateCase{1.0, 1.0, false, 0.004062}}) {
    const double alpha = plate_alpha(c, 20, 2);
    EXPECT_NEAR(alpha / c.alpha, 1.0, 0.02) << "b/a = " << c.b / c.a << " alpha = " << alpha;
  }
}

TEST(PlateTheory, ClampedUniformPressureMatchesKirchhoff) {
  for (const PlateCase& c :
       {PlateCase{1.0, 1.5, true, 0.00220}, PlateCase{1.0, 1.0, true, 0.001265}}) {
    const double alpha = plate_alpha(c, 20, 2);
    EXPECT_NEAR(alpha / c.alpha, 1.0, 0.02) << "b/a = " << c.b / c.a << " alpha = " << alpha;
  }
}

}  // namespace
}  // namespace chutewear::fem

namespace chutewear::fem {
namespace {

// Tip deflection of a cantilever (clamped at x = 0: every node of the end face fixed) under a
// transverse tip force P spread uniformly over the free end face.
double cantilever_tip(double length, double width, double height, int nx, int ny, int nz,
                      double p) {
  PlateSpec spec;
  spec.length = length;
  spec.width = width;
  spec.elements_x = nx;
  spec.elements_y = ny;
  spec.layers = {{height, nz, 0}};
  const Mesh mesh = generate_plate_mesh(spec);
  Constraints bc;
  bc.fix(mesh.node_sets.at("x_min"));
  const std::vector<ElasticMaterial> materials = {kSteel};
  StaticSolver solver(mesh, materials, bc);
  // The end face as two triangles carrying P/2 each: a uniform shear traction.
  SurfaceTriangleLoads tip;
  const Eigen::Vector3d a(length, 0, 0), b(length, width, 0), c(length, width, height),
      d(length, 0, height);
  tip.triangles = {{a, b, c}, {a, c, d}};
  tip.force = {Eigen::Vector3d(0, 0, -p / 2), Eigen::Vector3d(0, 0, -p / 2)};
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(mesh.nodes.size()));
  add_triangle_loads(mesh, mesh.face_sets.at("x_max"), tip, f);
  const Eigen::VectorXd u = solver.solve(f);
  // Mean deflection of the end face nodes (the beam-theory tip deflection of the axis).
  double sum = 0;
  const auto& end = mesh.node_sets.at("x_max");
  for (int n : end) sum += u(3 * n + 2);
  return -sum / static_cast<double>(end.size());
}

// Euler-Bernoulli tip deflection P L^3 / (3 E I) plus Timoshenko's shear term P L / (kappa G A),
// kappa = 5/6 (PHYSICS.md C7).
double beam_tip(double length, double width, double height, double p, bool with_shear) {
  const double e = kSteel.youngs_modulus, g = shear_modulus(kSteel);
  const double i = width * height * height * height / 12, area = width * height;
  return p * length * length * length / (3 * e * i) +
         (with_shear ? p * length / (5.0 / 6.0 * g * area) : 0.0);
}

TEST(BeamTheory, SlenderCantileverStripMatchesEulerBernoulli) {
  // 10 mm strip, L/h = 100: shear adds 0.03 %, so this checks bending alone. The 1 % tolerance
  // covers the 3-D clamp (it also stops the Poisson contraction at the root, a local stiffening
  // of order (h/L) nu^2) and the mesh error, measured at 0.1 %.
  const double tip = cantilever_tip(1.0, 0.05, 0.01, 40, 2, 2, 10.0);
  EXPECT_NEAR(tip / beam_tip(1.0, 0.05, 0.01, 10.0, true), 1.0, 0.01);
}

TEST(BeamTheory, ModeratelySlenderCantileverMatchesTimoshenko) {
  // L/h = 20, a 10 mm x 10 mm bar: the shear term is 0.2 % of the deflection. A square section
  // keeps the built-in root's restraint of Poisson contraction (of order nu^2 b/L) small; 1 %
  // covers it and the mesh error.
  const double tip = cantilever_tip(0.2, 0.01, 0.01, 20, 2, 2, 10.0);
  EXPECT_NEAR(tip / beam_tip(0.2, 0.01, 0.01, 10.0, true), 1.0, 0.01);
}

TEST(BeamTheory, StockyCantileverShowsShearDeformation) {
  // L/h = 5: Timoshenko's shear term is 3.1 % of the bending deflection. The solid captures
  // shear deformation (it is above Euler-Bernoulli by more than half that term) but stays
  // below the Timoshenko value: the fully built-in 3-D root stops the section from warping,
  // which Timoshenko's kappa = 5/6 assumes free, and the 2-D elasticity solution
  // (Timoshenko & Goodier, Theory of Elasticity, section 21) shows the shear term depends on
  // the root condition by a factor of that size.
  const double tip = cantilever_tip(0.5, 0.1, 0.1, 20, 4, 4, 1000.0);
  const double eb = beam_tip(0.5, 0.1, 0.1, 1000.0, false);
  const double timoshenko = beam_tip(0.5, 0.1, 0.1, 1000.0, true);
  EXPECT_GT(tip, eb + 0.4 * (timoshenko - eb));
  EXPECT_LT(tip, timoshenko);
}

}  // namespace
}  // namespace chutewear::fem

namespace chutewear::fem {
namespace {

// Issue 20's plates at the default mesh: 1000 x 400 x 10 mm steel, either clamped on all four
// edges under 1 kPa ("uniform") or clamped on the long edges only, short ends free, under 1 kN
// spread over a central 100 x 100 mm patch ("patch"). Centre deflection of the mid-plane and
// centre stresses at the bottom face.
struct CentreValues {
  double w, sxx, syy;  // m, Pa, Pa
};

CentreValues narrow_plate_at_default_mesh(bool patch) {
  const double length = 1.0, width = 0.4, h = 0.01;
  PlateSpec spec;
  spec.length = length;
  spec.width = width;
  const auto [nx, ny] = default_in_plane_elements(length, width);
  spec.elements_x = nx;
  spec.elements_y = ny;
  spec.layers = {{h, kDefaultElementsThrough, 0}};
  const Mesh mesh = generate_plate_mesh(spec);
  Constraints bc;
  for (const char* side : {"y_min", "y_max"}) bc.fix(mesh.node_sets.at(side));
  if (!patch)
    for (const char* side : {"x_min", "x_max"}) bc.fix(mesh.node_sets.at(side));
  const std::vector<ElasticMaterial> materials = {kSteel};
  StaticSolver solver(mesh, materials, bc);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(mesh.nodes.size()));
  if (patch) {
    SurfaceTriangleLoads loads;
    const Eigen::Vector3d a(0.45, 0.15, h), b(0.55, 0.15, h), c(0.55, 0.25, h), d(0.45, 0.25, h);
    loads.triangles = {{a, b, c}, {a, c, d}};
    loads.force = {Eigen::Vector3d(0, 0, -500.0), Eigen::Vector3d(0, 0, -500.0)};
    add_triangle_loads(mesh, mesh.face_sets.at("top"), loads, f);
  } else {
    add_pressure(mesh, mesh.face_sets.at("top"), 1000.0, f);
  }
  const Eigen::VectorXd u = solver.solve(f);
  const NodalFields fields = recover_fields(mesh, materials, u);
  const Voigt& s = fields.stress[static_cast<size_t>(
      nearest_node(mesh, Eigen::Vector3d(length / 2, width / 2, 0.0)))];
  return {-mid_plane_uz(mesh, u, length / 2, width / 2, h / 2), s(0), s(1)};
}

// References: the converged 3-D solution of the same model, Richardson-extrapolated (observed
// order 1.3-2) from quarter models with 32, 64 and 128 hex20 elements across the 400 mm span,
// 2 through the thickness (`fem_bench span`, docs/validation-fem.md: the extrapolation adds
// 0.1 % to the finest deflection, 4 elements through the thickness another 0.1 %). They agree
// with the Kirchhoff plate of Timoshenko & Woinowsky-Krieger, Theory of Plates and Shells, 1959,
// Table 35 (clamped, b/a = 2 and infinity bracket b/a = 2.5: sigma_yy 396-400 kPa, sigma_xx
// 152-120 kPa at 1 kPa) with the 3-D plate's transverse shear (about +0.9 % on the deflection
// of a clamped 10 mm strip over 400 mm). The tolerance is issue 20's 2 %; the default mesh
// measures -1.2 % (deflection) and -0.6 % (stress), the old 50 mm mesh -6.2 % and -7.3 %.
constexpr double kUniformW = 3.566e-6, kUniformSxx = 1.2960e5, kUniformSyy = 4.0247e5;
constexpr double kPatchW = 5.4375e-5, kPatchSxx = 7.937e6, kPatchSyy = 9.685e6;

TEST(PlateTheory, DefaultMeshOfANarrowClampedPlateIsWithinTwoPercent) {
  const CentreValues v = narrow_plate_at_default_mesh(false);
  EXPECT_NEAR(v.w / kUniformW, 1.0, 0.02) << v.w;
  EXPECT_NEAR(v.sxx / kUniformSxx, 1.0, 0.02) << v.sxx;
  EXPECT_NEAR(v.syy / kUniformSyy, 1.0, 0.02) << v.syy;
}

TEST(PlateTheory, DefaultMeshOfAPlateClampedOnItsLongEdgesUnderAPatchIsWithinTwoPercent) {
  const CentreValues v = narrow_plate_at_default_mesh(true);
  EXPECT_NEAR(v.w / kPatchW, 1.0, 0.02) << v.w;
  EXPECT_NEAR(v.sxx / kPatchSxx, 1.0, 0.02) << v.sxx;
  EXPECT_NEAR(v.syy / kPatchSyy, 1.0, 0.02) << v.syy;
}

}  // namespace
}  // namespace chutewear::fem
