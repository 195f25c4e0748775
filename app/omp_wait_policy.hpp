// SPDX-License-Identifier: MIT
// The program's OpenMP wait policy (docs/performance.md, "Threads on a busy machine").
#pragma once

namespace chutewear::app {

/// libgomp iterations a waiting thread spins before it sleeps when the machine is idle: ~20 µs
/// by libgomp's own estimate of 100 000 per ms, longer than most waits at a flowing case's
/// barriers (the other thread's lag), far shorter than a time slice of a process that shares
/// the core.
inline constexpr int kIdleSpinCount = 2000;

/// The spin count for a run of `threads` threads on `cores` cores when the last minute's load
/// average is `load`: kIdleSpinCount when every thread has a free core (load + threads ≤
/// cores + 0.5), else 0 (sleep at once).
int spin_count_for(double load, int threads, int cores);

/// Sets libgomp's wait policy unless the user chose one (OMP_WAIT_POLICY or GOMP_SPINCOUNT):
/// passive, with the spin of spin_count_for for the machine's load at the start. libgomp reads
/// its settings once, when it is loaded, before main(): the program sets them and executes
/// itself again (/proc/self/exe, the same arguments). Returns when the policy was already set or
/// the re-execution failed (then libgomp's default stays: correct results, slower beside a busy
/// process).
void ensure_wait_policy(char** argv);

}  // namespace chutewear::app
