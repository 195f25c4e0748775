// SPDX-License-Identifier: MIT
// Reordering an array by a permutation without a second copy of it: the renumberings of the
// spatial sort (every per-sphere array, the pair and wall contact state) would otherwise each
// hold the old and the new array at once, which set the run's peak memory.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <utility>
#include <vector>

namespace chutewear {

/// v[s] ← v[old_of(s)] for every s (old_of a permutation of 0 .. v.size() − 1), in place: each
/// cycle of the permutation is followed once with one element held aside. `done` is scratch
/// (one bit per element). The values are only moved, never computed: the result is the gather
/// into a copy, bit for bit.
template <class T, class OldOf>
void permute_in_place(std::span<T> v, const OldOf& old_of, std::vector<bool>& done) {
  done.assign(v.size(), false);
  for (std::size_t s = 0; s < v.size(); ++s) {
    if (done[s]) continue;
    T held = std::move(v[s]);
    std::size_t at = s;
    for (;;) {
      done[at] = true;
      const std::size_t from = old_of(at);
      if (from == s) {
        v[at] = std::move(held);
        break;
      }
      v[at] = std::move(v[from]);
      at = from;
    }
  }
}

/// Runs every job once, several at a time on `threads` threads: the renumberings of the spatial
/// sort are independent arrays, each permuted by one thread (with its own scratch), so the
/// result is the serial one.
inline void run_each(const std::vector<std::function<void()>>& jobs, int threads) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(jobs.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::ptrdiff_t k = 0; k < n; ++k) jobs[static_cast<std::size_t>(k)]();
}

}  // namespace chutewear
