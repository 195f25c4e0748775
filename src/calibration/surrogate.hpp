// SPDX-License-Identifier: MIT
// A quadratic response surface of a profile over the unit parameter cube: the surrogate the disc
// search minimises between DEM runs (Myers, Montgomery & Anderson-Cook, Response Surface
// Methodology, ch. 6). One least-squares fit per station shares the same basis.
#pragma once

#include <Eigen/Dense>

#include <vector>

namespace chutewear {

/// Heights h_i(u) ≈ Σ_j c_ij φ_j(u), u ∈ [0, 1]^d, with φ = 1, u_k, u_k² and, when the design
/// has at least twice the (d+1)(d+2)/2 terms of a full quadratic, the products u_k u_l; else
/// none (2d + 1 terms): with fewer points the cross terms fit the noise and the refinement
/// points, clustered near the optimum, make them ill-conditioned.
class QuadraticSurrogate {
 public:
  /// Fits the surrogate to points u (each of size d) and their profiles heights[p][i]. Requires
  /// at least 2d + 1 points; throws InputError otherwise.
  QuadraticSurrogate(const std::vector<std::vector<double>>& u,
                     const std::vector<std::vector<double>>& heights);

  /// The predicted profile at u.
  std::vector<double> predict(const std::vector<double>& u) const;
  /// ∂h_i/∂u_k at u: one row per station, one column per parameter.
  Eigen::MatrixXd jacobian(const std::vector<double>& u) const;
  /// The fit's residual standard deviation, pooled over stations (√(SSR / (n − p)), m): the
  /// run-to-run noise plus what a quadratic cannot follow. 0 with no degrees of freedom left.
  double residual_sigma() const { return residual_sigma_; }
  /// The surrogate's prediction error by leave-one-out cross-validation, pooled over points and
  /// stations (m): each run's residual had it been left out of the fit, e_p / (1 − h_pp) with
  /// h_pp the hat matrix's diagonal (the PRESS residual: Allen, Technometrics 16 (1974) 125;
  /// Myers, Montgomery & Anderson-Cook, RSM, 3rd ed., §2.7), exact for least squares without
  /// refitting. ∞ where a run fixes the fit alone (h_pp = 1: nothing tells its error).
  double loo_sigma() const { return loo_sigma_; }
  /// The standard error of h(a) − h(b) at one station, per unit noise σ: √(gᵀ (AᵀA)⁻¹ g) with
  /// g = φ(a) − φ(b), the design's uncertainty of a predicted difference.
  double difference_error_factor(const std::vector<double>& a, const std::vector<double>& b) const;

 private:
  Eigen::VectorXd basis(const std::vector<double>& u) const;
  int dims_ = 0;
  bool cross_ = false;
  Eigen::MatrixXd coef_;      // basis × stations
  Eigen::MatrixXd gram_inv_;  // (AᵀA)⁻¹ (pseudo-inverse), basis × basis
  double residual_sigma_ = 0.0;
  double loo_sigma_ = 0.0;
};

}  // namespace chutewear
