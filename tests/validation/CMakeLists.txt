# Validation against literature data (label `validation`, run by scripts/validate, not by scripts/test).
clumpflow_add_gtest(drag_validation_tests validation
  SOURCES sphere_drag_curve_validation.cpp
  LIBS clumpflow::drag)

# The resolved sphere drag runs on two MPI ranks (tens of minutes on this machine kind).
find_program(CLUMPFLOW_MPIEXEC NAMES mpiexec mpirun REQUIRED)
add_executable(ibm_validation_tests sphere_ib_drag_validation.cpp ${PROJECT_SOURCE_DIR}/tests/petsc_test_main.cpp)
target_link_libraries(ibm_validation_tests PRIVATE clumpflow::ibm GTest::gtest PkgConfig::PETSc MPI::MPI_CXX clumpflow::options)
add_test(NAME ibm_sphere_drag_re20 COMMAND ${CLUMPFLOW_MPIEXEC} -n 2 --oversubscribe $<TARGET_FILE:ibm_validation_tests>)
set_tests_properties(ibm_sphere_drag_re20 PROPERTIES LABELS validation TIMEOUT 5400
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
