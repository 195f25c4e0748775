// SPDX-License-Identifier: MIT
// Sieve tables and Rosin–Rammler laws as size classes (dem/size_classes.hpp): the classes'
// sizes and mass fractions against the table and the law, and every bad input named.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/size_classes.hpp"
#include "test_helpers.hpp"

namespace chutewear {
namespace {

using test::expect_input_error;

TEST(SizeClasses, APassingTableGivesItsDifferencesAtTheGeometricMeans) {
  // 4–8 mm 30 %, 8–16 mm none, 16–32 mm 70 %: the empty class is left out.
  const auto c = sieve_classes({{0.004, 0.008, 0.016, 0.032}, {0.0, 0.3, 0.3, 1.0}, {}});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_DOUBLE_EQ(c[0].size, std::sqrt(0.004 * 0.008));
  EXPECT_DOUBLE_EQ(c[0].mass_fraction, 0.3);
  EXPECT_DOUBLE_EQ(c[1].size, std::sqrt(0.016 * 0.032));
  EXPECT_DOUBLE_EQ(c[1].mass_fraction, 0.7);
}

TEST(SizeClasses, ARetainedTableIsNormalised) {
  // Percentages retained per class, summing to 99 (rounded data): shares of the total.
  const auto c = sieve_classes({{0.01, 0.02, 0.04, 0.08}, {}, {33.0, 33.0, 33.0}});
  ASSERT_EQ(c.size(), 3u);
  for (const SizeClassShare& k : c) EXPECT_DOUBLE_EQ(k.mass_fraction, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(c[2].size, std::sqrt(0.04 * 0.08));
}

TEST(SizeClasses, RosinRammlerClassesHoldEqualMassesAtTheirMedians) {
  RosinRammler rr;
  rr.characteristic_size = 0.02;
  rr.uniformity = 1.5;
  rr.d_min = 0.005;
  rr.d_max = 0.06;
  rr.classes = 8;
  // The law itself: P(d′) = 1 − 1/e; P(d) = 1 − exp(−(d/d′)ⁿ) at one more size; the inverse.
  EXPECT_NEAR(rosin_rammler_passing(rr, 0.02), 1.0 - std::exp(-1.0), 1e-15);
  EXPECT_NEAR(rosin_rammler_passing(rr, 0.01), 1.0 - std::exp(-std::pow(0.5, 1.5)), 1e-15);
  EXPECT_NEAR(rosin_rammler_size(rr, rosin_rammler_passing(rr, 0.037)), 0.037, 1e-15);
  // d50 form: P(d50) = ½.
  RosinRammler median = rr;
  median.characteristic_size = rosin_rammler_characteristic_from_d50(0.015, 1.5);
  EXPECT_NEAR(rosin_rammler_passing(median, 0.015), 0.5, 1e-15);

  const auto c = rosin_rammler_classes(rr);
  ASSERT_EQ(c.size(), 8u);
  const double lo = rosin_rammler_passing(rr, 0.005), hi = rosin_rammler_passing(rr, 0.06);
  double total = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    // Equal mass per class, and the class's size at its own mass median: the passing of the
    // truncated law there is (k + ½)/K (round-off of a pow and a log).
    EXPECT_DOUBLE_EQ(c[k].mass_fraction, 1.0 / 8.0);
    EXPECT_NEAR((rosin_rammler_passing(rr, c[k].size) - lo) / (hi - lo), (k + 0.5) / 8.0, 1e-13);
    if (k > 0) {
      EXPECT_GT(c[k].size, c[k - 1].size);
    }
    total += c[k].mass_fraction;
  }
  EXPECT_NEAR(total, 1.0, 1e-15);
  EXPECT_GT(c.front().size, 0.005);
  EXPECT_LT(c.back().size, 0.06);
}

TEST(SizeClasses, BadSieveTablesNameTheValue) {
  expect_input_error([] { sieve_classes({}); }, "the sieve table is empty");
  expect_input_error([] { sieve_classes({{0.01}, {0.0}, {}}); }, "one aperture");
  expect_input_error(
      [] {
        sieve_classes({{0.01, 0.0}, {0.0, 1.0}, {}});
      },
      "sieve aperture[1] = 0 m must be > 0");
  expect_input_error(
      [] {
        sieve_classes({{0.02, 0.01, 0.04}, {0.0, 0.5, 1.0}, {}});
      },
      "sieve aperture[1] = 0.01 m is not above aperture[0] = 0.02 m");
  expect_input_error(
      [] {
        sieve_classes({{0.01, 0.02, 0.04}, {0.0, 0.6, 0.5}, {}});
      },
      "sieve passing[2] = 0.5 is below passing[1] = 0.6");
  expect_input_error(
      [] {
        sieve_classes({{0.01, 0.02}, {0.1, 1.0}, {}});
      },
      "sieve passing[0] = 0.1 must be 0");
  expect_input_error(
      [] {
        sieve_classes({{0.01, 0.02}, {0.0, 0.9}, {}});
      },
      "sieve passing[1] = 0.9 must be 1");
  expect_input_error([] { sieve_classes({{0.01, 0.02}, {0.0, 100.0}, {}}); }, "not percent");
  expect_input_error(
      [] {
        sieve_classes({{0.01, 0.02}, {0.0, 1.0}, {1.0}});
      },
      "exactly one of passing and retained");
  expect_input_error(
      [] {
        sieve_classes({{0.01, 0.02, 0.03}, {0.0, 1.0}, {}});
      },
      "3 apertures but 2 passing values");
  expect_input_error(
      [] {
        sieve_classes({{0.01, 0.02}, {}, {-1.0}});
      },
      "sieve retained[0] = -1 must be finite and ≥ 0");
  expect_input_error([] { sieve_classes({{0.01, 0.02}, {}, {0.0}}); }, "retains nothing");
}

TEST(SizeClasses, BadRosinRammlerLawsNameTheValue) {
  const RosinRammler good{0.02, 1.5, 0.005, 0.06, 8};
  RosinRammler r = good;
  r.uniformity = 0.0;
  expect_input_error([&] { rosin_rammler_classes(r); }, "uniformity n = 0 must be > 0");
  r = good;
  r.uniformity = -1.0;
  expect_input_error([&] { rosin_rammler_classes(r); }, "uniformity n = -1 must be > 0");
  r = good;
  r.characteristic_size = 0.0;
  expect_input_error([&] { rosin_rammler_classes(r); }, "characteristic size d' = 0 m must be > 0");
  r = good;
  r.d_max = 0.004;
  expect_input_error([&] { rosin_rammler_classes(r); }, "d_max = 0.004 m must be above d_min");
  r = good;
  r.classes = 0;
  expect_input_error([&] { rosin_rammler_classes(r); }, "classes = 0 must be ≥ 1");
  // Sizes a thousand d′ up carry no mass in double precision.
  r = good;
  r.d_min = 20.0;
  r.d_max = 40.0;
  expect_input_error([&] { rosin_rammler_classes(r); }, "holds no mass");
}

}  // namespace
}  // namespace chutewear
