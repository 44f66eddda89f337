clumpflow_add_gtest(core_unit_tests unit
  SOURCES number_parsing_test.cpp atomic_file_test.cpp scene_node_test.cpp
  LIBS clumpflow::core)
