// SPDX-License-Identifier: MIT
// The chute's wear rate by batch means (run/wear_rate_fit.hpp) on synthetic timeseries whose
// true rate and noise are known.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "run/wear_rate_fit.hpp"

namespace chutewear {
namespace {

namespace fs = std::filesystem;

// Writes DIR/timeseries.csv with rows every dt from 0 to t_end: the deepest depth `deep(t)`,
// the 95 % depth at half of it and the mean at a quarter (volume = mean × area, area 2 m²).
std::string write_series(const std::string& name, double dt, double t_end,
                         const std::function<double(double)>& deep) {
  const fs::path dir = fs::temp_directory_path() / ("chutewear_fit_" + name);
  fs::create_directories(dir);
  std::ofstream f(dir / "timeseries.csv");
  f << "time,step,chute.wear_volume,chute.max_wear_depth,chute.p95_wear_depth\n";
  f.precision(17);
  for (int i = 0; i * dt <= t_end + 1e-12; ++i) {
    const double t = i * dt, d = deep(t);
    f << t << ',' << i << ',' << 2.0 * 0.25 * d << ',' << d << ',' << 0.5 * d << '\n';
  }
  return dir.string();
}

// A deterministic noise in [−1, 1] (splitmix64 hash of the row).
double noise(double t) {
  std::uint64_t z = static_cast<std::uint64_t>(std::llround(t * 1e6)) + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return static_cast<double>(z >> 11) / 4503599627370496.0 - 1.0;
}

TEST(WearRateFit, LinearWearIsSteadyWithItsRateAndNoError) {
  const std::string dir = write_series("linear", 0.02, 2.0, [](double t) { return 3e-9 * t; });
  const WearRateFit fit = fit_wear_rate(dir, "chute", 2.0, 1.0, 0.1);
  EXPECT_NEAR(fit.max_depth.value, 3e-9, 1e-20);
  EXPECT_NEAR(fit.p95_depth.value, 1.5e-9, 1e-20);
  EXPECT_NEAR(fit.mean_depth.value, 0.75e-9, 1e-20);
  EXPECT_NEAR(fit.max_depth.std_error, 0.0, 1e-20);
  EXPECT_EQ(fit.batches, kMaxBatches);
  EXPECT_EQ(fit.rows, 51u);
  EXPECT_TRUE(fit.steady);
}

TEST(WearRateFit, StandardErrorFollowsTheNoiseOfTheIncrements) {
  // Depth increments of rate·dt with uniform noise ±a per row: the window's rate is exact to
  // the end rows' noise, and each of the 10 batches (5 rows, 0.1 s) has a rate scattered by
  // about a √(2/3) / 0.1 s (two independent end values, uniform variance a²/3). So the standard
  // error is ~a √(2/3) / 0.1 / √10 = 2.6 a /s; a = 1e-11 m gives 2.6e-11 m/s, 0.9 % of 3e-9.
  // The sample standard deviation of 10 batches scatters by ~25 %: the test allows 2×.
  const double a = 1e-11;
  const std::string dir =
      write_series("noisy", 0.02, 2.0, [&](double t) { return 3e-9 * t + a * noise(t); });
  const WearRateFit fit = fit_wear_rate(dir, "chute", 2.0, 1.0, 0.1);
  EXPECT_NEAR(fit.max_depth.value, 3e-9, 2.0 * a / 1.0);
  EXPECT_GT(fit.max_depth.std_error, 0.5 * 2.6e-11);
  EXPECT_LT(fit.max_depth.std_error, 2.0 * 2.6e-11);
  EXPECT_TRUE(fit.steady);
}

TEST(WearRateFit, ATooNoisyRateIsNotSteady) {
  // Noise 100× larger: a relative standard error of ~90 %, far above 10 %.
  const std::string dir =
      write_series("too_noisy", 0.02, 2.0, [](double t) { return 3e-9 * t + 1e-9 * noise(t); });
  const WearRateFit fit = fit_wear_rate(dir, "chute", 2.0, 1.0, 0.1);
  EXPECT_GT(fit.max_depth.relative_error(), 0.1);
  EXPECT_FALSE(fit.steady);
}

TEST(WearRateFit, AGrowingRateIsATrendNotASteadyRate) {
  // The rate grows by half across the window (d = r (t + t²/2), rate r (1 + t) for t in
  // [1, 2]): the halves' rates differ by 20 % of the mean, 2.6 standard deviations of their
  // difference as estimated from the batches' own spread (which the trend alone causes).
  const std::string dir =
      write_series("trend", 0.02, 2.0, [](double t) { return 3e-9 * (t + 0.5 * t * t); });
  const WearRateFit fit = fit_wear_rate(dir, "chute", 2.0, 1.0, 0.5);
  EXPECT_LT(fit.max_depth.relative_error(), 0.5);  // the batch spread alone would pass
  EXPECT_FALSE(fit.steady);
}

TEST(WearRateFit, TooFewBatchesAreNotSteady) {
  // 0.2 s of window: 10 intervals, 5 batches of 2, one short of kMinBatches.
  const std::string dir = write_series("short", 0.02, 1.2, [](double t) { return 3e-9 * t; });
  const WearRateFit fit = fit_wear_rate(dir, "chute", 2.0, 1.0, 0.1);
  EXPECT_EQ(fit.batches, 5u);
  EXPECT_FALSE(fit.steady);
}

TEST(WearRateFit, EnergyRatesCountTheWindowOnly) {
  // The energies grow at 5 and 7 W after a burst of 100 J at t = 0.5 s, before the window from
  // t = 1 s: the rates are 5 and 7 W exactly, with no spread between batches.
  const fs::path dir = fs::temp_directory_path() / "chutewear_fit_energies";
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "timeseries.csv");
    f << "time,step,chute.wear_volume,chute.max_wear_depth,chute.p95_wear_depth,"
         "chute.normal_energy,chute.tangential_energy\n";
    f.precision(17);
    for (int i = 0; i <= 100; ++i) {
      const double t = 0.02 * i, e = t >= 0.5 ? 100.0 : 0.0;
      f << t << ',' << i << ',' << 2e-9 * t << ',' << 4e-9 * t << ',' << 2e-9 * t << ','
        << e + 5.0 * t << ',' << e + 7.0 * t << '\n';
    }
  }
  const WearRateFit fit = fit_wear_rate(dir.string(), "chute", 2.0, 1.0, 0.1);
  EXPECT_NEAR(fit.normal_power.value, 5.0, 1e-9);
  EXPECT_NEAR(fit.tangential_power.value, 7.0, 1e-9);
  EXPECT_NEAR(fit.normal_power.std_error, 0.0, 1e-9);
  EXPECT_NEAR(fit.max_depth.value, 4e-9, 1e-18);
}

}  // namespace
}  // namespace chutewear
