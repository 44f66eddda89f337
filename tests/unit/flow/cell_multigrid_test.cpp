// SPDX-License-Identifier: BSD-3-Clause
// The pressure multigrid hierarchy: its numbering agrees with the cell DM's, its interpolation reproduces linear
// fields on every level, and the Poisson solve it preconditions gives the GAMG-preconditioned solution with an
// iteration count that stays flat under refinement on stretched grids.
#include "clumpflow/flow/cell_multigrid.hpp"

#include <gtest/gtest.h>

#include "cell_multigrid_checks.hpp"
#include "poisson_test_problems.hpp"

using namespace clumpflow;

namespace {
// 21 x 13 x 11 cells, stretched on x: odd counts on every axis, so the last coarse cell of each keeps one child
std::array<flow::StretchedAxis, 3> odd_axes() {
  return {flow::make_stretched_axis({0.0, 1.0, 0.3, 0.7, 1.0 / 30, 1.1}, "test"), test::unit_axis(1.0 / 13), test::unit_axis(1.0 / 11)};
}
}  // namespace

TEST(CellMultigrid, CoarsensEveryAxisUntilTheCoarsestLevelIsSmall) {
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, odd_axes());
  const flow::CellMultigrid hierarchy(layout, flow::PressureBoundaries{}, 50);
  ASSERT_GE(hierarchy.levels(), 3u);
  for (std::size_t l = 1; l < hierarchy.levels(); ++l)
    for (int d = 0; d < 3; ++d) {
      const PetscInt fine = hierarchy.level(l - 1).cells(d), coarse = hierarchy.level(l).cells(d);
      EXPECT_EQ(coarse, fine >= 4 ? (fine + 1) / 2 : fine) << "level " << l << " axis " << d;
    }
  EXPECT_LE(hierarchy.level(hierarchy.levels() - 1).total_cells(), 50);
  EXPECT_GT(hierarchy.level(hierarchy.levels() - 2).total_cells(), 50);
}

TEST(CellMultigrid, NumbersTheFineCellsAsTheCellDmDoes) {
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, odd_axes());
  const flow::CellMultigrid hierarchy(layout, flow::PressureBoundaries{});
  EXPECT_EQ(test::numbering_mismatches(layout, hierarchy), 0);
}

TEST(CellMultigrid, InterpolationReproducesLinearFieldsOnEveryLevel) {
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, odd_axes());
  const flow::CellMultigrid hierarchy(layout, flow::PressureBoundaries{}, 50);
  for (std::size_t l = 0; l + 1 < hierarchy.levels(); ++l) {
    PetscInt compared = 0;
    EXPECT_LT(test::linear_interpolation_error(PETSC_COMM_SELF, hierarchy, l, compared), 1e-12) << "level " << l;
    EXPECT_GT(compared, 0) << "level " << l;
  }
}

namespace {
// The manufactured Dirichlet problem on a grid stretched by 1.1 outside [0.3, 0.7]^3, with either preconditioner.
test::PoissonError stretched_dirichlet(int cells_per_unit, const char* multigrid) {
  PetscOptionsSetValue(nullptr, "-flow_pressure_multigrid", multigrid);
  const auto axis = test::unit_axis(1.0 / cells_per_unit, 0.3, 0.7, 1.1);
  flow::PressureBoundaries dirichlet;
  for (auto& a : dirichlet.face) a = {flow::PressureBoundary::dirichlet_zero, flow::PressureBoundary::dirichlet_zero};
  const auto result = test::solve_manufactured(PETSC_COMM_SELF, {axis, axis, axis}, dirichlet, test::sine_solution);
  PetscOptionsClearValue(nullptr, "-flow_pressure_multigrid");
  return result;
}
}  // namespace

// Both preconditioners solve the same discrete equations to rtol 1e-8, so their errors against the exact solution
// agree to far below the discretisation error (7e-3 .. 3e-4 on these grids).
TEST(CellMultigrid, GivesTheSameSolutionAsAlgebraicMultigrid) {
  const auto geometric = stretched_dirichlet(20, "geometric"), algebraic = stretched_dirichlet(20, "algebraic");
  EXPECT_NEAR(geometric.max_error, algebraic.max_error, 1e-6 * algebraic.max_error + 1e-9);
}

// A multigrid preconditioner's iteration count does not grow with the grid (a one-level one would need ~2x more per
// halving of h); allow 50 % + 2 from h = 1/10 to 1/40 on the stretched grid.
TEST(CellMultigrid, IterationsStayFlatOnStretchedGrids) {
  const auto few = stretched_dirichlet(10, "geometric"), many = stretched_dirichlet(40, "geometric");
  std::printf("geometric multigrid + CG iterations to rtol 1e-8 on the stretched grid: h = 1/10 %d, 1/40 %d\n", int(few.iterations),
              int(many.iterations));
  EXPECT_LE(many.iterations, 1.5 * few.iterations + 2);
}

// The same for the alternative kept under -flow_pressure_multigrid algebraic (GAMG): flat as well.
TEST(CellMultigrid, AlgebraicIterationsStayFlatOnStretchedGridsToo) {
  const auto few = stretched_dirichlet(10, "algebraic"), many = stretched_dirichlet(40, "algebraic");
  std::printf("algebraic multigrid (GAMG) + CG iterations to rtol 1e-8 on the stretched grid: h = 1/10 %d, 1/40 %d\n", int(few.iterations),
              int(many.iterations));
  EXPECT_LE(many.iterations, 1.5 * few.iterations + 2);
}
