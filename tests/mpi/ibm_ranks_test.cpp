// Run under mpiexec -n 2: the pressure Poisson solution on two ranks equals the one-rank solution to
// solver tolerance (the discretisation does not depend on the decomposition).
#include <gtest/gtest.h>
#include <petscsys.h>

#include <cmath>

#include "../unit/ibm/poisson_test_problems.hpp"

using namespace clumpflow;

TEST(IbmRanks, PoissonSolutionIndependentOfRankCount) {
  PetscMPIInt size = 0, rank = 0;
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  ASSERT_GE(size, 2) << "run this executable with mpiexec -n 2";
  PetscOptionsSetValue(nullptr, "-ibm_pressure_ksp_rtol", "1e-12");  // compare to well below the discretisation error
  const auto axis = test::unit_axis(1.0 / 20, 0.3, 0.7, 1.1);
  const auto parallel = test::solve_manufactured(PETSC_COMM_WORLD, {axis, axis, axis}, ibm::PressureBoundaries{}, test::cosine_solution);
  double serial_error = 0.0;
  if (rank == 0) {
    serial_error = test::solve_manufactured(PETSC_COMM_SELF, {axis, axis, axis}, ibm::PressureBoundaries{}, test::cosine_solution).max_error;
  }
  MPI_Bcast(&serial_error, 1, MPI_DOUBLE, 0, PETSC_COMM_WORLD);
  if (rank == 0) std::printf("max error: %d ranks %.12e, 1 rank %.12e\n", size, parallel.max_error, serial_error);
  EXPECT_NEAR(parallel.max_error, serial_error, 1e-8 * serial_error);
}
