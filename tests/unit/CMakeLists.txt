add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(shapes)
add_subdirectory(drag)
add_subdirectory(dem)
# The PETSc solvers are left out of the sanitizer build (OpenMPI's own allocations trip LeakSanitizer).
if(NOT CLUMPFLOW_UNIT_TESTS_ONLY)
  add_subdirectory(ibm)
endif()
