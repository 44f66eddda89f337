// SPDX-License-Identifier: BSD-3-Clause
// Run under mpiexec -n 2: the pressure Poisson solution on two ranks equals the one-rank solution to
// solver tolerance (the discretisation does not depend on the decomposition).
#include <gtest/gtest.h>
#include <petscsys.h>

#include <cmath>

#include "../unit/flow/cell_multigrid_checks.hpp"
#include "../unit/flow/poisson_test_problems.hpp"
#include "clumpflow/flow/projection.hpp"
#include "../unit/ibm/marker_test_support.hpp"

using namespace clumpflow;

TEST(IbmRanks, PoissonSolutionIndependentOfRankCount) {
  PetscMPIInt size = 0, rank = 0;
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  ASSERT_GE(size, 2) << "run this executable with mpiexec -n 2";
  PetscOptionsSetValue(nullptr, "-flow_pressure_ksp_rtol", "1e-12");  // compare to well below the discretisation error
  const auto axis = test::unit_axis(1.0 / 20, 0.3, 0.7, 1.1);
  const auto parallel = test::solve_manufactured(PETSC_COMM_WORLD, {axis, axis, axis}, flow::PressureBoundaries{}, test::cosine_solution);
  double serial_error = 0.0;
  if (rank == 0) {
    serial_error = test::solve_manufactured(PETSC_COMM_SELF, {axis, axis, axis}, flow::PressureBoundaries{}, test::cosine_solution).max_error;
  }
  MPI_Bcast(&serial_error, 1, MPI_DOUBLE, 0, PETSC_COMM_WORLD);
  if (rank == 0) std::printf("max error: %d ranks %.12e, 1 rank %.12e\n", size, parallel.max_error, serial_error);
  EXPECT_NEAR(parallel.max_error, serial_error, 1e-8 * serial_error);
}

// The projection across a rank boundary: ghost faces and cells must be exchanged for D and G.
// The pressure multigrid's coarse levels are split among the ranks by the owners of their first children: odd cell
// counts (21 x 13 x 11) put the rank boundary at an odd fine index on some axis, so a rank's first cells have their
// parent on the other rank. The numbering must still match the cell DM's and P reproduce linear fields.
TEST(IbmRanks, CellMultigridNumbersAndInterpolatesAcrossRanks) {
  const std::array<flow::StretchedAxis, 3> axes = {flow::make_stretched_axis({0.0, 1.0, 0.3, 0.7, 1.0 / 30, 1.1}, "test"), test::unit_axis(1.0 / 13),
                                                  test::unit_axis(1.0 / 11)};
  const flow::StaggeredLayout layout(PETSC_COMM_WORLD, axes);
  const flow::CellMultigrid hierarchy(layout, flow::PressureBoundaries{}, 50);
  EXPECT_EQ(test::numbering_mismatches(layout, hierarchy), 0);
  for (std::size_t l = 0; l + 1 < hierarchy.levels(); ++l) {
    PetscInt compared = 0;
    EXPECT_LT(test::linear_interpolation_error(PETSC_COMM_WORLD, hierarchy, l, compared), 1e-12) << "level " << l;
    EXPECT_GT(compared, 0);
  }
}

TEST(IbmRanks, ProjectionIsDivergenceFreeAcrossRanks) {
  const auto axis = test::unit_axis(1.0 / 16, 0.25, 0.75, 1.1);
  const flow::StaggeredLayout layout(PETSC_COMM_WORLD, {axis, axis, axis});
  flow::Projection projection(layout);
  Vec u = nullptr, phi = nullptr, div = nullptr;
  DMCreateGlobalVector(layout.face_dm(), &u);
  DMCreateGlobalVector(layout.cell_dm(), &phi);
  DMCreateGlobalVector(layout.cell_dm(), &div);
  PetscRandom random = nullptr;
  PetscRandomCreate(PETSC_COMM_WORLD, &random);
  VecSetRandom(u, random);
  {  // zero normal velocity on the domain boundary keeps the Neumann problem compatible
    const flow::StagArrayWrite a(layout.face_dm(), u);
    const auto& o = layout.owned();
    for (int d = 0; d < 3; ++d)
      for (PetscInt k = o.begin[2]; k < o.begin[2] + o.count[2] + (d == 2 ? o.extra[2] : 0); ++k)
        for (PetscInt j = o.begin[1]; j < o.begin[1] + o.count[1] + (d == 1 ? o.extra[1] : 0); ++j)
          for (PetscInt i = o.begin[0]; i < o.begin[0] + o.count[0] + (d == 0 ? o.extra[0] : 0); ++i) {
            const PetscInt along = d == 0 ? i : d == 1 ? j : k;
            if (along == 0 || along == layout.cells(d)) a.get()[k][j][i][layout.face_slot(d)] = 0.0;
          }
  }
  projection.operators().divergence(u, div);
  PetscReal before = 0.0, after = 0.0;
  VecNorm(div, NORM_2, &before);
  projection.project(u, phi);
  projection.operators().divergence(u, div);
  VecNorm(div, NORM_2, &after);
  // rtol 1e-12 (set above) on the volume-weighted residual; cell widths grow to at most 1.1^4 h here,
  // so volumes differ by < 3.2x and 1e-10 leaves a margin of 30
  EXPECT_LT(after, 1e-10 * before);
  PetscRandomDestroy(&random);
  for (Vec* v : {&u, &phi, &div}) VecDestroy(v);
}

// Markers near the rank boundary spread into ghost faces: the totals must not depend on the decomposition.
TEST(IbmRanks, MarkerSpreadingConservesForceAcrossRanks) {
  const flow::StaggeredLayout layout(PETSC_COMM_WORLD, test::body_box());
  const ibm::MarkerTransfer transfer(layout, test::sphere_markers(layout));
  std::size_t local = transfer.local_markers().size(), total_markers = 0;
  MPI_Allreduce(&local, &total_markers, 1, MPI_UNSIGNED_LONG, MPI_SUM, PETSC_COMM_WORLD);
  EXPECT_EQ(total_markers, test::sphere_markers(layout).size());  // every marker handled exactly once
  const auto [total, adjoint] = test::spread_checks(layout, transfer, PETSC_COMM_WORLD);
  EXPECT_NEAR(total.grid, total.markers, 1e-12 * std::abs(total.markers));
  EXPECT_NEAR(adjoint.grid, adjoint.markers, 1e-12 * std::abs(adjoint.markers));
}
