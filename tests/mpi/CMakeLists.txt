# Tests that need several MPI ranks (label `mpi`): GoogleTest executables run under mpiexec -n 2.
find_program(CLUMPFLOW_MPIEXEC NAMES mpiexec mpirun REQUIRED)
add_executable(ibm_mpi_tests ibm_ranks_test.cpp ${PROJECT_SOURCE_DIR}/tests/petsc_test_main.cpp)
target_link_libraries(ibm_mpi_tests PRIVATE clumpflow::ibm GTest::gtest PkgConfig::PETSc MPI::MPI_CXX clumpflow::options)
add_test(NAME ibm_pressure_poisson_two_ranks COMMAND ${CLUMPFLOW_MPIEXEC} -n 2 --oversubscribe $<TARGET_FILE:ibm_mpi_tests>)
set_tests_properties(ibm_pressure_poisson_two_ranks PROPERTIES LABELS mpi TIMEOUT 300
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
