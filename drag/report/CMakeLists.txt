# SPDX-License-Identifier: BSD-3-Clause
# Drag of a whole clump from its geometry: the geometry descriptors fed into every drag model.
# (drag/ itself takes plain numbers; this target joins it to dem::geometry, as the plan in docs/architecture.md allows.)
add_library(clumpflow_drag_report
  src/clump_description.cpp
  src/drag_report.cpp
  src/drag_sweep.cpp
  src/terminal_velocity.cpp
)
add_library(clumpflow::drag_report ALIAS clumpflow_drag_report)
target_include_directories(clumpflow_drag_report PUBLIC include)
target_link_libraries(clumpflow_drag_report PUBLIC clumpflow::geometry clumpflow::drag PRIVATE clumpflow::options)
