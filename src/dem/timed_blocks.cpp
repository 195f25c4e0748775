// SPDX-License-Identifier: MIT
#include "dem/timed_blocks.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace chutewear {

void TimedBlocks::prepare(int threads) {
  const std::size_t parts = static_cast<std::size_t>(std::max(threads, 1));
  if (boundary_.size() == parts + 1) return;
  boundary_.resize(parts + 1);
  for (std::size_t k = 0; k <= parts; ++k)
    boundary_[k] = static_cast<double>(k) / static_cast<double>(parts);
  seconds_.assign(parts, 0.0);
}

std::pair<std::size_t, std::size_t> TimedBlocks::share(std::size_t n) const {
  const std::size_t parts = static_cast<std::size_t>(omp_get_num_threads());
  const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
  const bool prepared = boundary_.size() == parts + 1;
  const auto index = [&](std::size_t k) -> std::size_t {
    if (k == parts) return n;
    const double f = prepared ? boundary_[k] : static_cast<double>(k) / static_cast<double>(parts);
    return std::min(n, static_cast<std::size_t>(std::llround(f * static_cast<double>(n))));
  };
  return {index(t), index(t + 1)};
}

void TimedBlocks::record(double seconds) {
  const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
  if (static_cast<std::size_t>(omp_get_num_threads()) == seconds_.size()) seconds_[t] = seconds;
}

void TimedBlocks::rebalance() {
  const std::size_t parts = seconds_.size();
  if (parts < 2) return;
  double total = 0.0;
  for (double s : seconds_) total += s;
  if (!(total > 0.0)) return;
  // Cost per unit fraction in each block (piecewise constant); the new boundaries cut the
  // cumulative cost into equal parts. A block never shrinks below a floor, so its cost stays
  // measurable.
  const double floor = 0.02 / static_cast<double>(parts);
  std::vector<double> target(parts + 1, 0.0);
  target[parts] = 1.0;
  double cost_before = 0.0;
  std::size_t block = 0;
  for (std::size_t k = 1; k < parts; ++k) {
    const double want = total * static_cast<double>(k) / static_cast<double>(parts);
    while (block + 1 < parts && cost_before + seconds_[block] < want)
      cost_before += seconds_[block++];
    const double width = boundary_[block + 1] - boundary_[block];
    const double inside = seconds_[block] > 0.0 ? (want - cost_before) / seconds_[block] : 0.5;
    target[k] = boundary_[block] + std::clamp(inside, 0.0, 1.0) * width;
  }
  for (std::size_t k = 1; k < parts; ++k)
    boundary_[k] = std::clamp(0.5 * (boundary_[k] + target[k]), boundary_[k - 1] + floor,
                              1.0 - floor * static_cast<double>(parts - k));
}

}  // namespace chutewear
