// SPDX-License-Identifier: MIT
// The settings of the program's runtime libraries that must be made before they load
// (docs/performance.md, "Threads on a busy machine").
#pragma once

namespace chutewear::app {

/// Makes the OpenMP runtime wait passively unless the user chose a policy (OMP_WAIT_POLICY or
/// GOMP_SPINCOUNT), and OpenBLAS start no thread pool unless the user set OPENBLAS_NUM_THREADS.
/// Both libraries read their settings once, when they are loaded, before main(): the program
/// sets the variables and executes itself again (/proc/self/exe, the same arguments). Returns
/// when nothing needed setting or the re-execution failed (then the libraries' defaults stay:
/// correct results, slower beside a busy process).
void ensure_runtime_environment(char** argv);

}  // namespace chutewear::app
