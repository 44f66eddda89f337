// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The face coefficient ε of the variable-coefficient pressure Poisson equation D ε G p = f
/// (pressure_poisson.hpp) on every level of its multigrid (cell_multigrid.hpp). On the fine level ε is read from a
/// face vector of the layout; a coarse face's ε is the area-weighted mean of the fine faces that make it up (the up
/// to 2 × 2 fine faces in its plane): A_F ε_F = Σ A_f ε_f, so the coarse face conducts what its fine faces conduct
/// in parallel and a constant ε stays that constant. Rediscretising with it suits a coefficient smooth on the grid
/// scale, as the fluid fraction of unresolved CFD-DEM is (a kernel-smoothed field in about [0.35, 1]); for jumps of
/// orders of magnitude coarse operators need operator-dependent transfers (Alcouffe, Brandt, Dendy & Painter, SIAM
/// J. Sci. Stat. Comput. 2, 1981), which -<prefix>multigrid algebraic (GAMG, Galerkin) gives.
/// Level by level: each level's owned faces (level_faces.hpp) form a distributed Vec, the restriction is a sparse
/// matrix R_l built once (rows the coarse owned faces, entries A_f / Σ A_f) applied to the finer level's Vec, and each
/// rank's box (the high faces of its last cells too, whose owners may be other ranks) is gathered by a VecScatter.
#include <petscmat.h>
#include <petscvec.h>

#include <vector>

#include "clumpflow/flow/cell_multigrid.hpp"
#include "clumpflow/flow/level_faces.hpp"
#include "clumpflow/flow/pressure_boundaries.hpp"
#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::flow {

class FaceCoefficientLevels {
 public:
  /// `levels`: level 0 the layout's fine cells (fine_cell_level), then each coarser one (CellMultigrid::level).
  FaceCoefficientLevels(const StaggeredLayout& layout, std::vector<CellLevel> levels, const PressureBoundaries& boundaries);
  ~FaceCoefficientLevels();
  FaceCoefficientLevels(const FaceCoefficientLevels&) = delete;
  FaceCoefficientLevels& operator=(const FaceCoefficientLevels&) = delete;

  /// Reads ε from `face_coefficient` (a global vector of layout.face_dm(), ε in each face's normal-velocity slot) and
  /// restricts it to every level. Collective. Throws std::invalid_argument on every rank, naming a face, if ε is not
  /// finite and > 0 on an interior face or a Dirichlet boundary face; Neumann boundary faces carry no flux, their
  /// values are not read. A refused ε leaves the values of level(l) as they were.
  void update(Vec face_coefficient);

  [[nodiscard]] std::size_t levels() const { return levels_.size(); }
  [[nodiscard]] const CellLevel& cell_level(std::size_t l) const { return levels_[l]; }
  /// ε on the faces of this rank's cells of level l (its box; 1 everywhere before the first update).
  [[nodiscard]] const LevelFaceField& level(std::size_t l) const { return fields_[l]; }

 private:
  void read_fine(Vec face_coefficient);

  const StaggeredLayout& layout_;
  std::vector<CellLevel> levels_;
  PressureBoundaries boundaries_;
  std::vector<LevelFaces> faces_;
  std::vector<LevelFaceField> fields_;
  std::vector<Vec> owned_;               ///< per level, ε on the owned faces
  std::vector<Mat> restrictions_;        ///< restrictions_[l - 1]: level l - 1 to level l
  std::vector<VecScatter> box_gathers_;  ///< per level, owned faces to this rank's box
  std::vector<Vec> boxes_;               ///< per level, this rank's box (sequential)
};

}  // namespace clumpflow::flow
