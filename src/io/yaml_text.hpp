// SPDX-License-Identifier: MIT
// Numbers in generated case text (the scenarios write plain cases).
#pragma once

#include <iomanip>
#include <sstream>
#include <string>

namespace chutewear {

/// A number for generated YAML: 10 significant digits (reads back within 1e-10, stays legible).
inline std::string yaml_number(double v) {
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}

}  // namespace chutewear
