// SPDX-License-Identifier: MIT
// A sort on several threads whose result is std::sort's: for values without ties (a strict
// total order, e.g. keys paired with distinct indices) the sorted sequence is unique, so it
// cannot depend on the thread count.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace chutewear {

/// Sorts v ascending (operator<) on up to `threads` threads: equal parts sorted at once, then
/// merged pairwise, the merges of a round at once. Values must have no ties for the result to
/// be independent of `threads`.
template <class T>
void parallel_sort(std::vector<T>& v, int threads) {
  const std::size_t parts = static_cast<std::size_t>(std::max(1, threads));
  if (parts == 1 || v.size() < 2 * parts) {
    std::sort(v.begin(), v.end());
    return;
  }
  std::vector<std::size_t> bound(parts + 1);
  for (std::size_t k = 0; k <= parts; ++k) bound[k] = v.size() * k / parts;
  const auto at = [&](std::size_t k) {
    return v.begin() + static_cast<std::ptrdiff_t>(bound[std::min(k, parts)]);
  };
  const std::ptrdiff_t n_parts = static_cast<std::ptrdiff_t>(parts);
#pragma omp parallel num_threads(threads)
  {
#pragma omp for schedule(static, 1)
    for (std::ptrdiff_t k = 0; k < n_parts; ++k)
      std::sort(at(static_cast<std::size_t>(k)), at(static_cast<std::size_t>(k) + 1));
    for (std::size_t width = 1; width < parts; width *= 2) {
      const std::ptrdiff_t merges =
          static_cast<std::ptrdiff_t>((parts + 2 * width - 1) / (2 * width));
#pragma omp for schedule(static, 1)
      for (std::ptrdiff_t m = 0; m < merges; ++m) {
        const std::size_t k = static_cast<std::size_t>(m) * 2 * width;
        if (k + width < parts) std::inplace_merge(at(k), at(k + width), at(k + 2 * width));
      }
    }
  }
}

}  // namespace chutewear
