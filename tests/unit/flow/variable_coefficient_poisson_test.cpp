// SPDX-License-Identifier: BSD-3-Clause
// The variable-coefficient pressure Poisson equation div(ε grad p) = f: second-order convergence to manufactured
// solutions on uniform and stretched grids, multigrid iteration counts bounded under refinement, a constant ε = c
// dividing the solution by c, the refusal of a bad ε, a changed ε giving what a fresh solver gives, and the
// restriction of ε to the multigrid levels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "face_coefficient_checks.hpp"
#include "poisson_test_problems.hpp"
#include "variable_coefficient_problems.hpp"

using namespace clumpflow;
using test::VariableCoefficientResult;

using clumpflow::test::all_dirichlet;
using clumpflow::test::order;

namespace {



constexpr std::array<int, 3> kCells = {16, 32, 64};

// All Neumann, p = cosine solution, uniform 16^3, 32^3, 64^3 (computed once, shared by the tests below).
const std::vector<VariableCoefficientResult>& uniform_neumann_runs() {
  static const std::vector<VariableCoefficientResult> runs = [] {
    std::vector<VariableCoefficientResult> r;
    for (const int n : kCells) {
      const auto axis = test::unit_axis(1.0 / n);
      r.push_back(test::solve_variable_manufactured<test::CosineSolution>(PETSC_COMM_SELF, {axis, axis, axis}, flow::PressureBoundaries{}));
    }
    return r;
  }();
  return runs;
}

// All Dirichlet, p = sine solution, h = 1/16, 1/32, 1/64 in [0.3, 0.7]^3 and geometric stretching outside with ratio
// 1.1, 1.1^(1/2), 1.1^(1/4): each grid the refinement of the one before (the ratio's root halves every cell of the
// stretched part too), as the Taylor-Green tests refine theirs.
const std::vector<VariableCoefficientResult>& stretched_dirichlet_runs() {
  static const std::vector<VariableCoefficientResult> runs = [] {
    std::vector<VariableCoefficientResult> r;
    for (std::size_t m = 0; m < kCells.size(); ++m) {
      const auto axis = test::unit_axis(1.0 / kCells[m], 0.3, 0.7, std::pow(1.1, 1.0 / static_cast<double>(1 << m)));
      r.push_back(test::solve_variable_manufactured<test::SineSolution>(PETSC_COMM_SELF, {axis, axis, axis}, all_dirichlet()));
    }
    return r;
  }();
  return runs;
}

void print_runs(const char* name, const std::vector<VariableCoefficientResult>& runs) {
  std::printf("%s, %d, %d, %d cells: max errors %.3e %.3e %.3e, observed orders %.2f %.2f; CG iterations %d %d %d\n", name, int(runs[0].cells),
              int(runs[1].cells), int(runs[2].cells), runs[0].max_error, runs[1].max_error, runs[2].max_error, order(runs[0].max_error, runs[1].max_error),
              order(runs[1].max_error, runs[2].max_error), int(runs[0].iterations), int(runs[1].iterations), int(runs[2].iterations));
}

}  // namespace

// The MAC operator D ε G with ε at the face centres is second order: its error falls by ~4 per halving of h. 1.8
// allows the pre-asymptotic range of a 16^3 -> 64^3 sequence (the constant-coefficient tests use the same bound).
// The all-Neumann problem is compatible only to the midpoint rule's O(h^2) (the integral of f = div(ε grad p) is the
// flux through the walls, zero): |sum V f| / sum V |f| must fall at second order too (the solver removes that
// constant part of the right-hand side).
TEST(VariableCoefficientPoisson, SecondOrderOnUniformGridsAllNeumann) {
  const auto& runs = uniform_neumann_runs();
  print_runs("variable coefficient, uniform, all Neumann", runs);
  std::printf("compatibility |sum V f| / sum V |f|: %.2e %.2e %.2e\n", runs[0].compatibility, runs[1].compatibility, runs[2].compatibility);
  for (const auto& run : runs) EXPECT_GT(run.reason, 0);
  EXPECT_GE(order(runs[0].max_error, runs[1].max_error), 1.8);
  EXPECT_GE(order(runs[1].max_error, runs[2].max_error), 1.8);
  EXPECT_LT(runs[0].compatibility, 1e-4);
  EXPECT_GE(order(runs[0].compatibility, runs[1].compatibility), 1.8);
  EXPECT_GE(order(runs[1].compatibility, runs[2].compatibility), 1.8);
}

// On the smoothly refined stretched grids the cell-centred scheme is supraconvergent (Manteuffel & White 1986):
// second order in the solution though the truncation error is first order where the spacing changes.
TEST(VariableCoefficientPoisson, SecondOrderOnStretchedGridsAllDirichlet) {
  const auto& runs = stretched_dirichlet_runs();
  print_runs("variable coefficient, stretched, all Dirichlet", runs);
  for (const auto& run : runs) EXPECT_GT(run.reason, 0);
  EXPECT_GE(order(runs[0].max_error, runs[1].max_error), 1.8);
  EXPECT_GE(order(runs[1].max_error, runs[2].max_error), 1.8);
}

// Multigrid with coarse operators rediscretised with the restricted ε: the CG iteration count to rtol 1e-8 must not
// grow with the grid. CG with a one-level preconditioner needs ~2x more per halving of h (sqrt of the condition
// number ~ 1/h), 4x from 16^3 to 64^3; 1.5x + 2 leaves room for the pre-asymptotic change of one or two iterations
// and catches that growth.
TEST(VariableCoefficientPoisson, MultigridIterationsStayBoundedUnderRefinement) {
  for (const auto* runs : {&uniform_neumann_runs(), &stretched_dirichlet_runs()}) {
    std::printf("variable-coefficient CG + geometric multigrid iterations to rtol 1e-8 at 16, 32, 64 cells per unit: %d %d %d\n",
                int((*runs)[0].iterations), int((*runs)[1].iterations), int((*runs)[2].iterations));
    EXPECT_LE((*runs)[2].iterations, 1.5 * static_cast<double>((*runs)[0].iterations) + 2);
  }
}

namespace {

// 26 x 13 x 11 cells, stretched on x (h = 1/30 in [0.3, 0.7]), periodic on z: odd counts on y and z and from the
// first coarse level on x, so last coarse cells keep one child; Dirichlet at x high, Neumann elsewhere: no null space.
std::array<flow::StretchedAxis, 3> odd_axes() {
  return {flow::make_stretched_axis({0.0, 1.0, 0.3, 0.7, 1.0 / 30, 1.1}, "test"), test::unit_axis(1.0 / 13), test::unit_axis(1.0 / 11)};
}
constexpr std::array<bool, 3> kOddPeriodic = {false, false, true};
flow::PressureBoundaries dirichlet_at_x_high() {
  flow::PressureBoundaries bc;
  bc.face[0][1] = flow::PressureBoundary::dirichlet_zero;
  return bc;
}

/// f = sin(3x + 1) cos(2 pi y) + z at the cell centres, a right-hand side with no symmetry.
void fill_rhs(const flow::StaggeredLayout& layout, Vec f) {
  const flow::StagArrayWrite a(layout.cell_dm(), f);
  flow::for_each_owned_cell(layout, [&](const flow::Index3& c) {
    const test::Point x = test::cell_centre(layout, c);
    a.get()[c[2]][c[1]][c[0]][layout.cell_slot()] = std::sin(3.0 * x[0] + 1.0) * std::cos(2.0 * std::numbers::pi * x[1]) + x[2];
  });
}

/// |a - b| / |b| in the max norm, or another
double relative_difference(Vec a, Vec b, NormType type = NORM_INFINITY) {
  Vec difference = nullptr;
  VecDuplicate(a, &difference);
  VecWAXPY(difference, -1.0, b, a);
  PetscReal numerator = 0.0, denominator = 0.0;
  VecNorm(difference, type, &numerator);
  VecNorm(b, type, &denominator);
  VecDestroy(&difference);
  return numerator / denominator;
}

}  // namespace

// D (c G) p = f is solved by p / c where D G p = f is solved by p: the solutions at ε = c and without a coefficient must
// agree, c p_c = p, to solver tolerance. Both are solved to rtol 1e-12 on the residual, so each is within
// cond(A) 1e-12 of the exact discrete solution in the 2-norm; cond(A) = 1.7e3 on this grid (CG's Lanczos estimate,
// -flow_pressure_pc_type none -flow_pressure_ksp_monitor_singular_value), so 4e-9 bounds the difference of the two.
// A coarse operator not scaled by c would still converge, but slower: the iteration counts must be equal. ε = 1 on
// every face gives the constant-coefficient fine matrix exactly (the same floating-point operations).
TEST(VariableCoefficientPoisson, ConstantCoefficientDividesTheSolution) {
  PetscOptionsSetValue(nullptr, "-flow_pressure_ksp_rtol", "1e-12");
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, odd_axes(), kOddPeriodic);
  flow::PressurePoisson constant(layout, dirichlet_at_x_high()), scaled(layout, dirichlet_at_x_high()), unit(layout, dirichlet_at_x_high());
  PetscOptionsClearValue(nullptr, "-flow_pressure_ksp_rtol");
  const double c = 0.4;
  Vec epsilon = nullptr, f = nullptr, p = nullptr, p_c = nullptr;
  DMCreateGlobalVector(layout.face_dm(), &epsilon);
  DMCreateGlobalVector(layout.cell_dm(), &f);
  VecDuplicate(f, &p);
  VecDuplicate(f, &p_c);
  fill_rhs(layout, f);
  VecSet(epsilon, 1.0);
  unit.set_face_coefficient(epsilon);
  Mat difference = nullptr;
  MatDuplicate(constant.matrix(), MAT_COPY_VALUES, &difference);
  MatAXPY(difference, -1.0, unit.matrix(), SAME_NONZERO_PATTERN);
  PetscReal matrix_difference = 0.0;
  MatNorm(difference, NORM_FROBENIUS, &matrix_difference);
  MatDestroy(&difference);
  EXPECT_EQ(matrix_difference, 0.0);
  VecSet(epsilon, c);
  scaled.set_face_coefficient(epsilon);
  const auto plain = constant.solve(f, p);
  const auto with_c = scaled.solve(f, p_c);
  VecScale(p_c, c);
  const double relative = relative_difference(p_c, p, NORM_2);
  std::printf("epsilon = %.1f: |c p_c - p| / |p| = %.2e (2-norms); CG iterations %d with epsilon, %d without\n", c, relative, int(with_c.iterations),
              int(plain.iterations));
  EXPECT_GT(plain.reason, 0);
  EXPECT_GT(with_c.reason, 0);
  EXPECT_LT(relative, 4e-9);
  EXPECT_EQ(with_c.iterations, plain.iterations);
  for (Vec* v : {&epsilon, &f, &p, &p_c}) VecDestroy(v);
}

namespace {

/// Sets ε on one owned face of `faces`.
void set_face(const flow::StaggeredLayout& layout, Vec faces, int d, const flow::Index3& face, double value) {
  const flow::StagArrayWrite a(layout.face_dm(), faces);
  a.get()[face[2]][face[1]][face[0]][layout.face_slot(d)] = value;
}

/// The message of the std::invalid_argument that set_face_coefficient throws, or "" when it accepts ε.
std::string refusal(flow::PressurePoisson& poisson, Vec epsilon) {
  try {
    poisson.set_face_coefficient(epsilon);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

}  // namespace

// ε must be finite and > 0 wherever a flux crosses a face: interior faces and Dirichlet boundary faces. A Neumann
// boundary face carries no flux, so its value is not read. A refused ε leaves the operator as it was: the solve
// after the refusal repeats the one before it.
TEST(VariableCoefficientPoisson, RefusesACoefficientThatIsNotPositiveAndFinite) {
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, odd_axes(), kOddPeriodic);
  flow::PressurePoisson poisson(layout, dirichlet_at_x_high());
  Vec epsilon = nullptr, f = nullptr, before = nullptr, after = nullptr;
  DMCreateGlobalVector(layout.face_dm(), &epsilon);
  DMCreateGlobalVector(layout.cell_dm(), &f);
  VecDuplicate(f, &before);
  VecDuplicate(f, &after);
  fill_rhs(layout, f);
  test::fill_face_coefficient(layout, epsilon, test::GaussianCoefficient::value);
  poisson.set_face_coefficient(epsilon);
  poisson.solve(f, before);
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    set_face(layout, epsilon, 1, {3, 4, 2}, bad);
    const std::string message = refusal(poisson, epsilon);
    EXPECT_NE(message.find("the face normal to y at (3, 4, 2)"), std::string::npos) << "epsilon " << bad << ": '" << message << "'";
    set_face(layout, epsilon, 1, {3, 4, 2}, 0.7);
  }
  set_face(layout, epsilon, 2, {5, 6, 0}, 0.0);  // z is periodic: face 0 lies between cells 10 and 0
  EXPECT_NE(refusal(poisson, epsilon).find("normal to z at (5, 6, 0)"), std::string::npos);
  set_face(layout, epsilon, 2, {5, 6, 0}, 0.7);
  set_face(layout, epsilon, 0, {layout.cells(0), 2, 3}, -1.0);  // the Dirichlet face at x high
  EXPECT_NE(refusal(poisson, epsilon).find("normal to x at (" + std::to_string(layout.cells(0)) + ", 2, 3)"), std::string::npos);
  set_face(layout, epsilon, 0, {layout.cells(0), 2, 3}, 0.7);
  test::fill_face_coefficient(layout, epsilon, test::GaussianCoefficient::value);  // as before the refusals
  set_face(layout, epsilon, 0, {0, 2, 3}, 0.0);                                     // Neumann faces: not read
  set_face(layout, epsilon, 1, {4, layout.cells(1), 3}, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(refusal(poisson, epsilon), "");
  poisson.solve(f, after);
  EXPECT_EQ(relative_difference(after, before), 0.0);
  for (Vec* v : {&epsilon, &f, &before, &after}) VecDestroy(v);
}

// set_face_coefficient keeps the KSP and PCMG and re-assembles their matrices: after a second coefficient the solver
// must behave as a solver given only that coefficient (the smoothers' Chebyshev bounds and the coarse solve set up
// anew), so iteration counts are equal and the solutions agree to rounding, where a preconditioner left for the first
// coefficient would change the iterates at the rtol (1e-8) level.
TEST(VariableCoefficientPoisson, ChangingTheCoefficientEqualsAFreshSolver) {
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, odd_axes(), kOddPeriodic);
  flow::PressurePoisson reused(layout, dirichlet_at_x_high()), fresh(layout, dirichlet_at_x_high());
  Vec epsilon = nullptr, f = nullptr, first = nullptr, second = nullptr, reference = nullptr;
  DMCreateGlobalVector(layout.face_dm(), &epsilon);
  DMCreateGlobalVector(layout.cell_dm(), &f);
  for (Vec* v : {&first, &second, &reference}) VecDuplicate(f, v);
  fill_rhs(layout, f);
  test::fill_face_coefficient(layout, epsilon, test::GaussianCoefficient::value);
  reused.set_face_coefficient(epsilon);
  reused.solve(f, first);
  // a product of cosines from 0.4 to 1
  const auto cosines = [](const test::Point& x) {
    return 0.7 + 0.3 * std::cos(2.0 * std::numbers::pi * x[0]) * std::cos(std::numbers::pi * x[1]) * std::cos(2.0 * std::numbers::pi * x[2]);
  };
  test::fill_face_coefficient(layout, epsilon, cosines);
  reused.set_face_coefficient(epsilon);
  fresh.set_face_coefficient(epsilon);
  const auto again = reused.solve(f, second);
  const auto once = fresh.solve(f, reference);
  std::printf("second coefficient: %d CG iterations reusing the solver, %d fresh; |difference| / |p| = %.1e\n", int(again.iterations),
              int(once.iterations), relative_difference(second, reference));
  EXPECT_EQ(again.iterations, once.iterations);
  EXPECT_LT(relative_difference(second, reference), 1e-13);
  EXPECT_GT(relative_difference(first, reference), 1e-2);  // the coefficient did change the solution
  for (Vec* v : {&epsilon, &f, &first, &second, &reference}) VecDestroy(v);
}

// Each coarse face's ε is the area-weighted mean of the fine faces on it: for a linear ε that is the value at the
// coarse face's centre, on every level (to rounding of values ~2).
TEST(FaceCoefficientLevels, RestrictsALinearCoefficientExactlyOnEveryLevel) {
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, odd_axes(), kOddPeriodic);
  std::size_t levels = 0;
  EXPECT_LT(test::linear_restriction_error(layout, levels), 1e-13);
  EXPECT_GE(levels, 3u);
}

// With -flow_pressure_multigrid algebraic only the fine matrix takes ε (GAMG builds its own coarse operators): both
// preconditioners solve the same discrete equations to rtol 1e-8, so their errors against the exact solution agree to
// far below the discretisation error (2e-3 on this grid).
TEST(VariableCoefficientPoisson, AlgebraicMultigridSolvesTheSameEquations) {
  const auto axis = test::unit_axis(1.0 / 16, 0.3, 0.7, 1.1);
  PetscOptionsSetValue(nullptr, "-flow_pressure_multigrid", "algebraic");
  const auto algebraic = test::solve_variable_manufactured<test::SineSolution>(PETSC_COMM_SELF, {axis, axis, axis}, all_dirichlet());
  PetscOptionsClearValue(nullptr, "-flow_pressure_multigrid");
  const auto geometric = test::solve_variable_manufactured<test::SineSolution>(PETSC_COMM_SELF, {axis, axis, axis}, all_dirichlet());
  std::printf("variable coefficient, stretched h = 1/16: max error %.6e (GAMG, %d iterations), %.6e (geometric, %d)\n", algebraic.max_error,
              int(algebraic.iterations), geometric.max_error, int(geometric.iterations));
  EXPECT_GT(algebraic.reason, 0);
  EXPECT_NEAR(geometric.max_error, algebraic.max_error, 1e-6 * algebraic.max_error);
}

// The coarse operators are rediscretised with the restricted ε: with ε = c on every face each is c times the
// constant-coefficient operator, to the rounding of the restricted c (a mean of equal values) and of the products.
// (The iteration counts barely show it: with the coarse levels left at ε = 1 a constant ε = 0.4 takes one more
// iteration, test ConstantCoefficientDividesTheSolution.)
TEST(FaceCoefficientLevels, CoarseOperatorsTakeTheRestrictedCoefficient) {
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, odd_axes(), kOddPeriodic);
  const flow::PressureBoundaries bc = dirichlet_at_x_high();
  flow::CellMultigrid constant(layout, bc, 50), scaled(layout, bc, 50);
  std::vector<flow::CellLevel> levels;
  for (std::size_t l = 0; l < scaled.levels(); ++l) levels.push_back(scaled.level(l));
  flow::FaceCoefficientLevels coefficients(layout, levels, bc);
  Vec epsilon = nullptr;
  DMCreateGlobalVector(layout.face_dm(), &epsilon);
  const double c = 0.4;
  VecSet(epsilon, c);
  coefficients.update(epsilon);
  scaled.set_face_coefficient(coefficients);
  ASSERT_GE(scaled.levels(), 3u);
  for (std::size_t l = 1; l < scaled.levels(); ++l) {
    Mat difference = nullptr;
    MatDuplicate(scaled.coarse_operator(l), MAT_COPY_VALUES, &difference);
    MatAXPY(difference, -c, constant.coarse_operator(l), SAME_NONZERO_PATTERN);
    PetscReal norm = 0.0, reference = 0.0;
    MatNorm(difference, NORM_FROBENIUS, &norm);
    MatNorm(constant.coarse_operator(l), NORM_FROBENIUS, &reference);
    EXPECT_LT(norm, 1e-14 * c * reference) << "level " << l;
    MatDestroy(&difference);
  }
  VecDestroy(&epsilon);
}
