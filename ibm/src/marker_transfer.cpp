// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/ibm/marker_transfer.hpp"

#include <algorithm>
#include <stdexcept>

#include "clumpflow/ibm/delta_kernel.hpp"
#include "clumpflow/core/petsc_check.hpp"
#include "clumpflow/flow/stag_arrays.hpp"

namespace clumpflow::ibm {
MarkerTransfer::MarkerTransfer(const flow::StaggeredLayout& layout, const std::vector<geometry::SurfaceMarker>& all_markers) : layout_(layout) {
  h_ = layout_.axis(0).uniform_spacing;
  for (int a = 1; a < 3; ++a) {
    if (std::abs(layout_.axis(a).uniform_spacing - h_) > 1e-9 * h_) throw std::invalid_argument("the uniform box must have one spacing h on all axes");
  }
  const auto& owned = layout_.owned();
  for (std::size_t index = 0; index < all_markers.size(); ++index) {
    const auto& marker = all_markers[index];
    bool mine = true;
    for (int a = 0; a < 3; ++a) {
      const auto& axis = layout_.axis(a);
      const double x = marker.position[a];
      const double low = axis.faces[axis.uniform_first] + 2.0 * h_;
      const double high = axis.faces[axis.uniform_first + axis.uniform_count] - 2.0 * h_;
      if (!(x >= low && x <= high)) {
        throw std::invalid_argument("immersed-boundary marker outside the uniform grid box (less than two cells from its edge)");
      }
      const auto cell = static_cast<PetscInt>(axis.cell_at(x));
      const auto ua = static_cast<std::size_t>(a);
      if (cell < owned.begin[ua] || cell >= owned.begin[ua] + owned.count[ua]) mine = false;
    }
    if (mine) {
      markers_.push_back(marker);
      global_indices_.push_back(index);
    }
  }
}

template <class Body>
void MarkerTransfer::for_each_support_face(int d, const Eigen::Vector3d& position, Body&& body) const {
  std::array<std::array<double, 5>, 3> weights{};
  std::array<PetscInt, 3> first{};
  for (int a = 0; a < 3; ++a) {
    const auto& axis = layout_.axis(a);
    const auto ua = static_cast<std::size_t>(a);
    const auto cell = static_cast<PetscInt>(axis.cell_at(position[a]));
    first[ua] = cell - 2;
    for (PetscInt k = 0; k < 5; ++k) {
      const auto index = static_cast<std::size_t>(first[ua] + k);
      // faces normal to d sit at face coordinates along d and at cell centres along the other axes
      const double x = a == d ? axis.faces[index] : axis.centre(index);
      weights[ua][static_cast<std::size_t>(k)] = roma_kernel((x - position[a]) / h_);
    }
  }
  for (PetscInt k = 0; k < 5; ++k)
    for (PetscInt j = 0; j < 5; ++j)
      for (PetscInt i = 0; i < 5; ++i) {
        const double w = weights[0][std::size_t(i)] * weights[1][std::size_t(j)] * weights[2][std::size_t(k)];
        if (w != 0.0) body(first[0] + i, first[1] + j, first[2] + k, w);
      }
}

void MarkerTransfer::interpolate(Vec faces, std::vector<Eigen::Vector3d>& velocities) const {
  velocities.assign(markers_.size(), Eigen::Vector3d::Zero());
  const flow::StagArrayRead array(layout_.face_dm(), faces);
  const auto u = array.get();
  for (std::size_t l = 0; l < markers_.size(); ++l) {
    for (int d = 0; d < 3; ++d) {
      const PetscInt slot = layout_.face_slot(d);
      double sum = 0.0;
      for_each_support_face(d, markers_[l].position, [&](PetscInt i, PetscInt j, PetscInt k, double w) { sum += w * u[k][j][i][slot]; });
      velocities[l][d] = sum;  // U(X) = sum_f u_f phi_h(x_f - X)
    }
  }
}

void MarkerTransfer::spread(const std::vector<Eigen::Vector3d>& force_densities, Vec faces) const {
  DM dm = layout_.face_dm();
  Vec local = nullptr;
  CLUMPFLOW_PETSC(DMGetLocalVector(dm, &local));
  CLUMPFLOW_PETSC(VecZeroEntries(local));
  PetscScalar**** f = nullptr;
  CLUMPFLOW_PETSC(DMStagVecGetArray(dm, local, &f));
  for (std::size_t l = 0; l < markers_.size(); ++l) {
    const double shell_volume = markers_[l].area * h_;  // dV_l
    for (int d = 0; d < 3; ++d) {
      const PetscInt slot = layout_.face_slot(d);
      const double amount = force_densities[l][d] * shell_volume / (h_ * h_ * h_);
      for_each_support_face(d, markers_[l].position, [&](PetscInt i, PetscInt j, PetscInt k, double w) { f[k][j][i][slot] += amount * w; });
    }
  }
  CLUMPFLOW_PETSC(DMStagVecRestoreArray(dm, local, &f));
  CLUMPFLOW_PETSC(DMLocalToGlobal(dm, local, ADD_VALUES, faces));  // ghost contributions go to their owners
  CLUMPFLOW_PETSC(DMRestoreLocalVector(dm, &local));
}

}  // namespace clumpflow::ibm
