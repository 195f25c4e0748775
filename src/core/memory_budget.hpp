// SPDX-License-Identifier: MIT
// Whether a case fits in the machine: its own memory estimate against what the machine has left,
// checked while reading, before the particles, triangles or FEM nodes are allocated.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace chutewear {

/// Lower bounds of the bytes one particle, one wall triangle and one FEM node take, so that a
/// case refused cannot run (each sums the arrays the object fills; see memory_budget.cpp).
inline constexpr double kBytesPerParticle = 256.0;
inline constexpr double kBytesPerTriangle = 248.0;
inline constexpr double kBytesPerFemNode = 2160.0;

/// Particles a case may hold: the solver's indices are 32-bit (neighbour partners) and its
/// particle loops count in int.
inline constexpr std::uint64_t kMaxParticles = 2'147'483'647ull;

/// Bytes this process may still allocate: the smallest of /proc/meminfo's MemAvailable, the
/// cgroup's memory.max − memory.current where a limit is set and the address-space limit
/// (ulimit -v) less the process's size; physical memory (sysconf) where /proc is absent.
std::uint64_t available_memory();

/// Nothing when `bytes` fit in available_memory(); else the reason, as "needs about 2.4e+11
/// bytes (220 GiB) of memory for WHAT, more than the 19 GiB available".
std::optional<std::string> memory_shortfall(double bytes, const std::string& what);

}  // namespace chutewear
