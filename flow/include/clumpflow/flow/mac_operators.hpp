// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Divergence and gradient of the MAC grid, matrix-free on DMStag vectors.
///   (D u)_c = sum_d (u_d,high - u_d,low) / dx_d                (cell centres)
///   (G p)_f = (p_+ - p_-) / delta_f at interior faces, 0 at boundary faces where the normal velocity is
///             prescribed (so the projection does not correct it), and (0 - p_c)/(w/2) outward at a face where
///             p = 0 (a pressure outlet: the ghost value half a cell from the last centre)
/// Their product D G is the finite-volume Laplacian assembled by PressurePoisson with the same boundaries
/// (the consistency the exact discrete projection rests on; tested).
#include <petscdmstag.h>

#include "clumpflow/flow/pressure_boundaries.hpp"
#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::flow {

class MacOperators {
 public:
  explicit MacOperators(const StaggeredLayout& layout, const PressureBoundaries& boundaries = {}) : layout_(layout), boundaries_(boundaries) {}

  /// cells = D faces
  void divergence(Vec faces, Vec cells) const;
  /// faces = G cells (boundary faces 0, except where p = 0 on the face: there (0 - p_c)/(w/2) outward)
  void gradient(Vec cells, Vec faces) const;

 private:
  const StaggeredLayout& layout_;
  PressureBoundaries boundaries_;
};

}  // namespace clumpflow::flow
