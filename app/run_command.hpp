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
  bool resume = false;               ///< continue from the checkpoint in the output folder
  double checkpoint_seconds = 60.0;  ///< wall-clock seconds between checkpoints
  bool no_report = false;            ///< skip the report of a chute case
};

/// Validates, runs and writes the results, then (for a case with a chute, unless no_report)
/// the report; returns the exit code (0, 130 if interrupted, the report's if it failed).
/// Throws InputError for bad input before anything is written.
int run_command(const RunArgs& args);

/// Validates a case and prints what it contains, or with `expanded` the case as it runs (a
/// scenario's expansion, else the file); returns 0. Throws InputError if invalid.
int check_command(const std::string& case_path, bool expanded);

}  // namespace chutewear::app
