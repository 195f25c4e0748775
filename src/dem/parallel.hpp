// SPDX-License-Identifier: MIT
// Threading policy of the DEM loops.
#pragma once

#include <omp.h>

#include <cstddef>

namespace chutewear {

/// Loops over fewer particles than this run on one thread: an OpenMP fork/join costs more than
/// the work (measured: tiny test worlds ran 40× slower on 2 threads). Results do not depend on
/// it, since every per-particle sum has a fixed order.
inline constexpr std::ptrdiff_t kMinParallel = 1024;

// The particle loops are scheduled statically on purpose: each thread then keeps the same
// particles' data in its cache through every loop of a step. Dynamic scheduling balanced the
// uneven contact work better but ran 10–15 % slower on 2 threads (docs/performance.md). The
// contact loops, whose work per particle is uneven (a pile on a plate next to a falling
// stream), keep contiguous blocks but size them by the time they took (TimedBlocks).

/// Threads for a loop over n items: all of them, or one below kMinParallel.
inline int threads_for(std::size_t n) {
  return n > static_cast<std::size_t>(kMinParallel) ? omp_get_max_threads() : 1;
}

}  // namespace chutewear
