// SPDX-License-Identifier: BSD-3-Clause
// Pressure Poisson on the MAC grid: second-order convergence to manufactured solutions and multigrid
// iteration counts that stay flat under refinement.
#include "clumpflow/flow/pressure_poisson.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "poisson_test_problems.hpp"

using namespace clumpflow;
using clumpflow::test::solve_manufactured;
using clumpflow::test::unit_axis;

using clumpflow::test::all_dirichlet;
using clumpflow::test::order;

namespace {
void print_orders(const char* name, const std::vector<double>& errors) {
  std::printf("%s: max errors %.3e %.3e %.3e, observed orders %.2f %.2f\n", name, errors[0], errors[1], errors[2], order(errors[0], errors[1]),
              order(errors[1], errors[2]));
}
}  // namespace

// The MAC Laplacian is second order on a uniform grid: the error must fall by ~4 per halving of h.
// 1.8 allows the pre-asymptotic range of an 8^3 -> 32^3 sequence.
TEST(PressurePoisson, SecondOrderOnUniformGridNeumann) {
  std::vector<double> errors;
  for (const int n : {8, 16, 32}) {
    const auto axis = unit_axis(1.0 / n);
    errors.push_back(solve_manufactured(PETSC_COMM_SELF, {axis, axis, axis}, flow::PressureBoundaries{}, test::cosine_solution).max_error);
  }
  print_orders("uniform Neumann", errors);
  EXPECT_GT(order(errors[0], errors[1]), 1.8);
  EXPECT_GT(order(errors[1], errors[2]), 1.8);
}

TEST(PressurePoisson, SecondOrderOnUniformGridDirichlet) {
  std::vector<double> errors;
  for (const int n : {8, 16, 32}) {
    const auto axis = unit_axis(1.0 / n);
    errors.push_back(solve_manufactured(PETSC_COMM_SELF, {axis, axis, axis}, all_dirichlet(), test::sine_solution).max_error);
  }
  print_orders("uniform Dirichlet", errors);
  EXPECT_GT(order(errors[0], errors[1]), 1.8);
  EXPECT_GT(order(errors[1], errors[2]), 1.8);
}

// Cell-centred finite volumes on a smoothly stretched grid are supraconvergent: second-order in the
// solution although the local truncation error is first order where the spacing changes
// (Manteuffel & White, Math. Comp. 47, 1986). Stretching ratio 1.1 outside the box [0.3, 0.7].
TEST(PressurePoisson, SecondOrderOnStretchedGrid) {
  std::vector<double> errors;
  for (const int n : {10, 20, 40}) {
    const auto axis = unit_axis(1.0 / n, 0.3, 0.7, 1.1);
    errors.push_back(solve_manufactured(PETSC_COMM_SELF, {axis, axis, axis}, all_dirichlet(), test::sine_solution).max_error);
  }
  print_orders("stretched Dirichlet", errors);
  EXPECT_GT(order(errors[0], errors[1]), 1.7);
  EXPECT_GT(order(errors[1], errors[2]), 1.7);
}

// Multigrid: the iteration count to a fixed relative tolerance must not grow with the grid
// (a single-level preconditioner would need ~4x more at 4x the resolution). Allow 50 % + 2.
TEST(PressurePoisson, MultigridIterationsStayFlat) {
  const auto coarse = unit_axis(1.0 / 16), fine = unit_axis(1.0 / 64);
  const auto few = solve_manufactured(PETSC_COMM_SELF, {coarse, coarse, coarse}, flow::PressureBoundaries{}, test::cosine_solution);
  const auto many = solve_manufactured(PETSC_COMM_SELF, {fine, fine, fine}, flow::PressureBoundaries{}, test::cosine_solution);
  std::printf("default multigrid (geometric) + CG iterations to rtol 1e-8: 16^3 %d, 64^3 %d\n", int(few.iterations), int(many.iterations));
  EXPECT_LE(many.iterations, 1.5 * few.iterations + 2);
}
