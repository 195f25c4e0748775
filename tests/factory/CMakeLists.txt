# SPDX-License-Identifier: MIT
chutewear_add_test_exe(factory_tests
  test_insertion_region.cpp test_size_distribution.cpp test_orientation.cpp test_factory.cpp
  test_outflow.cpp test_hopper_fill.cpp test_clump_scale.cpp
  test_size_classes.cpp test_clump_sizes.cpp test_region_walls.cpp)
