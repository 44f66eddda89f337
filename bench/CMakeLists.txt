# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks print figures; they are never tests. Run: build/bench/geometry_benchmark, build/bench/drag_benchmark.
add_executable(geometry_benchmark geometry_benchmark.cpp benchmark_clumps.cpp)
target_link_libraries(geometry_benchmark PRIVATE clumpflow::options clumpflow::geometry benchmark::benchmark)

add_executable(drag_benchmark drag_benchmark.cpp)
target_link_libraries(drag_benchmark PRIVATE clumpflow::options clumpflow::drag benchmark::benchmark)

add_executable(sphere_curve_report sphere_curve_report.cpp)
target_link_libraries(sphere_curve_report PRIVATE clumpflow::options clumpflow::drag fmt::fmt)
target_compile_definitions(sphere_curve_report PRIVATE
  CLUMPFLOW_REFERENCE_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/references")

# DEM settling benchmark (issue 4 speed target; docs/benchmarks.md). Plain program: prints figures.
add_executable(dem_settling_benchmark dem_settling_benchmark.cpp)
target_link_libraries(dem_settling_benchmark PRIVATE clumpflow::options clumpflow::dem_engine fmt::fmt)

# Error against run time for one Hertz contact (docs/dem.md): restitution, contact time, energy vs steps per contact.
add_executable(dem_contact_resolution_benchmark dem_contact_resolution_benchmark.cpp)
target_link_libraries(dem_contact_resolution_benchmark PRIVATE clumpflow::options clumpflow::dem_engine fmt::fmt)

# The cost of re-setting the pressure Poisson face coefficient every time step (docs/flow.md, "Variable coefficient").
add_executable(variable_coefficient_poisson_benchmark variable_coefficient_poisson_benchmark.cpp)
target_link_libraries(variable_coefficient_poisson_benchmark PRIVATE clumpflow::options clumpflow::flow)

# The coupling's drag coefficient per sphere, every law on 1000 tori (docs/unresolved.md, "Drag per sphere").
add_executable(particle_drag_benchmark particle_drag_benchmark.cpp)
target_link_libraries(particle_drag_benchmark PRIVATE clumpflow::options clumpflow::unresolved clumpflow::dem_engine fmt::fmt)
