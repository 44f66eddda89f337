// SPDX-License-Identifier: BSD-3-Clause
// Run under mpiexec -n 2: the variable-coefficient pressure Poisson equation on two ranks. Its face coefficient is
// restricted to the multigrid levels across the rank boundary, and its solution equals the one-rank solution cell by
// cell to solver tolerance (the discretisation and the restriction do not depend on the decomposition).
#include <gtest/gtest.h>
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "../unit/flow/face_coefficient_checks.hpp"
#include "../unit/flow/poisson_test_problems.hpp"
#include "../unit/flow/variable_coefficient_problems.hpp"

using namespace clumpflow;

namespace {

// 26 x 13 x 11 cells, stretched on x (h = 1/30 in [0.3, 0.7]): two ranks split x at cell 13, an odd index, so on the
// coarse levels rank 0's last coarse cell has its second child, and its faces across x, on rank 1.
std::array<flow::StretchedAxis, 3> odd_axes() {
  return {flow::make_stretched_axis({0.0, 1.0, 0.3, 0.7, 1.0 / 30, 1.1}, "test"), test::unit_axis(1.0 / 13), test::unit_axis(1.0 / 11)};
}

void require_two_ranks() {
  PetscMPIInt size = 0;
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  ASSERT_GE(size, 2) << "run this executable with mpiexec -n 2";
}

/// Largest |p_parallel - p_serial| over all cells, relative to the largest |p_serial|, for the manufactured
/// variable-coefficient problem (all Neumann: both solutions less their mean). Rank 0 solves alone, then sends every
/// cell's value to all ranks, which compare their own cells of the parallel solution.
template <class Solution>
double rank_difference(const flow::PressureBoundaries& bc, double& serial_error, double& parallel_error) {
  const auto axes = odd_axes();
  const std::array<PetscInt, 3> n = {PetscInt(axes[0].cell_count()), PetscInt(axes[1].cell_count()), PetscInt(axes[2].cell_count())};
  const auto at = [&](const flow::Index3& c) { return static_cast<std::size_t>(c[0] + n[0] * (c[1] + n[1] * c[2])); };
  std::vector<double> serial(static_cast<std::size_t>(n[0] * n[1] * n[2]), 0.0);
  PetscMPIInt rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  if (rank == 0)
    serial_error =
        test::solve_variable_manufactured<Solution>(PETSC_COMM_SELF, axes, bc, [&](const flow::Index3& c, double p) { serial[at(c)] = p; }).max_error;
  MPI_Bcast(serial.data(), static_cast<int>(serial.size()), MPI_DOUBLE, 0, PETSC_COMM_WORLD);
  MPI_Bcast(&serial_error, 1, MPI_DOUBLE, 0, PETSC_COMM_WORLD);
  double worst = 0.0, largest = 0.0;
  for (const double p : serial) largest = std::max(largest, std::abs(p));
  parallel_error = test::solve_variable_manufactured<Solution>(PETSC_COMM_WORLD, axes, bc, [&](const flow::Index3& c, double p) {
                     worst = std::max(worst, std::abs(p - serial[at(c)]));
                   }).max_error;
  double global = 0.0;
  MPI_Allreduce(&worst, &global, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  return global / largest;
}

}  // namespace

TEST(FlowRanks, FaceCoefficientIsRestrictedExactlyAcrossRanks) {
  require_two_ranks();
  const flow::StaggeredLayout layout(PETSC_COMM_WORLD, odd_axes());
  const auto& owned = layout.owned();
  PetscSynchronizedPrintf(PETSC_COMM_WORLD, "cells owned: from (%d, %d, %d), %d x %d x %d\n", int(owned.begin[0]), int(owned.begin[1]),
                          int(owned.begin[2]), int(owned.count[0]), int(owned.count[1]), int(owned.count[2]));
  PetscSynchronizedFlush(PETSC_COMM_WORLD, PETSC_STDOUT);
  std::size_t levels = 0;
  EXPECT_LT(test::linear_restriction_error(layout, levels), 1e-13);
  EXPECT_GE(levels, 3u);
  // periodic along the split: face 0, rank 0's, is also the high face of rank 1's last cells
  const flow::StaggeredLayout periodic(PETSC_COMM_WORLD, odd_axes(), {true, false, false});
  EXPECT_LT(test::linear_restriction_error(periodic, levels), 1e-13);
}

// Both solves to rtol 1e-12 on the residual. The residual alone bounds each solution's error by cond(A) 1e-12 ~ 2e-9
// (cond ~ 1e3 on grids like this, test ConstantCoefficientDividesTheSolution), but the multigrid-preconditioned CG
// iterate is far closer than that worst case (it removes the smooth error first); 1e-10 is met with a wide margin
// when the two decompositions solve the same discrete equations, which is what is tested. (The preconditioners differ:
// Gauss-Seidel smoothing is per rank.)
TEST(FlowRanks, VariableCoefficientSolutionIndependentOfRankCount) {
  require_two_ranks();
  PetscOptionsSetValue(nullptr, "-flow_pressure_ksp_rtol", "1e-12");
  flow::PressureBoundaries dirichlet;
  for (auto& a : dirichlet.face) a = {flow::PressureBoundary::dirichlet_zero, flow::PressureBoundary::dirichlet_zero};
  double serial_error = 0.0, parallel_error = 0.0;
  const double neumann_difference = rank_difference<test::CosineSolution>(flow::PressureBoundaries{}, serial_error, parallel_error);
  PetscPrintf(PETSC_COMM_WORLD, "all Neumann: max |p_2 - p_1| / max |p_1| = %.2e; max errors 1 rank %.12e, 2 ranks %.12e\n", neumann_difference,
              serial_error, parallel_error);
  EXPECT_LT(neumann_difference, 1e-10);
  const double dirichlet_difference = rank_difference<test::SineSolution>(dirichlet, serial_error, parallel_error);
  PetscPrintf(PETSC_COMM_WORLD, "all Dirichlet: max |p_2 - p_1| / max |p_1| = %.2e; max errors 1 rank %.12e, 2 ranks %.12e\n", dirichlet_difference,
              serial_error, parallel_error);
  EXPECT_LT(dirichlet_difference, 1e-10);
  PetscOptionsClearValue(nullptr, "-flow_pressure_ksp_rtol");
}
