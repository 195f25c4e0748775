// SPDX-License-Identifier: MIT
#include "fem/element_matrix.hpp"

#include <Eigen/LU>

#include <vector>

namespace chutewear::fem {
namespace {

// Natural derivatives dN (n x 3) at each stiffness quadrature point, computed once per type.
const std::vector<Eigen::MatrixXd>& rule_derivatives(ElementType type) {
  auto make = [](ElementType t) {
    std::vector<Eigen::MatrixXd> out;
    Eigen::VectorXd n;
    Eigen::MatrixXd dn;
    for (const QuadraturePoint& q : stiffness_rule(t)) {
      element_shape(t, q.xi, n, dn);
      out.push_back(dn);
    }
    return out;
  };
  return once_per_element_type(type, make);
}

}  // namespace

Eigen::MatrixXd element_stiffness(ElementType type, const Eigen::Matrix3Xd& x,
                                  const ElasticMaterial& material) {
  const int nn = node_count(type);
  const double lambda = lame_lambda(material), mu = shear_modulus(material);
  const auto& rule = stiffness_rule(type);
  const auto& dns = rule_derivatives(type);
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(3 * nn, 3 * nn);
  Eigen::MatrixXd g(nn, 3);
  for (size_t q = 0; q < rule.size(); ++q) {
    // Jacobian J = dx/dxi, physical gradients G = dN/dxi J^-1.
    const Eigen::Matrix3d jac = x * dns[q];
    const double w = rule[q].weight * jac.determinant();
    g.noalias() = dns[q] * jac.inverse();
    for (int b = 0; b < nn; ++b) {
      for (int a = b; a < nn; ++a) {
        const double ga_gb = mu * g.row(a).dot(g.row(b));
        for (int kk = 0; kk < 3; ++kk) {
          for (int i = 0; i < 3; ++i) {
            double v = lambda * g(a, i) * g(b, kk) + mu * g(a, kk) * g(b, i);
            if (i == kk) v += ga_gb;
            k(3 * a + i, 3 * b + kk) += w * v;
          }
        }
      }
    }
  }
  // Only the lower block triangle was integrated; K is symmetric.
  return Eigen::MatrixXd(k.selfadjointView<Eigen::Lower>());
}

Voigt element_strain(ElementType type, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& u,
                     const Eigen::Vector3d& xi) {
  Eigen::VectorXd n;
  Eigen::MatrixXd dn;
  element_shape(type, xi, n, dn);
  const Eigen::Matrix3d jac = x * dn;
  // Displacement gradient H_ij = du_i/dx_j = sum_a u_a,i dNa/dx_j.
  const Eigen::Matrix3d h = u * (dn * jac.inverse());
  Voigt e;
  e << h(0, 0), h(1, 1), h(2, 2), h(0, 1) + h(1, 0), h(1, 2) + h(2, 1), h(0, 2) + h(2, 0);
  return e;
}

double element_volume(ElementType type, const Eigen::Matrix3Xd& x) {
  double v = 0;
  const auto& rule = stiffness_rule(type);
  const auto& dns = rule_derivatives(type);
  for (size_t q = 0; q < rule.size(); ++q) v += rule[q].weight * (x * dns[q]).determinant();
  return v;
}

}  // namespace chutewear::fem
