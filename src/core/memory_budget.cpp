// SPDX-License-Identifier: MIT
// The per-object bounds count only arrays that certainly exist, so they stay lower bounds:
// - particle: Particles' arrays (id 8, x v ω F τ 5 × 24, radius mass 1/m 1/I 4 × 8, material 4,
//   body 4 = 168 B) plus the fill's ParticleSpec it is made from (position, velocity, angular
//   velocity 3 × 24, radius 8, material 4, padding 4 = 88 B): 256 B;
// - triangle: TriangleMesh's per-triangle arrays (corner indices 12, normal 24, area 8, edge
//   indices 12, edge normals 72, neighbour slots 12, vertex-triangle entries 12, corner groups
//   12 = 164 B) plus the builder's three unmerged corners and indices (72 + 12 B): 248 B;
// - FEM node (hex20): 3 degrees of freedom whose stiffness rows hold at least the 20 nodes of
//   one element, 60 entries, 30 of them in the lower triangle; the matrix and its Cholesky
//   factor (at least as many entries) keep a value and a row index each (12 B):
//   3 × 30 × 12 × 2 = 2160 B.
#include "core/memory_budget.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace chutewear {
namespace {

// A value of /proc/meminfo in bytes ("MemAvailable:   19961204 kB").
std::optional<std::uint64_t> meminfo(const std::string& key) {
  std::ifstream in("/proc/meminfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key + ":", 0) != 0) continue;
    std::istringstream s(line.substr(key.size() + 1));
    std::uint64_t kib = 0;
    if (s >> kib) return kib * 1024;
  }
  return std::nullopt;
}

// A number in a cgroup v2 file of this process's group ("max" = no limit).
std::optional<std::uint64_t> cgroup_value(const std::string& name) {
  std::ifstream group("/proc/self/cgroup");
  std::string line, path;
  while (std::getline(group, line))
    if (line.rfind("0::", 0) == 0) path = line.substr(3);
  std::ifstream in("/sys/fs/cgroup" + path + "/" + name);
  std::uint64_t v = 0;
  if (in >> v) return v;
  return std::nullopt;
}

std::string gib(double bytes) {
  std::ostringstream s;
  s.precision(3);
  s << bytes / (1024.0 * 1024.0 * 1024.0) << " GiB";
  return s.str();
}

}  // namespace

std::uint64_t available_memory() {
  std::uint64_t bytes = 0;
  if (const auto m = meminfo("MemAvailable")) {
    bytes = *m;
  } else {
    bytes = static_cast<std::uint64_t>(sysconf(_SC_PHYS_PAGES)) *
            static_cast<std::uint64_t>(sysconf(_SC_PAGE_SIZE));
  }
  const auto limit = cgroup_value("memory.max"), used = cgroup_value("memory.current");
  if (limit && used) bytes = std::min(bytes, *limit > *used ? *limit - *used : 0);
  // An address-space limit (ulimit -v) counts the process's whole virtual size.
  rlimit as{};
  if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
    std::ifstream statm("/proc/self/statm");
    std::uint64_t pages = 0;
    statm >> pages;
    const std::uint64_t mapped = pages * static_cast<std::uint64_t>(sysconf(_SC_PAGE_SIZE));
    bytes = std::min<std::uint64_t>(bytes, as.rlim_cur > mapped ? as.rlim_cur - mapped : 0);
  }
  return bytes;
}

std::optional<std::string> memory_shortfall(double bytes, const std::string& what) {
  const double available = static_cast<double>(available_memory());
  if (std::isfinite(bytes) && bytes <= available) return std::nullopt;
  std::ostringstream s;
  s.precision(3);
  s << "needs about " << bytes << " bytes (" << gib(bytes) << ") of memory for " << what
    << ", more than the " << gib(available) << " available";
  return s.str();
}

}  // namespace chutewear
