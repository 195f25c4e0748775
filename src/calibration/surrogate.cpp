// SPDX-License-Identifier: MIT
#include "calibration/surrogate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace chutewear {

QuadraticSurrogate::QuadraticSurrogate(const std::vector<std::vector<double>>& u,
                                       const std::vector<std::vector<double>>& heights) {
  const int n = static_cast<int>(u.size());
  dims_ = n > 0 ? static_cast<int>(u[0].size()) : 0;
  if (n < 2 * dims_ + 1 || dims_ == 0)
    throw InputError("the surrogate needs at least " + std::to_string(2 * dims_ + 1) +
                     " evaluated points, got " + std::to_string(n) +
                     " (raise calibration.samples)");
  cross_ = n >= 2 * (dims_ + 1) * (dims_ + 2) / 2;
  const int terms = static_cast<int>(basis(u[0]).size());
  const int stations = static_cast<int>(heights[0].size());
  Eigen::MatrixXd a(n, terms), b(n, stations);
  for (int p = 0; p < n; ++p) {
    a.row(p) = basis(u[static_cast<std::size_t>(p)]).transpose();
    for (int i = 0; i < stations; ++i)
      b(p, i) = heights[static_cast<std::size_t>(p)][static_cast<std::size_t>(i)];
  }
  coef_ = a.colPivHouseholderQr().solve(b);
  const Eigen::MatrixXd residual = a * coef_ - b;
  const int dof = (n - terms) * stations;
  residual_sigma_ = dof > 0 ? std::sqrt(residual.squaredNorm() / dof) : 0.0;
  gram_inv_ = (a.transpose() * a).completeOrthogonalDecomposition().pseudoInverse();
  double press = 0.0;
  for (int p = 0; p < n; ++p) {
    const double leverage = a.row(p) * gram_inv_ * a.row(p).transpose();
    if (leverage > 1.0 - 1e-9) {
      press = std::numeric_limits<double>::infinity();
      break;
    }
    press += residual.row(p).squaredNorm() / ((1.0 - leverage) * (1.0 - leverage));
  }
  loo_sigma_ = std::sqrt(press / (static_cast<double>(n) * stations));
}

double QuadraticSurrogate::difference_error_factor(const std::vector<double>& a,
                                                   const std::vector<double>& b) const {
  const Eigen::VectorXd g = basis(a) - basis(b);
  return std::sqrt(std::max(0.0, g.dot(gram_inv_ * g)));
}

Eigen::VectorXd QuadraticSurrogate::basis(const std::vector<double>& u) const {
  std::vector<double> phi{1.0};
  for (int k = 0; k < dims_; ++k) phi.push_back(u[static_cast<std::size_t>(k)]);
  for (int k = 0; k < dims_; ++k)
    phi.push_back(u[static_cast<std::size_t>(k)] * u[static_cast<std::size_t>(k)]);
  if (cross_)
    for (int k = 0; k < dims_; ++k)
      for (int l = k + 1; l < dims_; ++l)
        phi.push_back(u[static_cast<std::size_t>(k)] * u[static_cast<std::size_t>(l)]);
  return Eigen::Map<Eigen::VectorXd>(phi.data(), static_cast<Eigen::Index>(phi.size()));
}

std::vector<double> QuadraticSurrogate::predict(const std::vector<double>& u) const {
  const Eigen::VectorXd h = coef_.transpose() * basis(u);
  return {h.data(), h.data() + h.size()};
}

Eigen::MatrixXd QuadraticSurrogate::jacobian(const std::vector<double>& u) const {
  // Derivatives of the basis: ∂u_k = e_k, ∂u_k² = 2 u_k e_k, ∂(u_k u_l) = u_l e_k + u_k e_l.
  const Eigen::Index terms = coef_.rows();
  Eigen::MatrixXd dphi = Eigen::MatrixXd::Zero(terms, dims_);
  for (int k = 0; k < dims_; ++k) {
    dphi(1 + k, k) = 1.0;
    dphi(1 + dims_ + k, k) = 2.0 * u[static_cast<std::size_t>(k)];
  }
  if (cross_) {
    Eigen::Index row = 1 + 2 * dims_;
    for (int k = 0; k < dims_; ++k)
      for (int l = k + 1; l < dims_; ++l, ++row) {
        dphi(row, k) = u[static_cast<std::size_t>(l)];
        dphi(row, l) = u[static_cast<std::size_t>(k)];
      }
  }
  return coef_.transpose() * dphi;
}

}  // namespace chutewear
