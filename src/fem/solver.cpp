// SPDX-License-Identifier: MIT
#include "fem/solver.hpp"

#include "core/error.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>

#ifdef CHUTEWEAR_HAVE_CHOLMOD
#include <cholmod.h>
#include <omp.h>
#endif

#include <chrono>
#include <cmath>
#include <numeric>
#include <sstream>

#ifdef CHUTEWEAR_HAVE_CHOLMOD
// OpenBLAS, the BLAS that CHOLMOD's supernodal kernels call on Debian, splits a kernel over as
// many threads as the process may use cores, and the split moves the last digits of the factor
// and of the solutions: the FEM's answer (and a coupled chute's DEM, which it moves) would depend
// on the machine and on how mpirun binds the ranks to cores. CHOLMOD works with one BLAS thread,
// as docs/performance-fem.md measures it. Weak: with another BLAS they are absent.
extern "C" {
void openblas_set_num_threads(int) __attribute__((weak));
int openblas_get_num_threads() __attribute__((weak));
}
#endif

namespace chutewear::fem {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Backstop after check_rigid_motions: a pivot ratio below this marks K_ff as singular. For a
// symmetric positive definite matrix each pivot of L D L^T lies in [lambda_min, lambda_max], so
// the ratio is at least 1 / cond(K_ff); a zero-energy mode leaves a pivot at round-off level
// (1e-16 to 1e-12 of the largest, growing with the size). Well-posed plates measure 1e-7 to
// 1e-9 (summary.json reports the value).
constexpr double kSingularPivotRatio = 1e-13;

[[noreturn]] void throw_singular(double ratio, int fixed_dofs) {
  std::ostringstream msg;
  msg << "the stiffness matrix is singular (smallest/largest pivot " << ratio << "): the supports ("
      << fixed_dofs
      << " fixed DOFs) do not stop every rigid-body motion or mechanism; add or extend supports";
  throw InputError(msg.str());
}

// Union-find root with path halving.
int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Checks, for each connected part of the mesh, that the prescribed DOFs stop all six rigid-body
// motions: the motions u(x) = t + w x (x - c) that vanish at every prescribed DOF form the null
// space of the n_c x 6 matrix R of those DOFs' rows, so the supports suffice exactly when
// G = R^T R is non-singular. This finds a missing support before any factorisation and says
// which motion is free; connected solid elements with full integration have no other
// zero-energy modes.
void check_rigid_motions(const Mesh& mesh, const Constraints& constraints) {
  const int n_nodes = static_cast<int>(mesh.nodes.size());
  std::vector<int> parent(n_nodes);
  std::iota(parent.begin(), parent.end(), 0);
  for (int e = 0; e < mesh.element_count(); ++e) {
    const auto ids = mesh.element(e);
    for (int id : ids) parent[find_root(parent, id)] = find_root(parent, ids[0]);
  }
  std::vector<int> part(n_nodes);
  std::vector<int> roots;
  for (int n = 0; n < n_nodes; ++n) {
    part[n] = find_root(parent, n);
    if (part[n] == n) roots.push_back(n);
  }
  for (size_t p = 0; p < roots.size(); ++p) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (int n = 0; n < n_nodes; ++n)
      if (part[n] == roots[p]) {
        lo = lo.cwiseMin(mesh.nodes[n]);
        hi = hi.cwiseMax(mesh.nodes[n]);
      }
    const Eigen::Vector3d centre = 0.5 * (lo + hi);
    const double size = std::max((hi - lo).norm(), 1e-300);
    Eigen::Matrix<double, 6, 6> g = Eigen::Matrix<double, 6, 6>::Zero();
    for (const auto& [dof, value] : constraints.values()) {
      const int n = dof / 3, k = dof % 3;
      if (part[n] != roots[p]) continue;
      // Row of R: translation j moves component k by delta_jk; rotation about axis j moves it
      // by (e_j x (x - c))_k, scaled by 1/size so both halves are dimensionless.
      Eigen::Matrix<double, 6, 1> r = Eigen::Matrix<double, 6, 1>::Zero();
      r(k) = 1;
      const Eigen::Vector3d d = (mesh.nodes[n] - centre) / size;
      for (int j = 0; j < 3; ++j) r(3 + j) = Eigen::Vector3d::Unit(j).cross(d)(k);
      g += r * r.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(g);
    const double max_ev = eig.eigenvalues()(5);
    // G is a sum of O(1) terms; a free motion leaves an eigenvalue at round-off, 1e-10 of the
    // largest is far above that and far below any real support (a single fixed node gives ~1).
    if (max_ev > 0 && eig.eigenvalues()(0) > 1e-10 * max_ev) continue;
    std::ostringstream msg;
    msg << "the supports do not stop the ";
    if (roots.size() > 1) msg << "mesh part " << p + 1 << " of " << roots.size() << " ";
    msg << "plate moving as a rigid body";
    if (max_ev > 0) {
      const Eigen::Matrix<double, 6, 1> v = eig.eigenvectors().col(0);
      msg.precision(3);
      if (v.tail<3>().norm() < 1e-6) {
        const Eigen::Vector3d t = v.head<3>().normalized();
        msg << " (free to translate along (" << t.x() << ", " << t.y() << ", " << t.z() << "))";
      } else {
        const Eigen::Vector3d w = v.tail<3>().normalized();
        msg << " (free to rotate about an axis along (" << w.x() << ", " << w.y() << ", " << w.z()
            << "))";
      }
    } else {
      msg << " (no support on it)";
    }
    msg << ": the stiffness matrix is singular; add or extend supports (clamped, "
           "simply_supported, fixed, bolts)";
    throw InputError(msg.str());
  }
}

}  // namespace

std::string_view solver_name(SolverKind kind) {
  return kind == SolverKind::Cholmod ? "cholmod" : "ldlt";
}

class StaticSolver::Factorisation {
 public:
  virtual ~Factorisation() = default;
  virtual Eigen::VectorXd solve(const Eigen::VectorXd& b) = 0;
};

namespace {

class LdltFactorisation final : public StaticSolver::Factorisation {
 public:
  LdltFactorisation(const SparseMatrix& a, SolverReport& report) {
    ldlt_.compute(a);
    if (ldlt_.info() != Eigen::Success) throw_singular(0.0, report.dofs - report.free_dofs);
    const Eigen::VectorXd d = ldlt_.vectorD();
    const double max_d = d.cwiseAbs().maxCoeff();
    report.pivot_ratio = d.minCoeff() / max_d;
    report.factor_nonzeros = ldlt_.matrixL().nestedExpression().nonZeros() + a.rows();
    report.factor_bytes =
        static_cast<std::size_t>(report.factor_nonzeros) * (sizeof(double) + sizeof(int));
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) override { return ldlt_.solve(b); }

 private:
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
};

#ifdef CHUTEWEAR_HAVE_CHOLMOD
// One OpenBLAS thread while it lives; OpenBLAS's OpenMP build also sets OpenMP's thread count,
// which is put back.
class OneBlasThread {
 public:
  OneBlasThread() {
    if (openblas_set_num_threads == nullptr || openblas_get_num_threads == nullptr) return;
    before_ = openblas_get_num_threads();
    set(1);
  }
  ~OneBlasThread() {
    if (before_ > 0) set(before_);
  }
  OneBlasThread(const OneBlasThread&) = delete;
  OneBlasThread& operator=(const OneBlasThread&) = delete;

 private:
  static void set(int threads) {
    const int omp = omp_get_max_threads();
    openblas_set_num_threads(threads);
    omp_set_num_threads(omp);
  }
  int before_ = 0;
};

class CholmodFactorisation final : public StaticSolver::Factorisation {
 public:
  CholmodFactorisation(SparseMatrix& a, SolverReport& report) {
    const OneBlasThread one;
    cholmod_common& common_ = h_.common;
    cholmod_factor*& factor_ = h_.factor;
    common_.print = 0;  // errors are reported through exceptions, not stderr
    cholmod_sparse view{};
    view.nrow = view.ncol = static_cast<size_t>(a.rows());
    view.nzmax = static_cast<size_t>(a.nonZeros());
    view.p = a.outerIndexPtr();
    view.i = a.innerIndexPtr();
    view.x = a.valuePtr();
    view.stype = -1;  // symmetric, lower triangle stored
    view.itype = CHOLMOD_INT;
    view.xtype = CHOLMOD_REAL;
    view.dtype = CHOLMOD_DOUBLE;
    view.sorted = 1;
    view.packed = 1;
    factor_ = cholmod_analyze(&view, &common_);
    if (factor_ == nullptr) throw RunError("CHOLMOD: symbolic analysis failed");
    cholmod_factorize(&view, factor_, &common_);
    if (common_.status == CHOLMOD_NOT_POSDEF || factor_->minor < factor_->n)
      throw_singular(0.0, report.dofs - report.free_dofs);
    if (common_.status < CHOLMOD_OK) throw RunError("CHOLMOD: numeric factorisation failed");
    report.pivot_ratio = cholmod_rcond(factor_, &common_);
    report.factor_nonzeros = static_cast<long long>(common_.lnz);
    report.factor_bytes = static_cast<std::size_t>(common_.memory_usage);
  }

  Eigen::VectorXd solve(const Eigen::VectorXd& b) override {
    const OneBlasThread one;
    Eigen::VectorXd rhs = b;
    cholmod_dense view{};
    view.nrow = view.d = view.nzmax = static_cast<size_t>(rhs.size());
    view.ncol = 1;
    view.x = rhs.data();
    view.xtype = CHOLMOD_REAL;
    view.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* x = cholmod_solve(CHOLMOD_A, h_.factor, &view, &h_.common);
    if (x == nullptr) throw RunError("CHOLMOD: solve failed");
    Eigen::VectorXd out = Eigen::Map<Eigen::VectorXd>(static_cast<double*>(x->x), rhs.size());
    cholmod_free_dense(&x, &h_.common);
    return out;
  }

 private:
  // Owns the CHOLMOD workspace and factor; a member so that it is released even when the
  // constructor throws.
  struct Handle {
    Handle() { cholmod_start(&common); }
    ~Handle() {
      cholmod_free_factor(&factor, &common);
      cholmod_finish(&common);
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    cholmod_common common{};
    cholmod_factor* factor = nullptr;
  };
  Handle h_;
};
#endif

}  // namespace

StaticSolver::StaticSolver(const Mesh& mesh, std::span<const ElasticMaterial> materials,
                           const Constraints& constraints, SolverKind kind) {
  report_.kind = kind;
  report_.dofs = 3 * static_cast<int>(mesh.nodes.size());
  if (constraints.values().empty())
    throw InputError(
        "no supports: with no prescribed displacement the plate is free to move as a rigid "
        "body and the stiffness matrix is singular; add a support (clamped, simply_supported, "
        "fixed or bolts)");

  check_rigid_motions(mesh, constraints);

  // 1. Assemble K (lower triangle, all DOFs).
  auto t0 = Clock::now();
  k_ = assemble_stiffness(mesh, materials);
  report_.stiffness_nonzeros = k_.nonZeros();

  // 2. Split DOFs into free and prescribed; the prescribed values act on the free rows through
  //    f_f - K_fc u_c, computed from the full symmetric K.
  prescribed_ = Eigen::VectorXd::Zero(report_.dofs);
  std::vector<int> free_index(report_.dofs, 0);
  for (const auto& [dof, value] : constraints.values()) {
    if (dof < 0 || dof >= report_.dofs) throw InputError("support refers to a missing node");
    prescribed_(dof) = value;
    free_index[dof] = -1;
  }
  for (int d = 0; d < report_.dofs; ++d)
    if (free_index[d] == 0) {
      free_index[d] = static_cast<int>(free_dofs_.size());
      free_dofs_.push_back(d);
    }
  report_.free_dofs = static_cast<int>(free_dofs_.size());
  k_prescribed_ = k_.selfadjointView<Eigen::Lower>() * prescribed_;

  // 3. K_ff: keep the free rows and columns. The free numbering is increasing, so the lower
  //    triangle and the sorted row order carry over.
  SparseMatrix kff(report_.free_dofs, report_.free_dofs);
  {
    std::vector<int> col_ptr(report_.free_dofs + 1, 0);
    std::vector<int> rows;
    std::vector<double> vals;
    rows.reserve(static_cast<size_t>(k_.nonZeros()));
    vals.reserve(static_cast<size_t>(k_.nonZeros()));
    for (int j = 0; j < report_.dofs; ++j) {
      if (free_index[j] < 0) continue;
      for (SparseMatrix::InnerIterator it(k_, j); it; ++it) {
        const int fi = free_index[it.row()];
        if (fi < 0) continue;
        rows.push_back(fi);
        vals.push_back(it.value());
      }
      col_ptr[free_index[j] + 1] = static_cast<int>(rows.size());
    }
    kff.resizeNonZeros(static_cast<Eigen::Index>(rows.size()));
    std::copy(col_ptr.begin(), col_ptr.end(), kff.outerIndexPtr());
    std::copy(rows.begin(), rows.end(), kff.innerIndexPtr());
    std::copy(vals.begin(), vals.end(), kff.valuePtr());
  }
  report_.assembly_seconds = seconds_since(t0);

  // 4. Factorise and check for singularity.
  t0 = Clock::now();
  if (report_.free_dofs > 0) {
#ifdef CHUTEWEAR_HAVE_CHOLMOD
    if (kind == SolverKind::Cholmod)
      factor_ = std::make_unique<CholmodFactorisation>(kff, report_);
    else
      factor_ = std::make_unique<LdltFactorisation>(kff, report_);
#else
    if (kind == SolverKind::Cholmod)
      throw InputError(
          "solver 'cholmod' is not available in this build (CHOLMOD not found); use 'ldlt'");
    factor_ = std::make_unique<LdltFactorisation>(kff, report_);
#endif
    if (!(report_.pivot_ratio > kSingularPivotRatio))
      throw_singular(report_.pivot_ratio, report_.dofs - report_.free_dofs);
  } else {
    report_.pivot_ratio = 1.0;
  }
  report_.factorisation_seconds = seconds_since(t0);
}

StaticSolver::~StaticSolver() = default;
StaticSolver::StaticSolver(StaticSolver&&) noexcept = default;
StaticSolver& StaticSolver::operator=(StaticSolver&&) noexcept = default;

Eigen::VectorXd StaticSolver::solve(const Eigen::VectorXd& f) {
  if (f.size() != report_.dofs) throw RunError("load vector size does not match the mesh");
  const auto t0 = Clock::now();
  Eigen::VectorXd u = prescribed_;
  if (!free_dofs_.empty()) {
    Eigen::VectorXd rhs(report_.free_dofs);
    for (int i = 0; i < report_.free_dofs; ++i)
      rhs(i) = f(free_dofs_[i]) - k_prescribed_(free_dofs_[i]);
    const Eigen::VectorXd x = factor_->solve(rhs);
    if (!x.allFinite()) throw RunError("the solve produced non-finite displacements");
    for (int i = 0; i < report_.free_dofs; ++i) u(free_dofs_[i]) = x(i);
  }
  last_solve_seconds_ = seconds_since(t0);
  return u;
}

Eigen::VectorXd StaticSolver::residual_forces(const Eigen::VectorXd& u,
                                              const Eigen::VectorXd& f) const {
  return k_.selfadjointView<Eigen::Lower>() * u - f;
}

}  // namespace chutewear::fem
