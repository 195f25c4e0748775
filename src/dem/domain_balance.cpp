// SPDX-License-Identifier: MIT
#include "dem/domain_balance.hpp"

#include <algorithm>

namespace chutewear {

std::vector<double> balanced_cuts(std::span<const std::uint64_t> histogram, double lo, double hi,
                                  int boxes, double min_width) {
  const std::size_t bins = histogram.size();
  const double bin = (hi - lo) / static_cast<double>(bins);
  std::uint64_t total = 0;
  for (const std::uint64_t w : histogram) total += w;
  std::vector<double> cuts;
  std::size_t b = 0;
  std::uint64_t below = 0;  // work in bins [0, b)
  for (int k = 1; k < boxes; ++k) {
    if (total == 0) {
      cuts.push_back(lo + (hi - lo) * k / boxes);
      continue;
    }
    // The k-th quantile: the first bin whose cumulative work reaches k/boxes of the total.
    const double target = static_cast<double>(total) * k / boxes;
    while (b + 1 < bins && static_cast<double>(below + histogram[b]) < target)
      below += histogram[b++];
    const double inside =
        histogram[b] > 0
            ? std::clamp((target - static_cast<double>(below)) / histogram[b], 0.0, 1.0)
            : 0.0;
    cuts.push_back(lo + (static_cast<double>(b) + inside) * bin);
  }
  for (std::size_t k = 1; k < cuts.size(); ++k)
    cuts[k] = std::max(cuts[k], cuts[k - 1] + min_width);
  return cuts;
}

}  // namespace chutewear
