// SPDX-License-Identifier: MIT
// libgomp's default spins a waiting thread at every barrier for ~300 000 iterations before it
// sleeps; with another process on one of the cores, the spinner takes that core from the thread
// everyone waits for (docs/performance.md). Passive waiting sleeps at once.
// OpenBLAS starts one thread per core when it loads, which spin in sched_yield for a while and
// then sleep; the program never uses them: CHOLMOD runs its BLAS on one thread (fem/solver.cpp,
// for results that do not depend on the core count), and nothing else calls BLAS.
#include "app/runtime_environment.hpp"

#include <unistd.h>

#include <cstdlib>

namespace chutewear::app {

void ensure_runtime_environment(char** argv) {
  bool changed = false;
  if (std::getenv("OMP_WAIT_POLICY") == nullptr && std::getenv("GOMP_SPINCOUNT") == nullptr)
    changed |= setenv("OMP_WAIT_POLICY", "PASSIVE", 1) == 0;
  if (std::getenv("OPENBLAS_NUM_THREADS") == nullptr)
    changed |= setenv("OPENBLAS_NUM_THREADS", "1", 1) == 0;
  if (!changed) return;
  execv("/proc/self/exe", argv);
  // Still here: no /proc. The variables are set, so children (a sweep's runs) get them anyway.
}

}  // namespace chutewear::app
