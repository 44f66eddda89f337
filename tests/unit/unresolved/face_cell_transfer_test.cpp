// SPDX-License-Identifier: BSD-3-Clause
// Faces <-> cells: the spread is the transpose of the interpolation, so Σ_f X_f u_f = Σ_c X_c · u_c for any fields
// (the identity the exchange balance rests on); a uniform field comes back uniform; boundary faces get nothing; the
// face fraction is the mean of the two cells and 1 on the boundary.
#include "clumpflow/unresolved/face_cell_transfer.hpp"

#include <gtest/gtest.h>

#include <random>

#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/flow/stag_arrays.hpp"
#include "clumpflow/flow/stretched_grid.hpp"

using namespace clumpflow;

namespace {
struct Box {
  flow::StaggeredLayout layout;
  explicit Box(bool periodic_y)
      : layout(PETSC_COMM_SELF,
               {flow::make_stretched_axis({0.0, 0.04, 0.01, 0.03, 0.0025, 1.2}, "x"), flow::make_stretched_axis({0.0, 0.02, 0.0, 0.02, 0.0025, 1.0}, "y"),
                flow::make_stretched_axis({0.0, 0.03, 0.0, 0.03, 0.005, 1.0}, "z")},
               {false, periodic_y, false}) {}
};

Vec face_vector(const flow::StaggeredLayout& layout) {
  Vec v = nullptr;
  DMCreateGlobalVector(layout.face_dm(), &v);
  return v;
}
}  // namespace

TEST(FaceCellTransfer, TheSpreadIsTheTransposeOfTheInterpolation) {
  for (const bool periodic : {false, true}) {
    Box box(periodic);
    const auto& layout = box.layout;
    unresolved::FaceCellTransfer transfer(layout);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> value(-1.0, 1.0);
    Vec u = face_vector(layout), scalar_faces = face_vector(layout), vector_faces = face_vector(layout);
    {
      const flow::StagArrayWrite w(layout.face_dm(), u);
      for (int d = 0; d < 3; ++d) flow::for_each_owned_face(layout, d, [&](const flow::Index3& f) { w.get()[f[2]][f[1]][f[0]][layout.face_slot(d)] = value(random); });
    }
    std::vector<Eigen::Vector3d> cells_u;
    transfer.to_cells(u, cells_u);
    std::vector<double> x(cells_u.size());
    std::vector<Eigen::Vector3d> v(cells_u.size());
    for (std::size_t c = 0; c < x.size(); ++c) x[c] = value(random), v[c] = Eigen::Vector3d(value(random), value(random), value(random));
    transfer.to_faces(x, v, scalar_faces, vector_faces);
    double on_cells_vector = 0.0, on_cells_scalar = 0.0;
    for (std::size_t c = 0; c < x.size(); ++c) on_cells_vector += v[c].dot(cells_u[c]), on_cells_scalar += x[c] * cells_u[c].sum();
    double on_faces_vector = 0.0, on_faces_scalar = 0.0;
    {
      const flow::StagArrayRead uu(layout.face_dm(), u), xs(layout.face_dm(), scalar_faces), vs(layout.face_dm(), vector_faces);
      for (int d = 0; d < 3; ++d) {
        const PetscInt s = layout.face_slot(d);
        flow::for_each_owned_face(layout, d, [&](const flow::Index3& f) {
          on_faces_vector += vs.get()[f[2]][f[1]][f[0]][s] * uu.get()[f[2]][f[1]][f[0]][s];
          on_faces_scalar += xs.get()[f[2]][f[1]][f[0]][s] * uu.get()[f[2]][f[1]][f[0]][s];
          if (flow::is_boundary_face(layout, d, f)) {
            EXPECT_EQ(vs.get()[f[2]][f[1]][f[0]][s], 0.0);
            EXPECT_EQ(xs.get()[f[2]][f[1]][f[0]][s], 0.0);
          }
        });
      }
    }
    // the same sums in another order: round-off of ~1e3 terms of size 1
    EXPECT_NEAR(on_faces_vector, on_cells_vector, 1e-12 * static_cast<double>(x.size()));
    EXPECT_NEAR(on_faces_scalar, on_cells_scalar, 1e-12 * static_cast<double>(x.size()));
    for (Vec* w : {&u, &scalar_faces, &vector_faces}) VecDestroy(w);
  }
}

TEST(FaceCellTransfer, AUniformFieldIsUniformAtTheCellsAndTheFaceFractionIsTheMean) {
  Box box(false);
  const auto& layout = box.layout;
  unresolved::FaceCellTransfer transfer(layout);
  Vec u = face_vector(layout), eps_faces = face_vector(layout), eps = nullptr;
  DMCreateGlobalVector(layout.cell_dm(), &eps);
  const Eigen::Vector3d uniform(0.3, -0.2, 1.5);
  {
    const flow::StagArrayWrite w(layout.face_dm(), u);
    for (int d = 0; d < 3; ++d) flow::for_each_owned_face(layout, d, [&](const flow::Index3& f) { w.get()[f[2]][f[1]][f[0]][layout.face_slot(d)] = uniform[d]; });
    const flow::StagArrayWrite e(layout.cell_dm(), eps);
    flow::for_each_owned_cell(layout, [&](const flow::Index3& c) { e.get()[c[2]][c[1]][c[0]][layout.cell_slot()] = 0.4 + 0.01 * static_cast<double>(c[0]); });
  }
  std::vector<Eigen::Vector3d> cells;
  transfer.to_cells(u, cells);
  for (const auto& c : cells) EXPECT_EQ((c - uniform).norm(), 0.0);
  transfer.face_fraction(eps, eps_faces);
  const flow::StagArrayRead e(layout.face_dm(), eps_faces);
  flow::for_each_owned_face(layout, 0, [&](const flow::Index3& f) {
    const double got = e.get()[f[2]][f[1]][f[0]][layout.face_slot(0)];
    const double expected = flow::is_boundary_face(layout, 0, f) ? 1.0 : 0.4 + 0.01 * (static_cast<double>(f[0]) - 0.5);
    EXPECT_NEAR(got, expected, 1e-15);
  });
  for (Vec* w : {&u, &eps_faces, &eps}) VecDestroy(w);
}
