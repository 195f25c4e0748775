// SPDX-License-Identifier: MIT
// The program's OpenMP wait policy (docs/performance.md, "Threads on a busy machine").
#pragma once

namespace chutewear::app {

/// Sets libgomp's wait policy unless the user chose one (OMP_WAIT_POLICY or GOMP_SPINCOUNT):
/// passive, with the spin of wait_spin_count (dem/parallel.hpp) for the load the run starts into.
/// libgomp reads its settings once, when it is loaded, before main(): the program sets them and
/// executes itself again (/proc/self/exe, the same arguments). Returns when the policy was already
/// set or the re-execution failed (then libgomp's default stays: correct results, slower beside a
/// busy process).
void ensure_wait_policy(char** argv);

}  // namespace chutewear::app
