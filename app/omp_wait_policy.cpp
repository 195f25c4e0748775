// SPDX-License-Identifier: MIT
// libgomp's default spins a waiting thread at every barrier for ~300 000 iterations before it
// sleeps; with another process on one of the cores, the spinner takes that core from the thread
// everyone waits for (docs/performance.md). Passive waiting sleeps at once.
#include "app/omp_wait_policy.hpp"

#include <unistd.h>

#include <cstdlib>

namespace chutewear::app {

void ensure_wait_policy(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr) return;
  if (setenv("OMP_WAIT_POLICY", "PASSIVE", 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Still here: no /proc. The variable is set, so children (a sweep's runs) get it anyway.
}

}  // namespace chutewear::app
