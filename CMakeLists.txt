# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(chutewear VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CHUTEWEAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CHUTEWEAR_TESTS "Build the test suite" ON)
# On by default: chutewear is built where it runs (scripts/build.sh), and the contact kernels
# gain ~15 % from the machine's vector instructions. Turn off for a binary to copy elsewhere.
option(CHUTEWEAR_NATIVE "Tune for the build machine (-march=native)" ON)

find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
# sqrt without the errno branch: lets the compiler emit one instruction in the contact kernels.
# (No -ffast-math: results must stay reproducible and IEEE.)
add_compile_options(-fno-math-errno)
if(CHUTEWEAR_NATIVE)
  add_compile_options(-march=native)
  # GCC 12 reports a false "may be used uninitialized" inside its own avx512fintrin.h (the
  # `__m512d __Y = __Y;` idiom) for every Eigen kernel once AVX-512 is enabled.
  add_compile_options(-Wno-maybe-uninitialized)
endif()
if(CHUTEWEAR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(chutewear STATIC)
target_include_directories(chutewear PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(chutewear PUBLIC yaml-cpp Eigen3::Eigen nlohmann_json::nlohmann_json
                                       OpenMP::OpenMP_CXX)
add_subdirectory(src)

# MPI (Debian's libopenmpi-dev), optional: `mpirun chutewear sweep` and `mpirun chutewear run`
# (app/CMakeLists.txt) and the MPI test (tests/cli). The C API through the C++ compiler (the
# project enables no C); the deprecated C++ bindings are skipped.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX)

add_executable(chutewear_cli)
set_target_properties(chutewear_cli PROPERTIES OUTPUT_NAME chutewear)
target_link_libraries(chutewear_cli PRIVATE chutewear CLI11::CLI11)
add_subdirectory(app)

if(CHUTEWEAR_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
