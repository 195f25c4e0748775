// SPDX-License-Identifier: MIT
#include "core/diagnostics.hpp"

#include <iostream>

namespace chutewear {

void Diagnostics::warn(std::string text) {
  if (print_) std::cerr << "warning: " << text << '\n';
  warnings_.push_back(std::move(text));
}

}  // namespace chutewear
