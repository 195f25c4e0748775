// SPDX-License-Identifier: MIT
#include "dem/parallel.hpp"

#include <sched.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace chutewear {
namespace {

// The cgroup v2 path of this process ("0::/user.slice/…" in /proc/self/cgroup), empty when it
// has none (cgroup v1 only, or no /proc).
std::string own_cgroup() {
  std::ifstream in("/proc/self/cgroup");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("0::", 0) == 0) return line.substr(3);
  return {};
}

// The tightest cpu.max quota from the process's cgroup up to the root of /sys/fs/cgroup.
std::optional<int> cgroup_cores() {
  std::string path = own_cgroup();
  if (path.empty()) return std::nullopt;
  std::optional<int> cores;
  while (true) {
    std::ifstream in("/sys/fs/cgroup" + path + (path.back() == '/' ? "" : "/") + "cpu.max");
    std::stringstream text;
    text << in.rdbuf();
    if (const auto c = in ? cgroup_quota_cores(text.str()) : std::nullopt)
      cores = std::min(cores.value_or(*c), *c);
    if (path == "/") return cores;
    const auto slash = path.find_last_of('/');
    path = slash == 0 ? "/" : path.substr(0, slash);
  }
}

}  // namespace

std::optional<int> cgroup_quota_cores(std::string_view cpu_max) {
  const auto space = cpu_max.find(' ');
  if (space == std::string_view::npos) return std::nullopt;
  const std::string_view quota_text = cpu_max.substr(0, space);
  std::string_view period_text = cpu_max.substr(space + 1);
  while (!period_text.empty() && (period_text.back() == '\n' || period_text.back() == ' '))
    period_text.remove_suffix(1);
  long long quota = 0, period = 0;
  const auto q = std::from_chars(quota_text.data(), quota_text.data() + quota_text.size(), quota);
  const auto p =
      std::from_chars(period_text.data(), period_text.data() + period_text.size(), period);
  if (q.ec != std::errc{} || q.ptr != quota_text.data() + quota_text.size() ||
      p.ec != std::errc{} || p.ptr != period_text.data() + period_text.size() || quota <= 0 ||
      period <= 0)
    return std::nullopt;  // "max 100000" (no limit) lands here too
  return static_cast<int>(std::max(1LL, quota / period));
}

int available_cores() {
  int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  cpu_set_t mask;
  CPU_ZERO(&mask);
  if (sched_getaffinity(0, sizeof mask, &mask) == 0) cores = std::max(1, CPU_COUNT(&mask));
  if (const auto quota = cgroup_cores()) cores = std::min(cores, *quota);
  return cores;
}

}  // namespace chutewear
