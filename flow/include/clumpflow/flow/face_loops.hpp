// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Loops over the owned faces of one direction and index helpers shared by the momentum operators.
#include <array>

#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::flow {

using Index3 = std::array<PetscInt, 3>;

/// Calls body(index) for every owned face normal to axis d (the rank owning the closing face includes it).
template <class Body>
void for_each_owned_face(const StaggeredLayout& layout, int d, Body&& body) {
  const auto& o = layout.owned();
  Index3 end{};
  for (std::size_t a = 0; a < 3; ++a) end[a] = o.begin[a] + o.count[a] + (static_cast<int>(a) == d ? o.extra[a] : 0);
  for (PetscInt k = o.begin[2]; k < end[2]; ++k)
    for (PetscInt j = o.begin[1]; j < end[1]; ++j)
      for (PetscInt i = o.begin[0]; i < end[0]; ++i) body(Index3{i, j, k});
}

/// Calls body(index) for every owned cell.
template <class Body>
void for_each_owned_cell(const StaggeredLayout& layout, Body&& body) {
  const auto& o = layout.owned();
  for (PetscInt k = o.begin[2]; k < o.begin[2] + o.count[2]; ++k)
    for (PetscInt j = o.begin[1]; j < o.begin[1] + o.count[1]; ++j)
      for (PetscInt i = o.begin[0]; i < o.begin[0] + o.count[0]; ++i) body(Index3{i, j, k});
}

/// The index moved by `step` along axis a.
[[nodiscard]] inline Index3 shifted(Index3 index, int a, PetscInt step) {
  index[static_cast<std::size_t>(a)] += step;
  return index;
}

/// True for the faces normal to d that lie on the domain boundary (none on a periodic axis).
[[nodiscard]] inline bool is_boundary_face(const StaggeredLayout& layout, int d, const Index3& index) {
  if (layout.periodic(d)) return false;
  const PetscInt along = index[static_cast<std::size_t>(d)];
  return along == 0 || along == layout.cells(d);
}

/// Calls body(d, side, index) for every owned face on the box's boundary (side 0: the low face of axis d, 1: the
/// high), axis by axis in the order of for_each_owned_face.
template <class Body>
void for_each_owned_boundary_face(const StaggeredLayout& layout, Body&& body) {
  for (int d = 0; d < 3; ++d) {
    if (layout.periodic(d)) continue;
    for_each_owned_face(layout, d, [&](const Index3& f) {
      if (is_boundary_face(layout, d, f)) body(d, f[static_cast<std::size_t>(d)] == 0 ? 0 : 1, f);
    });
  }
}

}  // namespace clumpflow::flow
