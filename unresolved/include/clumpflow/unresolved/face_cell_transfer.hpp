// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Between the staggered faces and the cell centres, with one set of weights σ and its transpose, so what the
/// particles take from the fluid and what they give back balance exactly (docs/unresolved.md, "Coupling"):
///   to_cells  u_c,d = σ_low u_low,d + σ_high u_high,d             (a cell's two faces normal to d)
///   to_faces  X_f = σ_(L→f) X_L + σ_(R→f) X_R                    (the face's two cells along d)
/// σ = 1/2 for both faces of a cell, except where one face lies on a non-periodic boundary (its normal velocity is
/// the boundary's, not the fluid's to change): there the other face takes σ = 1 and the boundary face 0. Then
/// Σ_f X_f u_f = Σ_c X_c · u_c for any X (the transpose), which is the exchange balance. (A layout has at least 2
/// cells per axis: DMStag's stencil needs them.)
#include <Eigen/Core>
#include <petscvec.h>

#include <span>
#include <vector>

#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::unresolved {

class FaceCellTransfer {
 public:
  explicit FaceCellTransfer(const flow::StaggeredLayout& layout);
  ~FaceCellTransfer();
  FaceCellTransfer(const FaceCellTransfer&) = delete;
  FaceCellTransfer& operator=(const FaceCellTransfer&) = delete;

  /// σ of the low and the high face of cell m along axis d.
  [[nodiscard]] double low_weight(int d, PetscInt m) const;
  [[nodiscard]] double high_weight(int d, PetscInt m) const { return 1.0 - low_weight(d, m); }

  /// The cell-centred vector of a face field (velocity, pressure gradient) in every owned cell, owned-cell order
  /// (i + n_i (j + n_j k) from the rank's first cell). Collective.
  void to_cells(Vec faces, std::vector<Eigen::Vector3d>& cells) const;

  /// Face fields from owned-cell values: `scalar_faces` gets the scalar X_c spread to every face normal to each axis
  /// (a rate: the same cell value on the faces of all three directions), `vector_faces` component d of V_c on the
  /// faces normal to d. Boundary faces get 0. Collective.
  void to_faces(std::span<const double> scalar, std::span<const Eigen::Vector3d> vector, Vec scalar_faces, Vec vector_faces) const;

  /// The face fraction: the mean (ε_L + ε_R)/2 of the face's two cells on interior faces, 1 on boundary faces (fluid
  /// only at the boundary, so an inlet's velocity is the superficial one). Collective.
  void face_fraction(Vec cell_fraction, Vec face_fraction) const;

 private:
  const flow::StaggeredLayout& layout_;
  Vec cell_scratch_[4] = {nullptr, nullptr, nullptr, nullptr};
};

}  // namespace clumpflow::unresolved
