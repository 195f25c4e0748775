# SPDX-License-Identifier: MIT
target_sources(chutewear_cli PRIVATE main.cpp run_command.cpp fem_command.cpp)
target_include_directories(chutewear_cli PRIVATE ${PROJECT_SOURCE_DIR})
