# Tests that need several MPI ranks (label `mpi`).
clumpflow_add_mpi_gtest(ibm_mpi_tests ibm_two_ranks mpi 2 300
  SOURCES ibm_ranks_test.cpp
  LIBS clumpflow::ibm)
