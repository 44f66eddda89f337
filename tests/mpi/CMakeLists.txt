# SPDX-License-Identifier: BSD-3-Clause
# Tests that need several MPI ranks (label `mpi`).
clumpflow_add_mpi_gtest(ibm_mpi_tests ibm_two_ranks mpi 2 300
  SOURCES ibm_ranks_test.cpp
  LIBS clumpflow::ibm)

# The fluid core on two ranks: the variable-coefficient Poisson equation and its multigrid, the general boundaries.
clumpflow_add_mpi_gtest(flow_mpi_tests flow_two_ranks mpi 2 300
  SOURCES flow_ranks_test.cpp flow_boundaries_ranks_test.cpp
  LIBS clumpflow::flow)

# `clumpflow ibm` on 1 and 2 ranks gives the same forces (a clump at 30 degrees, coarse grid, 18 steps).
add_test(NAME ibm_command_ranks_agree
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ibm_ranks_agree.py $<TARGET_FILE:clumpflow> ${CLUMPFLOW_MPIEXEC}
          ${CMAKE_CURRENT_BINARY_DIR}/ibm_ranks_agree)
set_tests_properties(ibm_command_ranks_agree PROPERTIES LABELS mpi TIMEOUT 600
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# The unresolved solver on two ranks against one: the fluid fraction, the coupled step.
clumpflow_add_mpi_gtest(unresolved_mpi_tests unresolved_two_ranks mpi 2 300
  SOURCES fluid_fraction_ranks_test.cpp coupled_ranks_test.cpp
  LIBS clumpflow::unresolved)

# `clumpflow unresolved` on 1 and 2 ranks gives the same settling trajectory (the test starts mpiexec itself).
clumpflow_add_gtest(unresolved_ranks_cli_tests mpi
  SOURCES unresolved_ranks_test.cpp
  LIBS clumpflow::dem_run clumpflow::core_hdf5
  PROPERTIES TIMEOUT 600)
find_program(CLUMPFLOW_MPIEXEC NAMES mpiexec mpirun REQUIRED)
target_compile_definitions(unresolved_ranks_cli_tests PRIVATE CLUMPFLOW_BINARY="$<TARGET_FILE:clumpflow>" CLUMPFLOW_MPIEXEC="${CLUMPFLOW_MPIEXEC}")
add_dependencies(unresolved_ranks_cli_tests clumpflow)
