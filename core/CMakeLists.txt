# SPDX-License-Identifier: BSD-3-Clause
add_library(clumpflow_core
  src/input_error.cpp
  src/number_parsing.cpp
  src/atomic_file.cpp
  src/scene_node.cpp
  src/yaml_json.cpp
  src/yaml_loading.cpp
  src/xdmf.cpp
  src/progress.cpp
  src/run_folder.cpp
  src/run_summary.cpp
  src/provenance.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/git_describe.cpp
)
# git describe of the source tree, refreshed at every build (the file is rewritten only when it changes).
add_custom_target(clumpflow_git_describe
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/git_describe.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/write_git_describe.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/git_describe.cpp
  COMMENT "clumpflow: git describe")
add_library(clumpflow::core ALIAS clumpflow_core)
add_dependencies(clumpflow_core clumpflow_git_describe)
target_include_directories(clumpflow_core PUBLIC include)
target_link_libraries(clumpflow_core PUBLIC clumpflow::options fmt::fmt yaml-cpp nlohmann_json::nlohmann_json Eigen3::Eigen ${CMAKE_DL_LIBS})
add_subdirectory(hdf5)
if(NOT CLUMPFLOW_UNIT_TESTS_ONLY)
  add_subdirectory(petsc)
endif()
