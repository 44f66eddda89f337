# Command-line tests: run the real `clumpflow` binary and check its output and exit status.
clumpflow_add_gtest(cli_integration_tests integration
  SOURCES cli_runner.cpp clump_info_cli_test.cpp clump_make_cli_test.cpp drag_cli_test.cpp dem_cli_test.cpp ibm_cli_test.cpp
          aoa_sweep_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json fmt::fmt clumpflow::dem_run clumpflow::core_hdf5)
target_compile_definitions(cli_integration_tests PRIVATE CLUMPFLOW_BINARY="$<TARGET_FILE:clumpflow>")
add_dependencies(cli_integration_tests clumpflow)
