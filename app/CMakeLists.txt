# SPDX-License-Identifier: BSD-3-Clause
# The `clumpflow` command line: parses, builds what the command needs, runs, reports. No physics here.
add_executable(clumpflow
  main.cpp
  command_support.cpp
  commands/clump_info_command.cpp
  commands/clump_make_command.cpp
  commands/drag_command.cpp
  commands/dem_command.cpp
  commands/ibm_command.cpp
  commands/unresolved_command.cpp
  commands/study_aoa_sweep_command.cpp
)
target_include_directories(clumpflow PRIVATE .)
target_link_libraries(clumpflow PRIVATE clumpflow::options clumpflow::geometry clumpflow::drag_report clumpflow::dem_run clumpflow::ibm clumpflow::unresolved clumpflow::study_drivers CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(clumpflow PRIVATE
  CLUMPFLOW_VERSION="${PROJECT_VERSION}"
  CLUMPFLOW_SCRIPT_DIR="${PROJECT_SOURCE_DIR}/scripts")
set_target_properties(clumpflow PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
