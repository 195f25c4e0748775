# SPDX-License-Identifier: MIT
target_sources(chutewear_cli PRIVATE main.cpp run_command.cpp fem_command.cpp report_command.cpp
                                     sweep_command.cpp child_process.cpp mpi_work_queue.cpp
                                     calibrate_command.cpp runtime_environment.cpp mpi_rank_comm.cpp)
# MPI (found in the top CMakeLists.txt) for `mpirun chutewear sweep` and `mpirun chutewear run`;
# without it a sweep runs on one machine and a run over several ranks is refused, both saying so.
if(MPI_CXX_FOUND)
  target_link_libraries(chutewear_cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(chutewear_cli PRIVATE CHUTEWEAR_HAVE_MPI)
endif()
target_include_directories(chutewear_cli PRIVATE ${PROJECT_SOURCE_DIR})
# The report generator (Debian's python3-matplotlib) and the bundled default case, found in the
# source tree the program was built from.
target_compile_definitions(chutewear_cli PRIVATE
  CHUTEWEAR_REPORT_SCRIPT="${PROJECT_SOURCE_DIR}/tools/report/report.py"
  CHUTEWEAR_DEFAULT_CASE="${PROJECT_SOURCE_DIR}/cases/transfer-chute/case.yaml")
