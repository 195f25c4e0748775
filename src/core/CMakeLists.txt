# SPDX-License-Identifier: MIT
target_sources(chutewear PRIVATE diagnostics.cpp memory_budget.cpp)
