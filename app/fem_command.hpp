// SPDX-License-Identifier: MIT
// `chutewear fem`: run a standalone FEM plate case.
#pragma once

#include <string>

namespace chutewear::app {

/// Reads and validates the FEM case at case_path, solves it and writes fem.vtu and summary.json
/// into out_dir (empty: results/<case name>). Nothing is written unless the case is valid and the
/// solve succeeds. Prints a short report to stdout unless quiet; errors go to stderr.
/// Returns the exit code: 0 ok, 2 bad input (chutewear::InputError, including a singular system
/// from missing supports), 1 run failure.
int run_fem_command(const std::string& case_path, const std::string& out_dir, bool quiet);

}  // namespace chutewear::app
