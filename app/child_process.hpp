// SPDX-License-Identifier: MIT
// Starting and waiting for child processes without a shell (the report script, sweep cases).
#pragma once

#include <sys/types.h>

#include <string>
#include <utility>
#include <vector>

namespace chutewear::app {

/// Starts args[0] (an absolute path) with `args` and this process's environment less the MPI
/// launcher's variables (OMPI_*, PMI_*, PMIX_*: a child is never a rank of our job). With a
/// `log_path`, its stdout and stderr go to that file (truncated); else it shares ours. Throws
/// RunError naming the program when it cannot be started.
pid_t start_child(std::vector<std::string> args, const std::string& log_path = "");

/// Waits for child `pid` (-1: any child). Returns (pid, exit code: its own, or 128 + the signal
/// that ended it); (-1, 1) when there is no child left. A signal that interrupts the wait
/// returns (0, 0) so the caller can look at its flags.
std::pair<pid_t, int> wait_child(pid_t pid);

/// The path of the running executable (/proc/self/exe).
std::string own_executable();

}  // namespace chutewear::app
