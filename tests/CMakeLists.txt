# SPDX-License-Identifier: BSD-3-Clause
include(GoogleTest)

# clumpflow_add_gtest(NAME LABEL [PETSC_MAIN] SOURCES... LIBS... [PROPERTIES...]): one GoogleTest executable whose
# tests carry LABEL, with tests/support on its include path. PETSC_MAIN: the test main initialises PETSc (and MPI)
# around the tests. PROPERTIES: more ctest properties (name value pairs, e.g. TIMEOUT 300 PROCESSORS 2) for
# every test of the executable.
function(clumpflow_add_gtest name label)
  cmake_parse_arguments(ARG "PETSC_MAIN" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  if(ARG_PETSC_MAIN)
    add_executable(${name} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/tests/petsc_test_main.cpp)
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest PkgConfig::PETSc MPI::MPI_CXX clumpflow::options)
  else()
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main clumpflow::options)
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    CLUMPFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CLUMPFLOW_REFERENCE_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/references")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ${ARG_PROPERTIES} DISCOVERY_TIMEOUT 60)
endfunction()

# clumpflow_add_mpi_gtest(NAME TEST_NAME LABEL RANKS TIMEOUT SOURCES... LIBS...): a PETSc GoogleTest executable
# registered as one ctest test run under mpiexec -n RANKS.
function(clumpflow_add_mpi_gtest name test_name label ranks timeout)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  find_program(CLUMPFLOW_MPIEXEC NAMES mpiexec mpirun REQUIRED)
  add_executable(${name} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/tests/petsc_test_main.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest PkgConfig::PETSc MPI::MPI_CXX clumpflow::options)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE CLUMPFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${test_name} COMMAND ${CLUMPFLOW_MPIEXEC} -n ${ranks} --oversubscribe $<TARGET_FILE:${name}>)
  set_tests_properties(${test_name} PROPERTIES LABELS ${label} TIMEOUT ${timeout}
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endfunction()

add_subdirectory(unit)
if(NOT CLUMPFLOW_UNIT_TESTS_ONLY)
  add_subdirectory(integration)
  add_subdirectory(validation)
  add_subdirectory(mpi)
endif()

# The test scripts' own tools (label integration): scripts/configure_build resets a folder configured with other
# options. Configures two scratch folders, builds nothing (about 20 s).
if(NOT CLUMPFLOW_UNIT_TESTS_ONLY)
  add_test(NAME scripts_configure_build_resets_options
    COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/configure_build_test.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(scripts_configure_build_resets_options PROPERTIES LABELS integration TIMEOUT 300)
endif()
# Nothing tracked refers outside the checkout, and every source file has its SPDX licence line (label unit, < 1 s).
add_test(NAME repository_stands_alone_and_is_licensed COMMAND ${PROJECT_SOURCE_DIR}/tests/scripts/repository_checks.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(repository_stands_alone_and_is_licensed PROPERTIES LABELS unit TIMEOUT 60)
