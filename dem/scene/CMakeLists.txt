# SPDX-License-Identifier: BSD-3-Clause
# Scene files of the DEM (docs/dem_scene.md): strict YAML reading into engine objects, one file per block.
# Depends on the engine and core only (no PETSc, no HDF5).
add_library(clumpflow_dem_scene
  src/located_at.cpp
  src/read_materials.cpp
  src/read_templates.cpp
  src/axis_readers.cpp
  src/wall_readers.cpp
  src/read_walls.cpp
  src/read_contact.cpp
  src/read_region.cpp
  src/read_insertions.cpp
  src/read_run_control.cpp
  src/read_scene.cpp
  src/build_engine.cpp
)
add_library(clumpflow::dem_scene ALIAS clumpflow_dem_scene)
target_include_directories(clumpflow_dem_scene PUBLIC include)
target_link_libraries(clumpflow_dem_scene PUBLIC clumpflow::dem_engine clumpflow::core nlohmann_json::nlohmann_json
  PRIVATE clumpflow::options fmt::fmt)
