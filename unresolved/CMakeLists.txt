# SPDX-License-Identifier: BSD-3-Clause
# The unresolved CFD-DEM solver on the fluid core (docs/unresolved.md). First parts: the fluid fraction of the cells,
# the volume each clump sphere displaces and the drag coefficient of every sphere of a DEM engine's clumps.
add_library(clumpflow_unresolved
  src/fluid_fraction.cpp
  src/displaced_volume.cpp
  src/shape_factor_table.cpp
  src/particle_drag.cpp
  src/particle_drag_laws.cpp
)
add_library(clumpflow::unresolved ALIAS clumpflow_unresolved)
target_include_directories(clumpflow_unresolved PUBLIC include)
target_link_libraries(clumpflow_unresolved PUBLIC clumpflow::flow clumpflow::geometry clumpflow::drag clumpflow::dem_engine Eigen3::Eigen
  PRIVATE fmt::fmt)
