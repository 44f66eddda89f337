# Validation against literature data (label `validation`, run by scripts/validate, not by scripts/test).
clumpflow_add_gtest(drag_validation_tests validation
  SOURCES sphere_drag_curve_validation.cpp
  LIBS clumpflow::drag)

# The resolved sphere drag runs on two MPI ranks (tens of minutes on this machine kind).
clumpflow_add_mpi_gtest(ibm_validation_tests ibm_sphere_drag_re20 validation 2 5400
  SOURCES sphere_ib_drag_validation.cpp
  LIBS clumpflow::ibm)
