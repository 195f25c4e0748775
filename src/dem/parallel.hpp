// SPDX-License-Identifier: MIT
// Threading policy of the DEM loops.
#pragma once

#include <omp.h>

#include <cstddef>
#include <optional>
#include <string_view>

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

/// The cores this process may use, the default thread count: the CPUs of its affinity mask
/// (sched_getaffinity: taskset, numactl, a batch system's binding), capped by the CPU quota of
/// its cgroup v2 and every parent (cpu.max; a container's --cpus). At least 1.
int available_cores();

/// The whole cores a cgroup v2 `cpu.max` text allows: ⌊quota / period⌋, at least 1; nullopt
/// for "max" (no limit) or text that is not "QUOTA PERIOD".
std::optional<int> cgroup_quota_cores(std::string_view cpu_max);

}  // namespace chutewear
