// SPDX-License-Identifier: MIT
// `chutewear run` and `chutewear check`.
#pragma once

#include <string>

namespace chutewear::app {

/// Arguments of `chutewear run`.
struct RunArgs {
  std::string case_path;
  std::string out_dir;  ///< empty: results/<case name>
  int threads = 1;
  bool quiet = false;
  bool resume = false;  ///< continue from the checkpoint in the output folder
};

/// Validates, runs and writes the results; returns the exit code (0, or 130 if interrupted).
/// Throws InputError for bad input before anything is written.
int run_command(const RunArgs& args);

/// Validates a case and prints what it contains; returns 0. Throws InputError if invalid.
int check_command(const std::string& case_path);

}  // namespace chutewear::app
