# SPDX-License-Identifier: BSD-3-Clause
# C++ study drivers that `clumpflow study` links: the angle-of-attack sweep (a study on top of the IB solver, not part
# of it; docs/ibm_scene.md, "Sweeps").
add_library(clumpflow_study_drivers
  src/aoa_sweep.cpp
  src/aoa_table.cpp
)
add_library(clumpflow::study_drivers ALIAS clumpflow_study_drivers)
target_include_directories(clumpflow_study_drivers PUBLIC include)
target_link_libraries(clumpflow_study_drivers PUBLIC clumpflow::ibm nlohmann_json::nlohmann_json PRIVATE clumpflow::core_hdf5 HDF5::HDF5 fmt::fmt)
