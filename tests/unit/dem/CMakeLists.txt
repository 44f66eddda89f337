# SPDX-License-Identifier: BSD-3-Clause
# Unit tests of the DEM engine (docs/dem.md). Expected values are closed forms or independent integrations
# written in the tests; every tolerance says why it is what it is.
clumpflow_add_gtest(dem_unit_tests unit
  SOURCES cone_ring_contact_test.cpp insertion_region_test.cpp sphere_spin_test.cpp spatial_sorting_test.cpp rate_insertion_test.cpp cone_wall_test.cpp mesh_wall_test.cpp moving_wall_test.cpp normal_impact_test.cpp rotation_test.cpp neighbour_list_test.cpp oblique_impact_test.cpp contact_model_test.cpp rolling_test.cpp gas_test.cpp engine_test.cpp walls_time_step_test.cpp insertion_test.cpp engine_state_test.cpp engine_state_walls_test.cpp fluid_force_test.cpp fluid_force_clump_test.cpp fluid_force_engine_test.cpp
  LIBS clumpflow::dem_engine)
