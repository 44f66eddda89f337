// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/flow/staggered_layout.hpp"

#include <algorithm>

#include "clumpflow/core/petsc_check.hpp"

namespace clumpflow::flow {

DMStagStencilLocation low_face_location(int d) { return d == 0 ? DMSTAG_LEFT : d == 1 ? DMSTAG_DOWN : DMSTAG_BACK; }

namespace {
DMBoundaryType boundary_type(bool periodic) { return periodic ? DM_BOUNDARY_PERIODIC : DM_BOUNDARY_NONE; }
}  // namespace

StaggeredLayout::StaggeredLayout(MPI_Comm comm, const std::array<StretchedAxis, 3>& axes, const std::array<bool, 3>& periodic)
    : axes_(axes), periodic_(periodic) {
  const DMBoundaryType bx = boundary_type(periodic[0]), by = boundary_type(periodic[1]), bz = boundary_type(periodic[2]);
  // faces carry one dof (dof2 = 1); a box stencil gives each rank the diagonal neighbours the convective term
  // needs, and width 2 the support of the immersed boundary's 3-point delta kernel
  CLUMPFLOW_PETSC(DMStagCreate3d(comm, bx, by, bz, cells(0), cells(1), cells(2), PETSC_DECIDE,
                                 PETSC_DECIDE, PETSC_DECIDE, 0, 0, 1, 0, DMSTAG_STENCIL_BOX, 2, nullptr, nullptr, nullptr, &face_dm_));
  CLUMPFLOW_PETSC(DMSetUp(face_dm_));
  // matrices and cell data need only the 7-point star: DMs of the same decomposition with that stencil, so
  // DMCreateMatrix preallocates 7 (cells) or 21 (faces: every face of the 7 star cells) entries per row, not the
  // 125 of the data stencil; preallocation only, so no explicit zeros stay in the face matrices (the Helmholtz
  // operator sets 7 per row; the 14 zeros had tripled its MatMult cost and entered GAMG's aggregation graph)
  const PetscInt *lx = nullptr, *ly = nullptr, *lz = nullptr;
  CLUMPFLOW_PETSC(DMStagGetOwnershipRanges(face_dm_, &lx, &ly, &lz));
  PetscInt ranks[3] = {0, 0, 0};
  CLUMPFLOW_PETSC(DMStagGetNumRanks(face_dm_, &ranks[0], &ranks[1], &ranks[2]));
  CLUMPFLOW_PETSC(DMStagCreate3d(comm, bx, by, bz, cells(0), cells(1), cells(2), ranks[0], ranks[1],
                                 ranks[2], 0, 0, 1, 0, DMSTAG_STENCIL_STAR, 1, lx, ly, lz, &face_matrix_dm_));
  CLUMPFLOW_PETSC(DMSetUp(face_matrix_dm_));
  CLUMPFLOW_PETSC(DMSetMatrixPreallocateOnly(face_matrix_dm_, PETSC_TRUE));
  CLUMPFLOW_PETSC(DMStagCreate3d(comm, bx, by, bz, cells(0), cells(1), cells(2), ranks[0], ranks[1],
                                 ranks[2], 0, 0, 0, 1, DMSTAG_STENCIL_STAR, 1, lx, ly, lz, &cell_dm_));
  CLUMPFLOW_PETSC(DMSetUp(cell_dm_));
  CLUMPFLOW_PETSC(DMSetMatrixPreallocateOnly(cell_dm_, PETSC_TRUE));
  CLUMPFLOW_PETSC(DMStagGetCorners(face_dm_, &owned_.begin[0], &owned_.begin[1], &owned_.begin[2], &owned_.count[0], &owned_.count[1],
                                   &owned_.count[2], &owned_.extra[0], &owned_.extra[1], &owned_.extra[2]));
  for (int d = 0; d < 3; ++d) CLUMPFLOW_PETSC(DMStagGetLocationSlot(face_dm_, low_face_location(d), 0, &face_slots_[static_cast<std::size_t>(d)]));
  CLUMPFLOW_PETSC(DMStagGetLocationSlot(cell_dm_, DMSTAG_ELEMENT, 0, &cell_slot_));
}

StaggeredLayout::~StaggeredLayout() {
  DMDestroy(&cell_dm_);
  DMDestroy(&face_matrix_dm_);
  DMDestroy(&face_dm_);
}

double StaggeredLayout::face_area(int d, const std::array<PetscInt, 3>& cell) const {
  const int a = (d + 1) % 3, b = (d + 2) % 3;
  return cell_width(a, cell[static_cast<std::size_t>(a)]) * cell_width(b, cell[static_cast<std::size_t>(b)]);
}

PetscInt StaggeredLayout::wrapped(int d, PetscInt index) const {
  if (!periodic(d)) return index;
  const PetscInt n = cells(d);
  return ((index % n) + n) % n;
}

double StaggeredLayout::face_position(int d, PetscInt index) const {
  const auto& faces = axis(d).faces;
  const PetscInt n = cells(d);
  if (!periodic(d) || (index >= 0 && index <= n)) return faces[static_cast<std::size_t>(index)];
  const double period = faces.back() - faces.front();
  const PetscInt image = index >= 0 ? index / n : -((-index + n - 1) / n);  // floor(index / n)
  return faces[static_cast<std::size_t>(index - image * n)] + static_cast<double>(image) * period;
}

double StaggeredLayout::centre(int d, PetscInt index) const { return 0.5 * (face_position(d, index) + face_position(d, index + 1)); }

double StaggeredLayout::smallest_cell_width() const {
  double smallest = cell_width(0, 0);
  for (int d = 0; d < 3; ++d)
    for (PetscInt c = 0; c < cells(d); ++c) smallest = std::min(smallest, cell_width(d, c));
  return smallest;
}

}  // namespace clumpflow::flow
