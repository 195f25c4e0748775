// SPDX-License-Identifier: MIT
// libgomp's default spins a waiting thread at every barrier for ~300 000 iterations before it
// sleeps; with another process on one of the cores, the spinner takes that core from the thread
// everyone waits for. Sleeping at once costs a futex wake-up per barrier instead, some 10 % of
// a flowing case's step on an idle machine. So: a short spin when the machine has a free core
// for every thread at the start, none otherwise (docs/performance.md, "Threads on a busy
// machine").
#include "app/omp_wait_policy.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "dem/parallel.hpp"

namespace chutewear::app {
namespace {

// The threads the command asks for: `--threads N` or `--threads=N`, else the default, every
// core the process may use.
int requested_threads(char** argv, int cores) {
  for (char** a = argv + 1; *a != nullptr; ++a) {
    const char* value = nullptr;
    if (std::strcmp(*a, "--threads") == 0 && a[1] != nullptr) value = a[1];
    if (std::strncmp(*a, "--threads=", 10) == 0) value = *a + 10;
    if (value != nullptr) return std::max(1, std::atoi(value));
  }
  return cores;
}

// The processes runnable besides this one as the run starts: the mean of a few looks at
// /proc/loadavg's count of runnable tasks, 2 ms apart. Not the load average: that still counts,
// for a minute, the runs a benchmark or a sweep made just before this one. A full machine when
// /proc/loadavg cannot be read.
double load_at_start(int cores) {
  constexpr int kLooks = 5;
  double sum = 0.0;
  for (int look = 0; look < kLooks; ++look) {
    if (look > 0) usleep(2000);
    int runnable = cores + 1;
    if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
      if (std::fscanf(f, "%*f %*f %*f %d/", &runnable) != 1) runnable = cores + 1;
      std::fclose(f);
    }
    sum += std::max(0, runnable - 1);
  }
  return sum / kLooks;
}

}  // namespace

void ensure_wait_policy(char** argv) {
  // Chosen by this very process before it executed itself again (execv keeps the pid); a
  // child (a sweep's runs) chooses anew, for the load it starts into.
  const std::string me = std::to_string(getpid());
  if (const char* chosen = std::getenv("CHUTEWEAR_WAIT_CHOSEN_BY"); chosen && me == chosen) return;
  const bool ours = std::getenv("CHUTEWEAR_WAIT_CHOSEN_BY") != nullptr;
  if (!ours &&
      (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr))
    return;  // the user's own choice
  const int cores = available_cores();
  const int threads = requested_threads(argv, cores);
  // One thread never waits at a barrier: no need to look at the load.
  const int spin = threads < 2 ? 0 : wait_spin_count(load_at_start(cores), threads, cores);
  if (setenv("OMP_WAIT_POLICY", "PASSIVE", 1) != 0 ||
      setenv("GOMP_SPINCOUNT", std::to_string(spin).c_str(), 1) != 0 ||
      setenv("CHUTEWEAR_WAIT_CHOSEN_BY", me.c_str(), 1) != 0)
    return;
  execv("/proc/self/exe", argv);
  // Still here: no /proc. The variables are set, so children get a choice anyway.
}

}  // namespace chutewear::app
