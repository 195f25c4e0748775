// SPDX-License-Identifier: MIT
// The program's OpenMP wait policy, set before the OpenMP runtime starts. libgomp's default
// spins a waiting thread at every barrier for ~300 000 iterations before it sleeps; with another
// process on one of the cores, the spinner takes that core from the thread everyone waits for,
// and two threads ran 2–7× slower than one (docs/performance.md). Passive waiting sleeps at
// once. libgomp reads its settings in its own constructor, which the dynamic loader runs after
// the executable's .preinit_array and before main(), so the variable is set from there; a
// user's own OMP_WAIT_POLICY or GOMP_SPINCOUNT is kept.
#include <cstdlib>

namespace {

void set_wait_policy(int, char**, char**) {
  if (std::getenv("OMP_WAIT_POLICY") == nullptr && std::getenv("GOMP_SPINCOUNT") == nullptr)
    setenv("OMP_WAIT_POLICY", "PASSIVE", 0);
}

// The ELF pre-initialisation array of the executable (System V gABI, "Initialization and
// Termination Functions").
[[gnu::section(".preinit_array"),
  gnu::used]] void (*const preinit_wait_policy)(int, char**, char**) = set_wait_policy;

}  // namespace
