// SPDX-License-Identifier: MIT
// Threading policy of the DEM loops.
#pragma once

#include <cstddef>

namespace chutewear {

/// Loops over fewer particles than this run on one thread: an OpenMP fork/join costs more than
/// the work (measured: tiny test worlds ran 40× slower on 2 threads). Results do not depend on
/// it, since every per-particle sum has a fixed order.
inline constexpr std::ptrdiff_t kMinParallel = 1024;

// The particle loops are scheduled statically on purpose: each thread then keeps the same
// particles' data in its cache through every loop of a step. Dynamic scheduling balanced the
// uneven contact work better but ran 10–15 % slower on 2 threads (docs/performance.md).

}  // namespace chutewear
