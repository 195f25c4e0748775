// SPDX-License-Identifier: MIT
// parallel_sort gives std::sort's sequence for any thread count (values without ties).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "dem/fill.hpp"
#include "dem/parallel_sort.hpp"

namespace chutewear {
namespace {

TEST(ParallelSort, GivesTheSerialOrderForAnyThreadCount) {
  for (std::size_t n : {0u, 1u, 5u, 17u, 1000u, 20011u}) {
    // Many equal codes, told apart by the index (as the Morton keys of the spatial sort).
    std::uint64_t rng = 11 + n;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> key(n);
    for (std::uint32_t u = 0; u < n; ++u)
      key[u] = {static_cast<std::uint64_t>(50.0 * uniform01(rng)), u};
    std::vector<std::pair<std::uint64_t, std::uint32_t>> serial = key;
    std::sort(serial.begin(), serial.end());
    for (int threads = 1; threads <= 5; ++threads) {
      std::vector<std::pair<std::uint64_t, std::uint32_t>> v = key;
      parallel_sort(v, threads);
      EXPECT_EQ(v, serial) << n << " values, " << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace chutewear
