# Unit tests of the DEM engine (docs/dem.md). Expected values are closed forms or independent integrations
# written in the tests; every tolerance says why it is what it is.
clumpflow_add_gtest(dem_unit_tests unit
  SOURCES normal_impact_test.cpp rotation_test.cpp
  LIBS clumpflow::dem_engine)
