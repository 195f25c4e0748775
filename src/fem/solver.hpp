// SPDX-License-Identifier: MIT
// Static linear solve K u = f with a sparse Cholesky factorisation that is kept for re-solves.
#pragma once

#include "fem/assembly.hpp"
#include "fem/constraints.hpp"
#include "fem/material.hpp"
#include "fem/mesh.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <span>
#include <string_view>

namespace chutewear::fem {

/// Sparse direct solvers. Both order the matrix for low fill (CHOLMOD: AMD or METIS, whichever
/// fills less; Eigen: AMD).
enum class SolverKind {
  Cholmod,  ///< SuiteSparse CHOLMOD, supernodal/simplicial chosen by CHOLMOD (default)
  Ldlt      ///< Eigen::SimplicialLDLT, header-only fallback
};

/// Name of a solver kind as used in case files ("cholmod", "ldlt").
std::string_view solver_name(SolverKind kind);

/// What the solver did and how long it took.
struct SolverReport {
  SolverKind kind = SolverKind::Cholmod;  ///< solver used
  int dofs = 0;                           ///< all DOFs, 3 per node
  int free_dofs = 0;                      ///< DOFs left after the supports
  long long stiffness_nonzeros = 0;       ///< stored entries of K (lower triangle)
  long long factor_nonzeros = 0;          ///< entries of the Cholesky factor L
  std::size_t factor_bytes = 0;           ///< memory of the factorisation (CHOLMOD: its peak)
  double assembly_seconds = 0;            ///< stiffness assembly, wall time
  double factorisation_seconds = 0;       ///< ordering + symbolic + numeric factorisation
  double pivot_ratio = 0;                 ///< smallest / largest pivot of K_ff = L D L^T
};

/// Assembles K once, removes the prescribed DOFs and factorises K_ff; then solves any number of
/// load cases with that factorisation. The mesh and materials are not referenced after
/// construction.
class StaticSolver {
 public:
  /// Assembles and factorises. Throws chutewear::InputError when no DOF is prescribed or when
  /// K_ff is singular (the supports leave a rigid-body motion or mechanism free), RunError when the
  /// solver library fails otherwise.
  StaticSolver(const Mesh& mesh, std::span<const ElasticMaterial> materials,
               const Constraints& constraints, SolverKind kind = SolverKind::Cholmod);
  ~StaticSolver();
  StaticSolver(StaticSolver&&) noexcept;
  StaticSolver& operator=(StaticSolver&&) noexcept;
  StaticSolver(const StaticSolver&) = delete;
  StaticSolver& operator=(const StaticSolver&) = delete;

  /// Solves for the nodal displacements (size 3 n, m) under nodal load vector f (size 3 n, N),
  /// prescribed DOFs taking their prescribed values. Reuses the factorisation (forward and back
  /// substitution only); non-const because the solver library keeps workspace.
  Eigen::VectorXd solve(const Eigen::VectorXd& f);

  /// Nodal forces K u - f (N): the support reactions at prescribed DOFs, round-off elsewhere.
  Eigen::VectorXd residual_forces(const Eigen::VectorXd& u, const Eigen::VectorXd& f) const;

  /// Sizes, timings and the pivot ratio of the factorisation.
  const SolverReport& report() const { return report_; }
  /// Wall time of the most recent solve() in seconds.
  double last_solve_seconds() const { return last_solve_seconds_; }
  /// The assembled global stiffness (lower triangle, all DOFs).
  const SparseMatrix& stiffness() const { return k_; }

  /// Interface of a factorisation backend (defined in solver.cpp).
  class Factorisation;

 private:
  SparseMatrix k_;
  std::vector<int> free_dofs_;    // free DOF index -> global DOF
  Eigen::VectorXd prescribed_;    // full-length vector: prescribed values, zero elsewhere
  Eigen::VectorXd k_prescribed_;  // K * prescribed_
  std::unique_ptr<Factorisation> factor_;
  SolverReport report_;
  double last_solve_seconds_ = 0;
};

}  // namespace chutewear::fem
