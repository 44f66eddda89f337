# Validation against literature data (label `validation`, run by scripts/validate, not by scripts/test).
clumpflow_add_gtest(drag_validation_tests validation
  SOURCES sphere_drag_curve_validation.cpp
  LIBS clumpflow::drag)

# The resolved sphere drag runs on two MPI ranks (tens of minutes on this machine kind).
clumpflow_add_mpi_gtest(ibm_validation_tests ibm_sphere_drag_re20 validation 2 5400
  SOURCES sphere_ib_drag_validation.cpp
  LIBS clumpflow::ibm)

# DEM poured bed: interior packing fraction of a poured frictional bed (1–2.5 min in Release).
clumpflow_add_gtest(dem_validation_tests validation
  SOURCES dem_poured_bed_validation.cpp
  LIBS clumpflow::dem_engine)
