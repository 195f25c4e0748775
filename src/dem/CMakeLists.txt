# SPDX-License-Identifier: MIT
target_sources(chutewear PRIVATE material.cpp hertz_damping.cpp particles.cpp neighbor_list.cpp
                                 time_step.cpp solver.cpp solver_order.cpp spatial_order.cpp
                                 timed_blocks.cpp fill.cpp overlap_check.cpp mesh_wall.cpp
                                 mesh_candidates.cpp domain_grid.cpp domain_balance.cpp domain.cpp
                                 solver_domain.cpp)
target_sources(chutewear PRIVATE insertion_region.cpp region_walls.cpp size_distribution.cpp size_classes.cpp factory.cpp
                                 outflow.cpp)
target_sources(chutewear PRIVATE clump_template.cpp rigid_body.cpp material_presets.cpp bodies.cpp)
target_sources(chutewear PRIVATE parallel.cpp world.cpp)
