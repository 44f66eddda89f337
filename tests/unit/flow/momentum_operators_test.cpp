// SPDX-License-Identifier: BSD-3-Clause
// Truncation error of the viscous and convective operators against the Taylor-Green field:
// L u = -2 u (for the u and v components), N_x = sin x cos x, N_y = sin y cos y.
#include "clumpflow/flow/momentum_operators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/flow/stag_arrays.hpp"

using namespace clumpflow;
using flow::Index3;

namespace {
constexpr double kPi = std::numbers::pi;

struct OperatorErrors {
  double viscous = 0.0, convective = 0.0;
};

OperatorErrors operator_errors(int n, double ratio) {
  const double h = kPi / n;
  const auto xy = flow::make_stretched_axis({0.0, kPi, ratio > 1.0 ? 0.3 * kPi : 0.0, ratio > 1.0 ? 0.7 * kPi : kPi, h, ratio}, "x");
  const auto z = flow::make_stretched_axis({0.0, 1.0, 0.0, 1.0, 0.5, 1.0}, "z");
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, {xy, xy, z});
  Vec u = nullptr, lu = nullptr, nu = nullptr;
  DMCreateGlobalVector(layout.face_dm(), &u);
  DMCreateGlobalVector(layout.face_dm(), &lu);
  DMCreateGlobalVector(layout.face_dm(), &nu);
  auto position = [&](int d, const Index3& f) {
    std::array<double, 3> x{};
    for (int a = 0; a < 3; ++a) {
      const auto m = std::size_t(f[std::size_t(a)]);
      x[std::size_t(a)] = a == d ? layout.axis(a).faces[m] : layout.axis(a).centre(m);
    }
    return x;
  };
  {
    const flow::StagArrayWrite a(layout.face_dm(), u);
    for (int d = 0; d < 3; ++d)
      flow::for_each_owned_face(layout, d, [&](const Index3& f) {
        const auto x = position(d, f);
        a.get()[f[2]][f[1]][f[0]][layout.face_slot(d)] =
            d == 0 ? std::sin(x[0]) * std::cos(x[1]) : d == 1 ? -std::cos(x[0]) * std::sin(x[1]) : 0.0;
      });
  }
  // A = I - L (alpha = 1), so L u = u - A u
  Mat a = flow::assemble_helmholtz(layout, 1.0);
  MatMult(a, u, lu);
  VecAYPX(lu, -1.0, u);
  flow::convective_term(layout, u, nu);
  OperatorErrors errors;
  {
    const flow::StagArrayRead l(layout.face_dm(), lu), c(layout.face_dm(), nu), v(layout.face_dm(), u);
    for (int d = 0; d < 2; ++d)
      flow::for_each_owned_face(layout, d, [&](const Index3& f) {
        if (flow::is_boundary_face(layout, d, f)) return;
        const auto x = position(d, f);
        const auto slot = layout.face_slot(d);
        const double ev = std::abs(l.get()[f[2]][f[1]][f[0]][slot] + 2.0 * v.get()[f[2]][f[1]][f[0]][slot]);
        errors.viscous = std::max(errors.viscous, ev);
        const double exact = d == 0 ? std::sin(x[0]) * std::cos(x[0]) : std::sin(x[1]) * std::cos(x[1]);
        errors.convective = std::max(errors.convective, std::abs(c.get()[f[2]][f[1]][f[0]][slot] - exact));
      });
  }
  MatDestroy(&a);
  VecDestroy(&u);
  VecDestroy(&lu);
  VecDestroy(&nu);
  return errors;
}
}  // namespace

// Uniform grids: second-order truncation (1.8 allows the pre-asymptotic range). Stretched grids refined with
// h/2 and r -> sqrt r: the first-order term (r - 1) h falls by 4 only as far as the generator's solved ratio
// follows sqrt r and the kink of the spacing at the box edge shrinks, so we ask for clearly better than first
// order (1.5). The sequence starts at 32 cells across (at 16 the stretched parts hold only four cells each).
TEST(MomentumOperators, TruncationErrorIsSecondOrderUnderRefinement) {
  for (const double first_ratio : {1.0, 1.1}) {
    std::vector<OperatorErrors> errors;
    double ratio = first_ratio;
    for (const int n : {32, 64, 128}) {
      errors.push_back(operator_errors(n, ratio));
      ratio = std::sqrt(ratio);
    }
    std::printf("first ratio %.2f: viscous %.2e %.2e %.2e, convective %.2e %.2e %.2e\n", first_ratio, errors[0].viscous, errors[1].viscous,
                errors[2].viscous, errors[0].convective, errors[1].convective, errors[2].convective);
    const double required = first_ratio > 1.0 ? 1.5 : 1.8;
    for (std::size_t k = 0; k + 1 < errors.size(); ++k) {
      EXPECT_GT(std::log2(errors[k].viscous / errors[k + 1].viscous), required) << "ratio " << first_ratio;
      EXPECT_GT(std::log2(errors[k].convective / errors[k + 1].convective), required) << "ratio " << first_ratio;
    }
  }
}

// The viscous operator couples a face to its six neighbours of the same direction: at most 7 stored entries per
// row and none of them zero (the face DM's star preallocates 21 per row; zeros kept there had tripled MatMult).
TEST(MomentumOperators, TheHelmholtzMatrixStoresOnlyItsSevenPointStencil) {
  const auto axis = flow::make_stretched_axis({0.0, 1.0, 0.25, 0.75, 0.125, 1.2}, "x");
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, {axis, axis, axis});
  Mat a = flow::assemble_helmholtz(layout, 0.3);
  PetscInt begin = 0, end = 0;
  MatGetOwnershipRange(a, &begin, &end);
  PetscInt widest = 0, zeros = 0, interior_rows = 0;
  for (PetscInt row = begin; row < end; ++row) {
    PetscInt count = 0;
    const PetscScalar* values = nullptr;
    MatGetRow(a, row, &count, nullptr, &values);
    widest = std::max(widest, count);
    interior_rows += count == 7;
    for (PetscInt k = 0; k < count; ++k) zeros += values[k] == 0.0;
    MatRestoreRow(a, row, &count, nullptr, &values);
  }
  MatDestroy(&a);
  EXPECT_EQ(widest, 7);
  EXPECT_GT(interior_rows, 0);
  EXPECT_EQ(zeros, 0);
}
