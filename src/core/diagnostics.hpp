// SPDX-License-Identifier: MIT
// Warnings collected during setup and run; printed to stderr and echoed in summary.json.
#pragma once

#include <string>
#include <vector>

namespace chutewear {

/// Collects warnings. Owned by the caller (the CLI) and passed by reference; no global state.
class Diagnostics {
 public:
  explicit Diagnostics(bool print = true) : print_(print) {}
  /// Records a warning and prints it to stderr as "warning: <text>" (unless printing is off).
  void warn(std::string text);
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  bool print_;
  std::vector<std::string> warnings_;
};

}  // namespace chutewear
