// SPDX-License-Identifier: MIT
// Threading policy of the DEM loops.
#pragma once

#include <cstddef>

namespace chutewear {

/// Loops over fewer particles than this run on one thread: an OpenMP fork/join costs more than
/// the work (measured: tiny test worlds ran 40× slower on 2 threads). Results do not depend on
/// it, since every per-particle sum has a fixed order.
inline constexpr std::ptrdiff_t kMinParallel = 1024;

/// Chunk of particles a thread takes at a time in the contact loops. Contact work is uneven
/// (a falling cloud lands bottom first, a bed's top layer has few contacts), so those loops
/// are scheduled dynamically; the results do not depend on the schedule.
inline constexpr int kParallelChunk = 256;

}  // namespace chutewear
