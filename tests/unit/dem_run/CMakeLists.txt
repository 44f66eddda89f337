clumpflow_add_gtest(dem_run_unit_tests unit
  SOURCES output_test.cpp output_directory_test.cpp
  LIBS clumpflow::dem_run clumpflow::core_hdf5)
target_include_directories(dem_run_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
