// SPDX-License-Identifier: MIT
// The disc tester's search (docs/calibration.md, "The search"): a Latin hypercube of DEM runs,
// a quadratic surrogate of the profile, NLopt's BOBYQA on the surrogate, DEM runs at its optima
// (refinement rounds), and the sensitivity and identifiability at the best point.
#pragma once

#include <Eigen/Dense>

#include <cstdint>
#include <functional>
#include <vector>

#include "calibration/profile.hpp"

namespace chutewear {

/// The budget and randomness of a search.
struct SearchSettings {
  int samples = 16;        ///< Latin-hypercube DEM runs
  int refinements = 2;     ///< rounds of DEM runs at the surrogate's optima
  int batch = 2;           ///< candidates per refinement round (= the parallel workers)
  std::uint64_t seed = 1;  ///< of the design
};

/// One DEM run of the search: where (unit cube), its profile at the measured radii, its error.
struct Evaluation {
  std::vector<double> u;
  std::vector<double> heights;  ///< m, at the measured profile's radii
  double error = 0.0;           ///< profile_error against the measured profile [m]
  bool steady = true;           ///< the run passed the steadiness test
  int round = 0;                ///< 0 = the design, k = refinement round k
};

/// What the profile says about each parameter at the best point (unit-cube coordinates).
struct Identifiability {
  std::vector<double> sensitivity;  ///< RMS over stations of ∂h/∂u_k [m per full range]
  /// RMS over stations of h(u_k = 1) − h(u_k = 0), the others held at the point [m]: the
  /// parameter's whole effect on the profile, from the surrogate.
  std::vector<double> effect;
  /// What that effect competes with [m]: √((σ_cv f_k)² + σ̄_meas²), f_k the design's error
  /// factor of the predicted difference (QuadraticSurrogate::difference_error_factor).
  std::vector<double> effect_noise;
  std::vector<double> std_error;  ///< of u_k from the Fisher information (∞: not determined)
  /// effect > 2 effect_noise (the profile tells the parameter's ends apart beyond the noise)
  /// and 2 std_error ≤ 0.5 (its 95 % interval narrower than the range: not traded off
  /// wholesale against another parameter).
  std::vector<bool> identified;
  Eigen::MatrixXd correlation;     ///< of the estimates (NaN rows for undetermined ones)
  double cv_sigma = 0.0;           ///< m, the surrogate's leave-one-out prediction error σ_cv
  double measurement_sigma = 0.0;  ///< m, σ̄_meas, the measured profile's mean sigma
  double sigma = 0.0;  ///< m, √(σ_cv² + σ̄_meas²), the noise the information is scaled by
};

/// The search's outcome.
struct SearchResult {
  std::vector<Evaluation> evaluations;  ///< in run order
  std::size_t best = 0;                 ///< index of the least error among them
  Identifiability identifiability;
  double surrogate_sigma = 0.0;  ///< m, the last surrogate's residual standard deviation
};

/// Runs a batch of points of the unit cube (in parallel, as the caller sees fit) and returns
/// each one's steady profile. A point whose run fails throws.
using BatchEvaluator =
    std::function<std::vector<SteadyProfile>(const std::vector<std::vector<double>>&)>;

/// Minimises the profile error over the unit cube of `dims` parameters (docs/calibration.md).
/// The same seed and evaluator give the same result.
SearchResult search_profile(const Profile& measured, int dims, const SearchSettings& settings,
                            const BatchEvaluator& evaluate);

/// The minimum of the profile error of a surrogate fitted to the evaluations, searched by NLopt
/// from `start` (unit cube) over the coordinates marked `free` (the others stay at start's,
/// which may lie outside the cube: a prior outside the searched range).
std::vector<double> surrogate_optimum(const std::vector<Evaluation>& evaluations,
                                      const Profile& measured, const std::vector<double>& start,
                                      const std::vector<bool>& free);

/// The sensitivity and identifiability at u from a surrogate fitted to the evaluations (public
/// for tests): each parameter's effect against the noise, and the Fisher information
/// F = Jᵀ J / σ², σ² = σ_cv² + σ̄_meas², Cov = F⁻¹ (docs/calibration.md).
Identifiability identifiability_at(const std::vector<Evaluation>& evaluations,
                                   const std::vector<double>& u, const Profile& measured);

}  // namespace chutewear
