add_library(clumpflow_core
  src/input_error.cpp
  src/number_parsing.cpp
  src/atomic_file.cpp
  src/scene_node.cpp
  src/xdmf.cpp
  src/progress.cpp
)
add_library(clumpflow::core ALIAS clumpflow_core)
target_include_directories(clumpflow_core PUBLIC include)
target_link_libraries(clumpflow_core PUBLIC clumpflow::options fmt::fmt yaml-cpp nlohmann_json::nlohmann_json Eigen3::Eigen)
add_subdirectory(hdf5)
