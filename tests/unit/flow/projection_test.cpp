// SPDX-License-Identifier: BSD-3-Clause
// MAC divergence/gradient consistency with the assembled Poisson matrix, exactness on linear fields,
// and the exact discrete projection.
#include "clumpflow/flow/projection.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/flow/stag_arrays.hpp"
#include "poisson_test_problems.hpp"

using namespace clumpflow;

namespace {

std::array<flow::StretchedAxis, 3> stretched_box() {
  const auto x = flow::make_stretched_axis({0.0, 2.0, 0.6, 1.2, 0.1, 1.1}, "x");
  const auto y = flow::make_stretched_axis({0.0, 1.0, 0.3, 0.7, 0.1, 1.15}, "y");
  const auto z = flow::make_stretched_axis({-0.5, 0.5, -0.2, 0.2, 0.1, 1.05}, "z");
  return {x, y, z};
}

/// Fills every owned face (including boundary faces when `boundary` is true) with value(d, x, y, z).
template <class Value>
void fill_faces(const flow::StaggeredLayout& layout, Vec faces, bool boundary, Value&& value) {
  const flow::StagArrayWrite array(layout.face_dm(), faces);
  const auto& owned = layout.owned();
  for (int d = 0; d < 3; ++d) {
    std::array<PetscInt, 3> end{};
    for (std::size_t a = 0; a < 3; ++a) end[a] = owned.begin[a] + owned.count[a] + (int(a) == d ? owned.extra[a] : 0);
    for (PetscInt k = owned.begin[2]; k < end[2]; ++k)
      for (PetscInt j = owned.begin[1]; j < end[1]; ++j)
        for (PetscInt i = owned.begin[0]; i < end[0]; ++i) {
          const std::array<PetscInt, 3> index = {i, j, k};
          const PetscInt along = index[std::size_t(d)];
          const bool on_boundary = along == 0 || along == layout.cells(d);
          std::array<double, 3> x{};
          for (int a = 0; a < 3; ++a) {
            const auto& axis = layout.axis(a);
            x[std::size_t(a)] = a == d ? axis.faces[std::size_t(index[std::size_t(a)])] : axis.centre(std::size_t(index[std::size_t(a)]));
          }
          array.get()[k][j][i][layout.face_slot(d)] = (on_boundary && !boundary) ? 0.0 : value(d, x[0], x[1], x[2]);
        }
  }
}

}  // namespace

// D of a linear field u = (a x, b y, c z) is a + b + c exactly, on any grid.
TEST(MacOperators, DivergenceIsExactForLinearFields) {
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, stretched_box());
  const flow::MacOperators operators(layout);
  Vec faces = nullptr, cells = nullptr;
  DMCreateGlobalVector(layout.face_dm(), &faces);
  DMCreateGlobalVector(layout.cell_dm(), &cells);
  fill_faces(layout, faces, true, [](int d, double x, double y, double z) { return d == 0 ? 2.0 * x : d == 1 ? -3.0 * y : 0.5 * z; });
  operators.divergence(faces, cells);
  PetscReal low = 0.0, high = 0.0;
  VecMin(cells, nullptr, &low);
  VecMax(cells, nullptr, &high);
  EXPECT_NEAR(low, -0.5, 1e-12);
  EXPECT_NEAR(high, -0.5, 1e-12);
  VecDestroy(&faces);
  VecDestroy(&cells);
}

// V (D G p) = -M p for any p: the matrix-free product and the assembled Laplacian agree, all Neumann and with p = 0 on
// two faces (pressure outlets: the gradient (0 - p_c)/(w/2) there against the Dirichlet rows of the matrix).
TEST(MacOperators, DivergenceOfGradientIsTheAssembledLaplacian) {
  flow::PressureBoundaries outlets;
  outlets.face[0][1] = outlets.face[2][0] = flow::PressureBoundary::dirichlet_zero;
  for (const auto& boundaries : {flow::PressureBoundaries{}, outlets}) {
    const flow::StaggeredLayout layout(PETSC_COMM_SELF, stretched_box());
    const flow::MacOperators operators(layout, boundaries);
    flow::PressurePoisson poisson(layout, boundaries);
    Vec p = nullptr, g = nullptr, dg = nullptr, mp = nullptr;
    DMCreateGlobalVector(layout.cell_dm(), &p);
    DMCreateGlobalVector(layout.face_dm(), &g);
    DMCreateGlobalVector(layout.cell_dm(), &dg);
    DMCreateGlobalVector(layout.cell_dm(), &mp);
    PetscRandom random = nullptr;
    PetscRandomCreate(PETSC_COMM_SELF, &random);
    PetscRandomSetSeed(random, 17);
    PetscRandomSeed(random);
    VecSetRandom(p, random);
    operators.gradient(p, g);
    operators.divergence(g, dg);
    MatMult(poisson.matrix(), p, mp);
    {
      const flow::StagArrayWrite a(layout.cell_dm(), dg);
      const auto& owned = layout.owned();
      for (PetscInt k = owned.begin[2]; k < owned.begin[2] + owned.count[2]; ++k)
        for (PetscInt j = owned.begin[1]; j < owned.begin[1] + owned.count[1]; ++j)
          for (PetscInt i = owned.begin[0]; i < owned.begin[0] + owned.count[0]; ++i) a.get()[k][j][i][layout.cell_slot()] *= layout.cell_volume(i, j, k);
    }
    VecAXPY(dg, 1.0, mp);  // V D G p + M p should vanish
    PetscReal difference = 0.0, scale = 0.0;
    VecNorm(dg, NORM_INFINITY, &difference);
    VecNorm(mp, NORM_INFINITY, &scale);
    EXPECT_LT(difference, 1e-12 * scale) << (boundaries.all_neumann() ? "all Neumann" : "two outlets");
    PetscRandomDestroy(&random);
    for (Vec* v : {&p, &g, &dg, &mp}) VecDestroy(v);
  }
}

// After projection the divergence is at the Poisson tolerance: ||V D u||_2 = ||residual||_2 <= rtol ||V D u*||_2.
TEST(Projection, MakesARandomFieldDivergenceFree) {
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, stretched_box());
  flow::Projection projection(layout);
  Vec u = nullptr, phi = nullptr, div = nullptr;
  DMCreateGlobalVector(layout.face_dm(), &u);
  DMCreateGlobalVector(layout.cell_dm(), &phi);
  DMCreateGlobalVector(layout.cell_dm(), &div);
  fill_faces(layout, u, false, [](int d, double x, double y, double z) { return std::sin(3 * x + d) * std::cos(2 * y - z) + 0.3 * d; });
  projection.operators().divergence(u, div);
  PetscReal before = 0.0, after = 0.0;
  VecNorm(div, NORM_2, &before);
  const auto stats = projection.project(u, phi);
  projection.operators().divergence(u, div);
  VecNorm(div, NORM_2, &after);
  std::printf("divergence 2-norm before %.3e after %.3e (%d CG+GAMG iterations)\n", before, after, int(stats.iterations));
  // the solver bounds the volume-weighted residual; unweighted, the bound stretches by V_max / V_min
  double v_min = 1e300, v_max = 0.0;
  for (PetscInt k = 0; k < layout.cells(2); ++k)
    for (PetscInt j = 0; j < layout.cells(1); ++j)
      for (PetscInt i = 0; i < layout.cells(0); ++i) v_min = std::min(v_min, layout.cell_volume(i, j, k)), v_max = std::max(v_max, layout.cell_volume(i, j, k));
  EXPECT_LT(after, (v_max / v_min) * 1e-8 * before);
  EXPECT_GT(stats.reason, 0);
  for (Vec* v : {&u, &phi, &div}) VecDestroy(v);
}

// Volume-averaged continuity: with a face fraction ε (0.5 ... 1) and a cell source s (volume-weighted mean zero, so
// the all-Neumann problem is compatible) the projected field has D(ε u) = -s to the Poisson tolerance, measured as
// for the plain projection above. Both pressure forms (model A: D ε G phi, u -= G phi; model B: D G phi, u -= G phi / ε);
// in model B's form ε (u* - u) is the gradient G phi of the returned potential, to round-off.
namespace {
void check_volume_averaged_projection(flow::PressureForm form) {
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, stretched_box());
  flow::Projection projection(layout);
  Vec u = nullptr, fraction = nullptr, weighted = nullptr, phi = nullptr, div = nullptr, source = nullptr;
  for (Vec* v : {&u, &fraction, &weighted}) DMCreateGlobalVector(layout.face_dm(), v);
  for (Vec* v : {&phi, &div, &source}) DMCreateGlobalVector(layout.cell_dm(), v);
  fill_faces(layout, u, false, [](int d, double x, double y, double z) { return std::sin(3 * x + d) * std::cos(2 * y - z) + 0.3 * d; });
  fill_faces(layout, fraction, true, [](int, double x, double y, double z) { return 0.75 + 0.25 * std::sin(2 * x) * std::cos(3 * y + z); });
  {
    double weighted_sum = 0.0, volume = 0.0;
    const flow::StagArrayWrite s(layout.cell_dm(), source);
    flow::for_each_owned_cell(layout, [&](const flow::Index3& c) {
      const double value = 0.2 * std::cos(1.5 * layout.centre(0, c[0])) * std::sin(layout.centre(1, c[1]) + 1.0);
      s.get()[c[2]][c[1]][c[0]][layout.cell_slot()] = value;
      weighted_sum += value * layout.cell_volume(c[0], c[1], c[2]);
      volume += layout.cell_volume(c[0], c[1], c[2]);
    });
    flow::for_each_owned_cell(layout, [&](const flow::Index3& c) { s.get()[c[2]][c[1]][c[0]][layout.cell_slot()] -= weighted_sum / volume; });
  }
  projection.set_face_fraction(fraction, form);
  Vec start = nullptr, gradient = nullptr;
  VecDuplicate(u, &start);
  VecDuplicate(u, &gradient);
  VecCopy(u, start);
  auto balance = [&] {  // || D(ε u) + s ||_2
    VecPointwiseMult(weighted, fraction, u);
    projection.operators().divergence(weighted, div);
    VecAXPY(div, 1.0, source);
    PetscReal norm = 0.0;
    VecNorm(div, NORM_2, &norm);
    return norm;
  };
  const double before = balance();
  const auto stats = projection.project(u, phi, source);
  const double after = balance();
  std::printf("||D(eps u) + s|| before %.3e after %.3e (%d iterations)\n", before, after, int(stats.iterations));
  double v_min = 1e300, v_max = 0.0;
  flow::for_each_owned_cell(layout, [&](const flow::Index3& c) {
    v_min = std::min(v_min, layout.cell_volume(c[0], c[1], c[2])), v_max = std::max(v_max, layout.cell_volume(c[0], c[1], c[2]));
  });
  EXPECT_LT(after, (v_max / v_min) * 1e-8 * before);
  EXPECT_GT(stats.reason, 0);
  if (form == flow::PressureForm::plain) {  // ε (u* - u) - G phi = 0 on every face
    VecAXPY(start, -1.0, u);
    VecPointwiseMult(start, start, fraction);
    projection.operators().gradient(phi, gradient);
    VecAXPY(start, -1.0, gradient);
    PetscReal residual = 0.0, scale = 0.0;
    VecNorm(start, NORM_INFINITY, &residual);
    VecNorm(gradient, NORM_INFINITY, &scale);
    EXPECT_LT(residual, 1e-13 * scale);
    EXPECT_THROW(projection.set_face_fraction(fraction, flow::PressureForm::fraction_weighted), std::invalid_argument);
  }
  for (Vec* v : {&u, &fraction, &weighted, &phi, &div, &source, &start, &gradient}) VecDestroy(v);
}
}  // namespace

TEST(Projection, WithAFaceFractionTheVolumeAveragedFluxMeetsTheSource) { check_volume_averaged_projection(flow::PressureForm::fraction_weighted); }

TEST(Projection, InModelBFormTheVolumeAveragedFluxMeetsTheSource) { check_volume_averaged_projection(flow::PressureForm::plain); }
