# SPDX-License-Identifier: BSD-3-Clause
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(shapes)
add_subdirectory(drag)
add_subdirectory(dem)
add_subdirectory(dem_scene)
add_subdirectory(dem_run)
# The PETSc solvers are left out of the sanitizer build (OpenMPI's own allocations trip LeakSanitizer).
if(NOT CLUMPFLOW_UNIT_TESTS_ONLY)
  add_subdirectory(flow)
  add_subdirectory(ibm)
  add_subdirectory(unresolved)
endif()
# The studies' extrapolation helpers (Python, no build needed).
add_test(NAME studies_extrapolation COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/studies/test_extrapolation.py)
set_tests_properties(studies_extrapolation PROPERTIES LABELS unit TIMEOUT 60)
# The studies' provenance rule (a report refuses mixed program versions or changed scenes).
add_test(NAME studies_provenance COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/studies/test_provenance.py)
set_tests_properties(studies_provenance PROPERTIES LABELS unit TIMEOUT 60)
