// SPDX-License-Identifier: MIT
// Load balance of a particle loop by measured time: contiguous blocks, one per thread, whose
// sizes follow the time each thread took last time (the contact loop's work is uneven: a pile
// on a plate costs far more per particle than the stream falling onto it).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace chutewear {

/// Splits items 0 … n−1 into contiguous blocks in thread order and moves the boundaries after
/// every loop so that each thread's block takes about the same time. The boundaries are kept
/// as fractions of n, so they survive insertions and deletions. Which thread takes an item
/// never changes a result (each item's sums have a fixed order), only the balance.
///
/// Use: `blocks.prepare(threads)`; inside `#pragma omp parallel num_threads(threads)` (several
/// loops may share one region), `auto [b, e] = blocks.share(n)`, the loop over [b, e),
/// `blocks.record(seconds)`; after the region, `blocks.rebalance()`.
class TimedBlocks {
 public:
  /// Before the parallel region: starts from equal blocks when the thread count changed.
  void prepare(int threads);
  /// The calling thread's block [begin, end) (equal blocks if the region has another thread
  /// count than prepared).
  std::pair<std::size_t, std::size_t> share(std::size_t n) const;
  /// The calling thread's time for its block [s].
  void record(double seconds);
  /// Moves the boundaries towards equal times (half-way, so that one disturbed step does not
  /// throw the split off).
  void rebalance();

 private:
  std::vector<double> boundary_;  // size threads + 1, 0 … 1
  std::vector<double> seconds_;   // per thread, of the last loop
};

}  // namespace chutewear
