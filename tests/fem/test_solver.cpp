// SPDX-License-Identifier: MIT
// Solver behaviour: factorisation reuse, the two back-ends agree, singular systems are errors.
#include "core/error.hpp"
#include "fem/constraints.hpp"
#include "fem/loads.hpp"
#include "fem/plate_mesh.hpp"
#include "fem/solver.hpp"

#include <gtest/gtest.h>

namespace chutewear::fem {
namespace {

Mesh small_plate() {
  PlateSpec spec;
  spec.length = 0.6;
  spec.width = 0.4;
  spec.elements_x = 6;
  spec.elements_y = 4;
  spec.layers = {{0.01, 2, 0}};
  return generate_plate_mesh(spec);
}

const std::vector<ElasticMaterial> kMaterials = {ElasticMaterial{}};

Eigen::VectorXd pressure(const Mesh& mesh, double p) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(mesh.nodes.size()));
  add_pressure(mesh, mesh.face_sets.at("top"), p, f);
  return f;
}

TEST(Solver, ReusedFactorisationMatchesAFreshSolve) {
  const Mesh mesh = small_plate();
  Constraints bc;
  bc.fix(mesh.node_sets.at("x_min"));
  StaticSolver reused(mesh, kMaterials, bc);
  reused.solve(pressure(mesh, 1000.0));
  Eigen::VectorXd f2 = pressure(mesh, 250.0);
  add_nodal_force(f2, nearest_node(mesh, Eigen::Vector3d(0.6, 0.4, 0.01)), {10.0, -5.0, 30.0});
  const Eigen::VectorXd u_reused = reused.solve(f2);
  StaticSolver fresh(mesh, kMaterials, bc);
  const Eigen::VectorXd u_fresh = fresh.solve(f2);
  // Same matrix, same ordering, same arithmetic: identical to round-off.
  EXPECT_LT((u_reused - u_fresh).norm(), 1e-14 * u_fresh.norm());
  // And the solution satisfies K u = f at the free DOFs; the reactions balance the load.
  const Eigen::VectorXd r = reused.residual_forces(u_reused, f2);
  Eigen::Vector3d reaction = Eigen::Vector3d::Zero();
  for (const auto& [dof, value] : bc.values()) reaction(dof % 3) += r(dof);
  // K u sums terms of order |K| |u| ~ 1e5 N that cancel to the 30 N load, so equilibrium holds
  // to round-off of that size: 1e-6 relative.
  EXPECT_LT((reaction + total_force(f2)).norm(), 1e-6 * total_force(f2).norm());
}

TEST(Solver, CholmodAndLdltAgree) {
  const Mesh mesh = small_plate();
  Constraints bc;
  for (const char* s : {"x_min.mid", "x_max.mid", "y_min.mid", "y_max.mid"})
    bc.fix(mesh.node_sets.at(s));
  const Eigen::VectorXd f = pressure(mesh, 1000.0);
  StaticSolver ldlt(mesh, kMaterials, bc, SolverKind::Ldlt);
  const Eigen::VectorXd u_ldlt = ldlt.solve(f);
  try {
    StaticSolver cholmod(mesh, kMaterials, bc, SolverKind::Cholmod);
    // Different orderings and factorisations: agreement to 1e-9 relative, well above the
    // round-off amplified by cond(K_ff) ~ 1e8 here.
    EXPECT_LT((cholmod.solve(f) - u_ldlt).norm(), 1e-9 * u_ldlt.norm());
  } catch (const InputError& e) {
    GTEST_SKIP() << e.what();
  }
}

void expect_input_error(const Mesh& mesh, const Constraints& bc, const std::string& words,
                        SolverKind kind) {
  try {
    StaticSolver solver(mesh, kMaterials, bc, kind);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(Solver, MissingSupportsAreAnInputErrorNotNaN) {
  const Mesh mesh = small_plate();
  for (SolverKind kind : {SolverKind::Cholmod, SolverKind::Ldlt}) {
    expect_input_error(mesh, Constraints{}, "no supports", kind);
    // One hinge line leaves the rotation about it free: a mechanism.
    Constraints hinge;
    hinge.fix(mesh.node_sets.at("x_min.mid"));
    expect_input_error(mesh, hinge, "singular", kind);
    // Only z fixed on the bottom: in-plane rigid motions remain.
    Constraints z_only;
    z_only.fix(mesh.node_sets.at("bottom"), {false, false, true});
    expect_input_error(mesh, z_only, "singular", kind);
  }
}

TEST(Solver, ConflictingPrescribedValuesAreRejected) {
  Constraints bc;
  bc.prescribe(3, 1, 0.0);
  bc.prescribe(3, 1, 0.0);
  EXPECT_THROW(bc.prescribe(3, 1, 1e-3), InputError);
}

}  // namespace
}  // namespace chutewear::fem
