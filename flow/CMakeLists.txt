# SPDX-License-Identifier: BSD-3-Clause
# The PETSc fluid core both solvers stand on (docs/flow.md): staggered grid on stretched axes, MAC operators,
# pressure Poisson with its multigrid, projection, boundaries, the fractional step with its momentum-source seam,
# time-step control, run guards and field output. It names no IB or coupling part.
add_library(clumpflow_flow
  src/stretched_grid.cpp
  src/staggered_layout.cpp
  src/pressure_boundaries.cpp
  src/cell_coarsening.cpp
  src/cell_multigrid.cpp
  src/level_faces.cpp
  src/face_coefficient_levels.cpp
  src/pressure_poisson.cpp
  src/mac_operators.cpp
  src/projection.cpp
  src/flow_boundaries.cpp
  src/momentum_operators.cpp
  src/fractional_step.cpp
  src/time_step.cpp
  src/run_guards.cpp
  src/field_output.cpp
)
add_library(clumpflow::flow ALIAS clumpflow_flow)
target_include_directories(clumpflow_flow PUBLIC include)
target_link_libraries(clumpflow_flow PUBLIC clumpflow::core clumpflow::core_petsc PkgConfig::PETSc MPI::MPI_CXX PRIVATE HDF5::HDF5 fmt::fmt)
