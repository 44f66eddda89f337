# SPDX-License-Identifier: BSD-3-Clause
# PETSc for the whole suite: error codes turned into exceptions (bad option values into InputError) and the PETSc
# session of one command. A separate target so core itself stays free of PETSc.
add_library(clumpflow_core_petsc src/petsc_check.cpp)
add_library(clumpflow::core_petsc ALIAS clumpflow_core_petsc)
target_include_directories(clumpflow_core_petsc PUBLIC include)
target_link_libraries(clumpflow_core_petsc PUBLIC clumpflow::core PkgConfig::PETSc MPI::MPI_CXX)
