// SPDX-License-Identifier: MIT
#include "fem/material.hpp"

#include <cmath>

namespace chutewear::fem {

double lame_lambda(const ElasticMaterial& m) {
  const double e = m.youngs_modulus, nu = m.poisson_ratio;
  return e * nu / ((1 + nu) * (1 - 2 * nu));
}

double shear_modulus(const ElasticMaterial& m) {
  return m.youngs_modulus / (2 * (1 + m.poisson_ratio));
}

Eigen::Matrix<double, 6, 6> elasticity_matrix(const ElasticMaterial& m) {
  // Hooke's law, sigma = lambda tr(eps) I + 2 mu eps, written for engineering shear strains.
  const double l = lame_lambda(m), mu = shear_modulus(m);
  Eigen::Matrix<double, 6, 6> d = Eigen::Matrix<double, 6, 6>::Zero();
  d.topLeftCorner<3, 3>().setConstant(l);
  d.topLeftCorner<3, 3>().diagonal().array() += 2 * mu;
  d.bottomRightCorner<3, 3>().diagonal().setConstant(mu);
  return d;
}

double von_mises(const Eigen::Matrix<double, 6, 1>& s) {
  // sigma_v = sqrt(1/2 [(sx-sy)^2 + (sy-sz)^2 + (sz-sx)^2] + 3 (txy^2 + tyz^2 + txz^2))
  const double a = s(0) - s(1), b = s(1) - s(2), c = s(2) - s(0);
  return std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * (s(3) * s(3) + s(4) * s(4) + s(5) * s(5)));
}

}  // namespace chutewear::fem
