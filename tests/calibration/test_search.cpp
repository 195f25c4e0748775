// SPDX-License-Identifier: MIT
// The search on a profile model with known coefficients (the suite's identifiability test). The
// DEM rig takes ~20 s a run (docs/performance.md), too slow for the suite's 19 runs, so the
// "simulation" here is an analytic profile in the unit cube with the features the DEM shows:
// two coefficients that shape it strongly, one weakly, one not at all, and run-to-run noise
// (seeded). The same search code runs; the DEM version is the bundled example (docs).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "calibration/profile_search.hpp"

namespace chutewear {
namespace {

const std::vector<double> kRadii{0.005, 0.01, 0.015, 0.02, 0.025, 0.03, 0.035};
constexpr double kNoise = 2e-5;  // m, like the DEM profile's frame-averaged scatter

// h(r; u): the bed level moved by u0, the rise to the wall set by u2, u1 a 0.02 mm effect, u3
// no effect at all.
std::vector<double> model(const std::vector<double>& u) {
  std::vector<double> h;
  for (double r : kRadii) {
    const double s = r / 0.035;
    h.push_back(0.025 + 0.002 * u[0] + 0.003 * u[2] * s * s + 2e-5 * u[1] * s);
  }
  return h;
}

struct NoisyModel {
  std::mt19937_64 rng{99};
  std::vector<SteadyProfile> operator()(const std::vector<std::vector<double>>& points) {
    std::normal_distribution<double> noise(0.0, kNoise);
    std::vector<SteadyProfile> out;
    for (const auto& u : points) {
      SteadyProfile s;
      s.mean.r = kRadii;
      s.mean.h = model(u);
      for (double& v : s.mean.h) v += noise(rng);
      s.steady = true;
      out.push_back(s);
    }
    return out;
  }
};

SearchResult search_once() {
  const std::vector<double> truth{0.3, 0.6, 0.7, 0.5};
  const Profile measured{kRadii, model(truth), std::vector<double>(kRadii.size(), kNoise)};
  NoisyModel m;
  const BatchEvaluator eval = [&m](const auto& points) { return m(points); };
  return search_profile(measured, 4, SearchSettings{16, 2, 2, 1}, eval);
}

TEST(Search, RecoversTheIdentifiableCoefficientsAndFlagsTheOthers) {
  const SearchResult r = search_once();
  const Evaluation& best = r.evaluations[r.best];
  EXPECT_GE(r.evaluations.size(), 18u);  // 16 design runs and 1–2 per refinement round
  // Tolerance: the Fisher standard error of u0 and u2 is σ / (sensitivity √stations) ≈ 2e-5 /
  // (2e-3 · √7) ≈ 0.004 of the range, plus what a quadratic fit of 16 + 4 noisy points leaves;
  // 0.05 of the range (20 such errors, or 0.02 in μs,pp) is both safe and a real test.
  EXPECT_NEAR(best.u[0], 0.3, 0.05);
  EXPECT_NEAR(best.u[2], 0.7, 0.05);
  const Identifiability& id = r.identifiability;
  EXPECT_TRUE(id.identified[0]);
  EXPECT_TRUE(id.identified[2]);
  EXPECT_FALSE(id.identified[1]) << "a 0.02 mm effect is at the noise: not determined";
  EXPECT_FALSE(id.identified[3]) << "no effect at all";
  EXPECT_GT(id.sensitivity[0], 20.0 * id.sensitivity[3]);  // u3: the noise only
  EXPECT_LT(best.error, 3.0 * kNoise);
}

// The bundled DEM example's situation (docs/calibration.md): ten stations, run-to-run scatter
// of 0.29 mm, μs,pp moving the rise by 3.7 mm over its range, μr,pp and μs,pg by 1 mm, and
// μr,pg (u3) doing nothing. The quadratic surrogate fits the scatter, so u3 shows a
// "sensitivity" of 0.5–1.5 mm per range, and the local Fisher analysis with the fit's residual
// called it pinned down in 12 of these 30 seeds (2 standard errors ≤ ¼ range). Its effect
// against the leave-one-out noise stays below 2 in all 30 (at most 1.4; μs,pp: 2.5–5.5).
const std::vector<double> kTenStations{0.005,  0.0075, 0.01,  0.0125, 0.015,
                                       0.0175, 0.02,   0.025, 0.03,   0.035};
constexpr double kRunScatter = 2.9e-4;  // m

std::vector<double> dem_like(const std::vector<double>& u) {
  std::vector<double> h;
  for (double r : kTenStations) {
    const double s = r / 0.035;
    h.push_back(0.025 + 0.0037 * u[0] * s + 0.001 * u[1] * s * s + 0.001 * u[2] * (1.0 - s));
  }
  return h;
}

TEST(Search, AParameterWithoutEffectIsNotIdentifiedAtDemNoise) {
  int strong = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Profile measured{kTenStations, dem_like({0.3, 0.6, 0.7, 0.5}),
                           std::vector<double>(kTenStations.size(), kNoise)};
    std::mt19937_64 rng{seed};
    const BatchEvaluator eval = [&rng](const auto& points) {
      std::normal_distribution<double> scatter(0.0, kRunScatter);
      std::vector<SteadyProfile> out;
      for (const auto& u : points) {
        SteadyProfile s;
        s.mean = {kTenStations, dem_like(u), {}};
        for (double& v : s.mean.h) v += scatter(rng);
        out.push_back(s);
      }
      return out;
    };
    const Identifiability id =
        search_profile(measured, 4, SearchSettings{16, 2, 2, seed}, eval).identifiability;
    EXPECT_FALSE(id.identified[3]) << "seed " << seed << ": effect " << id.effect[3]
                                   << " m against noise " << id.effect_noise[3] << " m";
    // The leave-one-out error is a prediction error: at least the scatter's order (the fit's
    // residual underestimates it by the √(1 − p/n) of the degrees of freedom used).
    EXPECT_GT(id.cv_sigma, 0.8 * kRunScatter) << "seed " << seed;
    strong += id.identified[0] ? 1 : 0;
  }
  // μs,pp's 3.7 mm (RMS over the stations ≈ 2.2 mm, ~9 × its noise) stands out in every seed.
  EXPECT_EQ(strong, 30);
}

TEST(Search, SameSeedSameSearch) {
  const SearchResult a = search_once(), b = search_once();
  ASSERT_EQ(a.evaluations.size(), b.evaluations.size());
  for (std::size_t k = 0; k < a.evaluations.size(); ++k) {
    EXPECT_EQ(a.evaluations[k].u, b.evaluations[k].u);
    EXPECT_EQ(a.evaluations[k].error, b.evaluations[k].error);
  }
  EXPECT_EQ(a.best, b.best);
}

}  // namespace
}  // namespace chutewear
