// SPDX-License-Identifier: MIT
#include "calibration/profile_search.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "calibration/latin_hypercube.hpp"
#include "calibration/surrogate.hpp"

namespace chutewear {
namespace {

Evaluation evaluation(const std::vector<double>& u, const SteadyProfile& run,
                      const Profile& measured, int round) {
  Evaluation e;
  e.u = u;
  e.round = round;
  e.steady = run.steady;
  for (double r : measured.r) e.heights.push_back(interpolate_height(run.mean, r));
  e.error = profile_error(Profile{measured.r, e.heights, {}}, measured);
  return e;
}

QuadraticSurrogate fit(const std::vector<Evaluation>& evals) {
  std::vector<std::vector<double>> u, h;
  for (const Evaluation& e : evals) {
    u.push_back(e.u);
    h.push_back(e.heights);
  }
  return QuadraticSurrogate(u, h);
}

// The surrogate's profile error over the free coordinates `dims` of a point `fixed`.
struct Objective {
  const QuadraticSurrogate* surrogate;
  const Profile* measured;
  std::vector<double> fixed;
  std::vector<std::size_t> dims;
  std::vector<double> full(const std::vector<double>& x) const {
    std::vector<double> u = fixed;
    for (std::size_t k = 0; k < dims.size(); ++k) u[dims[k]] = x[k];
    return u;
  }
};

double surrogate_error(const std::vector<double>& x, std::vector<double>&, void* data) {
  const auto* o = static_cast<const Objective*>(data);
  return profile_error(Profile{o->measured->r, o->surrogate->predict(o->full(x)), {}},
                       *o->measured);
}

// The surrogate's local minimum from `start` over the `free` coordinates (NLopt BOBYQA, Powell
// 2009; COBYLA in 1-D, where BOBYQA's interpolation set is too small).
std::vector<double> minimise(const QuadraticSurrogate& s, const Profile& measured,
                             std::vector<double> start, const std::vector<bool>& free) {
  std::vector<std::size_t> dims;
  for (std::size_t k = 0; k < start.size(); ++k)
    if (free[k]) dims.push_back(k);
  if (dims.empty()) return start;
  const unsigned d = static_cast<unsigned>(dims.size());
  nlopt::opt opt(d == 1 ? nlopt::LN_COBYLA : nlopt::LN_BOBYQA, d);
  opt.set_lower_bounds(std::vector<double>(d, 0.0));
  opt.set_upper_bounds(std::vector<double>(d, 1.0));
  Objective o{&s, &measured, start, dims};
  opt.set_min_objective(surrogate_error, &o);
  opt.set_xtol_abs(1e-6);
  opt.set_maxeval(5000);
  std::vector<double> x;
  for (std::size_t k : dims) x.push_back(std::clamp(start[k], 0.0, 1.0));
  double value = 0.0;
  try {
    opt.optimize(x, value);
  } catch (const nlopt::roundoff_limited&) {
    // The point reached is kept: the surrogate is flat to rounding there.
  }
  return o.full(x);
}

std::vector<bool> all_free(std::size_t d) {
  return std::vector<bool>(d, true);
}

}  // namespace

std::vector<double> surrogate_optimum(const std::vector<Evaluation>& evaluations,
                                      const Profile& measured, const std::vector<double>& start,
                                      const std::vector<bool>& free) {
  return minimise(fit(evaluations), measured, start, free);
}

Identifiability identifiability_at(const std::vector<Evaluation>& evals,
                                   const std::vector<double>& u, const Profile& measured) {
  const QuadraticSurrogate s = fit(evals);
  const Eigen::MatrixXd j = s.jacobian(u);
  const Eigen::Index d = j.cols();
  const auto stations = static_cast<double>(j.rows());
  constexpr double inf = std::numeric_limits<double>::infinity();
  Identifiability id;
  for (double v : measured.sigma)
    id.measurement_sigma += v / static_cast<double>(measured.sigma.size());
  id.cv_sigma = s.loo_sigma();
  id.sigma = std::hypot(id.cv_sigma, id.measurement_sigma);
  // Cov = σ² (JᵀJ)⁻¹ through the eigen-decomposition, so a direction the profile does not see
  // (eigenvalue ≈ 0) gives an infinite variance instead of a meaningless number.
  const Eigen::MatrixXd info = j.transpose() * j;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(info);
  const double floor = 1e-12 * std::max(eig.eigenvalues().maxCoeff(), 1e-300);
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(d, d);
  Eigen::VectorXd blind = Eigen::VectorXd::Zero(d);
  for (Eigen::Index k = 0; k < d; ++k) {
    const Eigen::VectorXd v = eig.eigenvectors().col(k);
    if (eig.eigenvalues()(k) > floor)
      cov += v * v.transpose() / eig.eigenvalues()(k);
    else
      blind += v.cwiseAbs2();
  }
  cov *= id.sigma * id.sigma;
  const bool noise_known = std::isfinite(id.sigma);
  id.correlation = Eigen::MatrixXd::Constant(d, d, std::numeric_limits<double>::quiet_NaN());
  for (Eigen::Index k = 0; k < d; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    id.sensitivity.push_back(j.col(k).norm() / std::sqrt(stations));
    // The whole effect of u_k on the profile, and the error of that predicted difference.
    std::vector<double> low = u, high = u;
    low[kk] = 0.0;
    high[kk] = 1.0;
    const std::vector<double> h0 = s.predict(low), h1 = s.predict(high);
    double sq = 0.0;
    for (std::size_t i = 0; i < h0.size(); ++i) sq += (h1[i] - h0[i]) * (h1[i] - h0[i]);
    id.effect.push_back(std::sqrt(sq / stations));
    id.effect_noise.push_back(
        std::hypot(id.cv_sigma * s.difference_error_factor(high, low), id.measurement_sigma));
    const bool undetermined = blind(k) > 1e-6 || !noise_known;
    const double se = undetermined ? inf : std::sqrt(cov(k, k));
    id.std_error.push_back(se);
    id.identified.push_back(id.effect[kk] > 2.0 * id.effect_noise[kk] && 2.0 * se <= 0.5);
  }
  for (Eigen::Index k = 0; k < d; ++k)
    for (Eigen::Index l = 0; l < d; ++l)
      if (std::isfinite(id.std_error[static_cast<std::size_t>(k)]) &&
          std::isfinite(id.std_error[static_cast<std::size_t>(l)]))
        id.correlation(k, l) = cov(k, l) / std::sqrt(cov(k, k) * cov(l, l));
  return id;
}

SearchResult search_profile(const Profile& measured, int dims, const SearchSettings& settings,
                            const BatchEvaluator& evaluate) {
  SearchResult out;
  // 1. The design: a Latin hypercube of DEM runs.
  const auto design = latin_hypercube(settings.samples, dims, settings.seed);
  const auto runs = evaluate(design);
  for (std::size_t p = 0; p < design.size(); ++p)
    out.evaluations.push_back(evaluation(design[p], runs[p], measured, 0));
  for (int round = 1; round <= settings.refinements; ++round) {
    // 2. Fit the surrogate to every run so far and minimise its error from the best runs.
    const QuadraticSurrogate s = fit(out.evaluations);
    std::vector<std::size_t> order(out.evaluations.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return out.evaluations[a].error < out.evaluations[b].error;
    });
    std::vector<std::vector<double>> candidates;
    for (std::size_t k = 0;
         k < order.size() && static_cast<int>(candidates.size()) < settings.batch; ++k) {
      const std::vector<double> u = minimise(s, measured, out.evaluations[order[k]].u,
                                             all_free(static_cast<std::size_t>(dims)));
      // 3. Distinct optima only (closer than 2 % of the range counts as the same point).
      const bool known = std::any_of(candidates.begin(), candidates.end(), [&](const auto& c) {
        double d2 = 0.0;
        for (std::size_t i = 0; i < u.size(); ++i) d2 += (c[i] - u[i]) * (c[i] - u[i]);
        return d2 < 0.02 * 0.02;
      });
      if (!known) candidates.push_back(u);
    }
    // 4. DEM runs at the candidates: they join the data of the next fit.
    const auto confirm = evaluate(candidates);
    for (std::size_t p = 0; p < candidates.size(); ++p)
      out.evaluations.push_back(evaluation(candidates[p], confirm[p], measured, round));
  }
  for (std::size_t k = 0; k < out.evaluations.size(); ++k)
    if (out.evaluations[k].error < out.evaluations[out.best].error) out.best = k;
  out.identifiability = identifiability_at(out.evaluations, out.evaluations[out.best].u, measured);
  out.surrogate_sigma = fit(out.evaluations).residual_sigma();
  return out;
}

}  // namespace chutewear
