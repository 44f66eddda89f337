// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The MAC grid of the resolved solver held by PETSc DMStag: one DM with a dof on every
/// face (the velocity component normal to it) and a compatible DM with a dof in every cell
/// (pressure), sharing one parallel decomposition so face and cell data of a rank line up.
/// Cell (i, j, k) has its low faces at the same indices: u at DMSTAG_LEFT, v at DMSTAG_DOWN,
/// w at DMSTAG_BACK; the rank that owns the last cells of an axis also owns the closing faces.
/// A periodic axis has no closing face: face 0 lies between cell n-1 and cell 0, ghost indices wrap
/// (PETSc DM_BOUNDARY_PERIODIC), and positions beyond the ends are the periodic images (centre(-1) lies
/// one period below centre(n-1)).
#include <petscdmstag.h>

#include <array>

#include "clumpflow/flow/stretched_grid.hpp"

namespace clumpflow::flow {

struct OwnedRange {
  std::array<PetscInt, 3> begin{};  ///< first owned cell per axis
  std::array<PetscInt, 3> count{};  ///< owned cells per axis
  std::array<PetscInt, 3> extra{};  ///< 1 where this rank also owns the closing boundary face
};

class StaggeredLayout {
 public:
  StaggeredLayout(MPI_Comm comm, const std::array<StretchedAxis, 3>& axes, const std::array<bool, 3>& periodic = {false, false, false});
  ~StaggeredLayout();
  StaggeredLayout(const StaggeredLayout&) = delete;
  StaggeredLayout& operator=(const StaggeredLayout&) = delete;

  [[nodiscard]] DM face_dm() const { return face_dm_; }
  /// Same faces and decomposition with a 7-point stencil: use it for face matrices (its vectors match face_dm's).
  [[nodiscard]] DM face_matrix_dm() const { return face_matrix_dm_; }
  [[nodiscard]] DM cell_dm() const { return cell_dm_; }
  [[nodiscard]] const std::array<StretchedAxis, 3>& axes() const { return axes_; }
  [[nodiscard]] const StretchedAxis& axis(int d) const { return axes_[static_cast<std::size_t>(d)]; }
  [[nodiscard]] PetscInt cells(int d) const { return static_cast<PetscInt>(axes_[static_cast<std::size_t>(d)].cell_count()); }
  [[nodiscard]] const OwnedRange& owned() const { return owned_; }
  /// Slot of the face normal to axis d (0: LEFT, 1: DOWN, 2: BACK) in face_dm arrays.
  [[nodiscard]] PetscInt face_slot(int d) const { return face_slots_[static_cast<std::size_t>(d)]; }
  /// Slot of the cell value in cell_dm arrays.
  [[nodiscard]] PetscInt cell_slot() const { return cell_slot_; }

  [[nodiscard]] bool periodic(int d) const { return periodic_[static_cast<std::size_t>(d)]; }
  [[nodiscard]] const std::array<bool, 3>& periodic_axes() const { return periodic_; }
  /// Width of cell `index` along d; on a periodic axis indices outside [0, n) wrap.
  [[nodiscard]] double cell_width(int d, PetscInt index) const { return axis(d).width(static_cast<std::size_t>(wrapped(d, index))); }
  /// Centre of cell `index` along d and position of its low face; on a periodic axis, indices outside
  /// [0, n) give the periodic images.
  [[nodiscard]] double centre(int d, PetscInt index) const;
  [[nodiscard]] double face_position(int d, PetscInt index) const;
  /// Distance between the centres of cells upper - 1 and upper along d.
  [[nodiscard]] double centre_spacing(int d, PetscInt upper) const { return centre(d, upper) - centre(d, upper - 1); }
  [[nodiscard]] double cell_volume(PetscInt i, PetscInt j, PetscInt k) const {
    return cell_width(0, i) * cell_width(1, j) * cell_width(2, k);
  }
  /// The smallest cell width on any axis (the uniform h for body grids).
  [[nodiscard]] double smallest_cell_width() const;
  /// Area of the face normal to axis d at the low side of cell (i, j, k).
  [[nodiscard]] double face_area(int d, const std::array<PetscInt, 3>& cell) const;

 private:
  [[nodiscard]] PetscInt wrapped(int d, PetscInt index) const;

  std::array<StretchedAxis, 3> axes_;
  std::array<bool, 3> periodic_;
  DM face_dm_ = nullptr;
  DM face_matrix_dm_ = nullptr;
  DM cell_dm_ = nullptr;
  OwnedRange owned_;
  std::array<PetscInt, 3> face_slots_{};
  PetscInt cell_slot_ = 0;
};

/// DMStag location of the low face normal to axis d.
[[nodiscard]] DMStagStencilLocation low_face_location(int d);

}  // namespace clumpflow::flow
