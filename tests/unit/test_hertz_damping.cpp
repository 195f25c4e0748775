// SPDX-License-Identifier: MIT
// The restitution of the no-tension Hertz dashpot and its inverse (hertz_damping.hpp) against
// two independent references: the PHYSICS.md A3 table and the fit of Thornton et al. (2013).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dem/hertz_damping.hpp"
#include "dem/material.hpp"

namespace chutewear {
namespace {

// The EDEM dashpot −2√(5/6) β √(Sn m*) is this one with ζ = −√(5/6) β. Clamped at Fn ≥ 0 it gives
// the e of the PHYSICS.md A3 table ("Fn clamped ≥ 0" column, an independent 1-D integration,
// 4 digits): the integrator must reproduce it to the table's rounding, 5e-5.
TEST(HertzDamping, ClampedEdemDashpotGivesThePhysicsTable) {
  struct Row {
    double e_in, e_out;
  };
  for (const Row& row : std::array{Row{0.2, 0.3249}, Row{0.4, 0.4720}, Row{0.5, 0.5503},
                                   Row{0.6, 0.6323}, Row{0.8, 0.8081}, Row{0.98, 0.9801}}) {
    const double zeta = -std::sqrt(5.0 / 6.0) * damping_ratio_from_restitution(row.e_in);
    EXPECT_NEAR(no_tension_restitution(zeta), row.e_out, 5e-5) << "e = " << row.e_in;
  }
  EXPECT_EQ(no_tension_restitution(0.0), 1.0);
}

// The inverse is exact to the integration (~1e-10); 1e-9 over e = 0.01 … 1.
TEST(HertzDamping, DampingRatioGivesTheRestitution) {
  for (double e : {0.01, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 0.99, 0.999}) {
    const double zeta = no_tension_damping_ratio(e);
    EXPECT_GT(zeta, 0.0);
    EXPECT_NEAR(no_tension_restitution(zeta), e, 1e-9) << "e = " << e;
  }
  EXPECT_EQ(no_tension_damping_ratio(1.0), 0.0);
  EXPECT_THROW(no_tension_damping_ratio(0.0), std::invalid_argument);
  EXPECT_THROW(no_tension_damping_ratio(1.5), std::invalid_argument);
}

// Thornton, Cummins & Cleary (2013), Appendix B, Eq. (B7) and Table 2: their fit of the same
// relation for "a Hertzian model with no attractive forces", γ = √(1/(1 − (1+e)² exp α) − 1),
// α = e (h1 + e (h2 + … + e h10)), damping 2γ √(m* Sn), i.e. γ is our ζ. The fit's residual is
// ~1e-3 in γ over e = 0.05 … 0.9 (measured 1.1e-3 at most); 3e-3 keeps a margin and still
// separates ζ from the EDEM −√(5/6) β (≥ 2 % smaller over this range).
double thornton_fit(double e) {
  constexpr std::array h{-6.918798, -16.41105, 146.8049,  -796.4559, 2928.711,
                         -7206.864, 11494.29,  -11342.18, 6276.757,  -1489.915};
  double poly = 0.0;
  for (auto k = h.size(); k-- > 0;) poly = h[k] + e * poly;
  return std::sqrt(1.0 / (1.0 - (1.0 + e) * (1.0 + e) * std::exp(e * poly)) - 1.0);
}

TEST(HertzDamping, AgreesWithTheFitOfThorntonEtAl2013) {
  double worst = 0.0;
  for (double e = 0.05; e < 0.9 + 1e-9; e += 0.05) {
    const double zeta = no_tension_damping_ratio(e);
    const double error = std::abs(zeta - thornton_fit(e)) / zeta;
    worst = std::max(worst, error);
    EXPECT_LT(error, 3e-3) << "e = " << e << ": ζ = " << zeta << ", fit " << thornton_fit(e);
  }
  testing::Test::RecordProperty("worst_difference_to_fit",
                                (testing::Message() << worst).GetString());
}

}  // namespace
}  // namespace chutewear
