// SPDX-License-Identifier: MIT
// The program's OpenMP wait policy (docs/performance.md, "Threads on a busy machine").
#pragma once

namespace chutewear::app {

/// Makes the OpenMP runtime wait passively unless the user chose a policy (OMP_WAIT_POLICY or
/// GOMP_SPINCOUNT). libgomp reads its settings once, when it is loaded, before main(): the
/// program sets OMP_WAIT_POLICY=PASSIVE and executes itself again (/proc/self/exe, the same
/// arguments). Returns only when the policy was already set or the re-execution failed (then
/// libgomp's default stays: correct results, slower beside a busy process).
void ensure_wait_policy(char** argv);

}  // namespace chutewear::app
