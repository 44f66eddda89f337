# SPDX-License-Identifier: BSD-3-Clause
clumpflow_add_gtest(core_unit_tests unit
  SOURCES number_parsing_test.cpp atomic_file_test.cpp scene_node_test.cpp xdmf_test.cpp progress_test.cpp yaml_loading_test.cpp provenance_test.cpp run_folder_test.cpp
  LIBS clumpflow::core)
clumpflow_add_gtest(core_hdf5_unit_tests unit
  SOURCES hdf5_file_test.cpp
  LIBS clumpflow::core_hdf5)
