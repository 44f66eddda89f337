# Validation against literature data (label `validation`, run by scripts/validate, not by scripts/test).
clumpflow_add_gtest(drag_validation_tests validation
  SOURCES sphere_drag_curve_validation.cpp
  LIBS clumpflow::drag)

clumpflow_add_gtest(ibm_validation_tests validation PETSC_MAIN
  SOURCES sphere_ib_drag_validation.cpp
  LIBS clumpflow::ibm)
