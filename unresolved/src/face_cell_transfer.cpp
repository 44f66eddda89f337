// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/unresolved/face_cell_transfer.hpp"

#include <stdexcept>

#include "clumpflow/core/petsc_check.hpp"
#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/flow/stag_arrays.hpp"

namespace clumpflow::unresolved {
namespace {
std::size_t owned_index(const flow::StaggeredLayout& layout, const flow::Index3& c) {
  const auto& o = layout.owned();
  return static_cast<std::size_t>((c[0] - o.begin[0]) + o.count[0] * ((c[1] - o.begin[1]) + o.count[1] * (c[2] - o.begin[2])));
}
}  // namespace

FaceCellTransfer::FaceCellTransfer(const flow::StaggeredLayout& layout) : layout_(layout) {
  for (Vec& v : cell_scratch_) CLUMPFLOW_PETSC(DMCreateGlobalVector(layout_.cell_dm(), &v));
}

FaceCellTransfer::~FaceCellTransfer() {
  for (Vec& v : cell_scratch_) VecDestroy(&v);
}

double FaceCellTransfer::low_weight(int d, PetscInt m) const {
  if (layout_.periodic(d)) return 0.5;
  if (m == 0) return 0.0;                       // the low face is the boundary's
  if (m == layout_.cells(d) - 1) return 1.0;    // the high face is
  return 0.5;
}

void FaceCellTransfer::to_cells(Vec faces, std::vector<Eigen::Vector3d>& cells) const {
  const auto& o = layout_.owned();
  cells.assign(static_cast<std::size_t>(o.count[0] * o.count[1] * o.count[2]), Eigen::Vector3d::Zero());
  const flow::StagArrayRead read(layout_.face_dm(), faces);  // ghosted: the high face of the last owned cell
  const auto u = read.get();
  flow::for_each_owned_cell(layout_, [&](const flow::Index3& c) {
    Eigen::Vector3d& value = cells[owned_index(layout_, c)];
    for (int d = 0; d < 3; ++d) {
      const PetscInt slot = layout_.face_slot(d);
      const flow::Index3 high = flow::shifted(c, d, 1);
      const double sigma = low_weight(d, c[static_cast<std::size_t>(d)]);
      value[d] = sigma * u[c[2]][c[1]][c[0]][slot] + (1.0 - sigma) * u[high[2]][high[1]][high[0]][slot];  // u_c = σ u_low + σ u_high
    }
  });
}

void FaceCellTransfer::to_faces(std::span<const double> scalar, std::span<const Eigen::Vector3d> vector, Vec scalar_faces,
                                Vec vector_faces) const {
  const std::size_t owned = vector.size();
  if (scalar.size() != owned) throw std::invalid_argument("face-cell transfer: as many scalar as vector cell values expected");
  {  // the owned values into cell vectors, whose ghosts then give each face both its cells
    const flow::StagArrayWrite x(layout_.cell_dm(), cell_scratch_[0]);
    const flow::StagArrayWrite vx(layout_.cell_dm(), cell_scratch_[1]);
    const flow::StagArrayWrite vy(layout_.cell_dm(), cell_scratch_[2]);
    const flow::StagArrayWrite vz(layout_.cell_dm(), cell_scratch_[3]);
    const PetscInt slot = layout_.cell_slot();
    flow::for_each_owned_cell(layout_, [&](const flow::Index3& c) {
      const std::size_t n = owned_index(layout_, c);
      x.get()[c[2]][c[1]][c[0]][slot] = scalar[n];
      vx.get()[c[2]][c[1]][c[0]][slot] = vector[n][0];
      vy.get()[c[2]][c[1]][c[0]][slot] = vector[n][1];
      vz.get()[c[2]][c[1]][c[0]][slot] = vector[n][2];
    });
  }
  const flow::StagArrayRead x(layout_.cell_dm(), cell_scratch_[0]);
  const flow::StagArrayRead vx(layout_.cell_dm(), cell_scratch_[1]);
  const flow::StagArrayRead vy(layout_.cell_dm(), cell_scratch_[2]);
  const flow::StagArrayRead vz(layout_.cell_dm(), cell_scratch_[3]);
  const std::array<const flow::StagArrayRead*, 3> components = {&vx, &vy, &vz};
  const flow::StagArrayWrite out_scalar(layout_.face_dm(), scalar_faces);
  const flow::StagArrayWrite out_vector(layout_.face_dm(), vector_faces);
  const PetscInt cell_slot = layout_.cell_slot();
  for (int d = 0; d < 3; ++d) {
    const PetscInt slot = layout_.face_slot(d);
    const auto v = components[static_cast<std::size_t>(d)]->get();
    flow::for_each_owned_face(layout_, d, [&](const flow::Index3& f) {
      double s = 0.0, w = 0.0;
      if (!flow::is_boundary_face(layout_, d, f)) {
        const flow::Index3 left = flow::shifted(f, d, -1);  // the face is the high face of `left`, the low face of `f`
        const PetscInt m = f[static_cast<std::size_t>(d)];
        const double from_left = 1.0 - low_weight(d, m - 1), from_right = low_weight(d, m);
        s = from_left * x.get()[left[2]][left[1]][left[0]][cell_slot] + from_right * x.get()[f[2]][f[1]][f[0]][cell_slot];
        w = from_left * v[left[2]][left[1]][left[0]][cell_slot] + from_right * v[f[2]][f[1]][f[0]][cell_slot];
      }
      out_scalar.get()[f[2]][f[1]][f[0]][slot] = s;
      out_vector.get()[f[2]][f[1]][f[0]][slot] = w;
    });
  }
}

void FaceCellTransfer::face_fraction(Vec cell_fraction, Vec face_fraction) const {
  const flow::StagArrayRead eps(layout_.cell_dm(), cell_fraction);
  const flow::StagArrayWrite out(layout_.face_dm(), face_fraction);
  const PetscInt cell_slot = layout_.cell_slot();
  for (int d = 0; d < 3; ++d) {
    const PetscInt slot = layout_.face_slot(d);
    flow::for_each_owned_face(layout_, d, [&](const flow::Index3& f) {
      double value = 1.0;  // boundary faces: fluid only
      if (!flow::is_boundary_face(layout_, d, f)) {
        const flow::Index3 left = flow::shifted(f, d, -1);
        value = 0.5 * (eps.get()[left[2]][left[1]][left[0]][cell_slot] + eps.get()[f[2]][f[1]][f[0]][cell_slot]);
      }
      out.get()[f[2]][f[1]][f[0]][slot] = value;
    });
  }
}

}  // namespace clumpflow::unresolved
