// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Divergence and gradient of the MAC grid, matrix-free on DMStag vectors.
///   (D u)_c = sum_d (u_d,high - u_d,low) / dx_d                (cell centres)
///   (G p)_f = (p_+ - p_-) / delta_f at interior faces, 0 at boundary faces (normal velocity there
///             is prescribed, so the projection does not correct it)
/// Their product D G is the all-Neumann finite-volume Laplacian assembled by PressurePoisson
/// (the consistency the exact discrete projection rests on; tested).
#include <petscdmstag.h>

#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::flow {

class MacOperators {
 public:
  explicit MacOperators(const StaggeredLayout& layout) : layout_(layout) {}

  /// cells = D faces
  void divergence(Vec faces, Vec cells) const;
  /// faces = G cells (boundary faces set to 0)
  void gradient(Vec cells, Vec faces) const;

 private:
  const StaggeredLayout& layout_;
};

}  // namespace clumpflow::flow
