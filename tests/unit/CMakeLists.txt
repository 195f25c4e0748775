# SPDX-License-Identifier: MIT
chutewear_add_test_exe(unit_tests
  test_materials.cpp test_contact_law.cpp test_hertz_damping.cpp test_neighbor_list.cpp test_time_step.cpp
  test_fill.cpp test_case_reader.cpp test_checkpoint.cpp test_overlap_check.cpp
  test_mesh_walls.cpp test_timed_blocks.cpp test_yaml_input.cpp test_belt_capacity.cpp
  test_wear_rate_fit.cpp test_spatial_order.cpp test_available_cores.cpp test_wear_case.cpp
  test_domain_grid.cpp test_domain_balance.cpp test_domain_units.cpp test_parallel_sort.cpp)
