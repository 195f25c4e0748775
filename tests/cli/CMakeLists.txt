# SPDX-License-Identifier: MIT
# End-to-end tests of the CLI; outputs are read back with VTK's own reader (python3-vtk9),
# which lives in Debian's /usr/bin/python3 (not in a virtualenv python).
find_program(DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
# One CTest test per Python module (test_X.py is the test X), each a separate process, so CTest
# runs as many at once as there are cores (scripts/test.sh); cli_support.py holds what they
# share. COST is the module's seconds in Release on a 2-core machine with the rest of the suite
# beside it (docs/validation.md, "How the suite runs"): CTest starts the costliest first, so
# no long module is left to run alone at the end. Passive OpenMP waiting: the runs share the
# cores with the tests CTest runs beside them (tests/CMakeLists.txt).
set(cli_modules
  # module                   cost [s]
  test_mpi                  100  # mpirun -np 2, 3, 4, resumes, sources, chute, alone (below); only where CMake finds MPI
  test_cli_throughput        90
  test_upscaling             60
  test_cli_transfer_chute    55
  test_cli_curved_chute      50
  test_sweep                 30
  test_cli_calibration       30
  test_report                25
  test_cli_bundled_cases     20
  test_study_report          20
  test_cli_runtime           18
  test_cli_liner_life        17
  test_cli_resume            5
  test_cli_damaged           5
  test_cli_clumps            4
  test_cli_scenario_text     4
  test_cli_factories         3
  test_cli_meshes            3
  test_cli                   3)
# A module left out of the list would never run: refuse to configure.
file(GLOB present RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS test_*.py)
foreach(file ${present})
  string(REPLACE ".py" "" module ${file})
  if(NOT module IN_LIST cli_modules)
    message(FATAL_ERROR "tests/cli/${file} is not in the list of tests/cli/CMakeLists.txt")
  endif()
endforeach()
while(cli_modules)
  list(POP_FRONT cli_modules module cost)
  if(module STREQUAL "test_mpi" AND NOT MPI_CXX_FOUND)
    continue()
  endif()
  string(REPLACE "test_" "" name ${module})
  add_test(NAME ${name}
           COMMAND ${DEBIAN_PYTHON} -m unittest -v ${module}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES
    LABELS cli TIMEOUT 900 COST ${cost}
    ENVIRONMENT "CHUTEWEAR_BIN=$<TARGET_FILE:chutewear_cli>;CHUTEWEAR_ROOT=${PROJECT_SOURCE_DIR};OMP_WAIT_POLICY=PASSIVE;CHUTEWEAR_MPIEXEC=${MPIEXEC_EXECUTABLE}")
  # The MPI module runs alone (first: the costliest): its ranks poll while they wait, and beside
  # another test on the same cores its ~25 launches took 296 s in CI instead of ~70 s.
  if(name STREQUAL "mpi")
    set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE)
  endif()
endwhile()
