// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/flow/mac_operators.hpp"

#include "clumpflow/flow/stag_arrays.hpp"

namespace clumpflow::flow {

void MacOperators::divergence(Vec faces, Vec cells) const {
  const StagArrayRead u_array(layout_.face_dm(), faces);
  const StagArrayWrite d_array(layout_.cell_dm(), cells);
  const auto u = u_array.get();
  const auto div = d_array.get();
  const auto& owned = layout_.owned();
  const PetscInt sx = layout_.face_slot(0), sy = layout_.face_slot(1), sz = layout_.face_slot(2), sc = layout_.cell_slot();
  for (PetscInt k = owned.begin[2]; k < owned.begin[2] + owned.count[2]; ++k)
    for (PetscInt j = owned.begin[1]; j < owned.begin[1] + owned.count[1]; ++j)
      for (PetscInt i = owned.begin[0]; i < owned.begin[0] + owned.count[0]; ++i) {
        // the high face of cell i is the low face of cell i + 1 (a ghost, the closing boundary face, or on a
        // periodic axis the periodic ghost of face 0)
        div[k][j][i][sc] = (u[k][j][i + 1][sx] - u[k][j][i][sx]) / layout_.cell_width(0, i) +
                           (u[k][j + 1][i][sy] - u[k][j][i][sy]) / layout_.cell_width(1, j) +
                           (u[k + 1][j][i][sz] - u[k][j][i][sz]) / layout_.cell_width(2, k);
      }
}

void MacOperators::gradient(Vec cells, Vec faces) const {
  const StagArrayRead p_array(layout_.cell_dm(), cells);
  const StagArrayWrite g_array(layout_.face_dm(), faces);
  const auto p = p_array.get();
  const auto g = g_array.get();
  const auto& owned = layout_.owned();
  const PetscInt sc = layout_.cell_slot();
  for (int d = 0; d < 3; ++d) {
    const PetscInt slot = layout_.face_slot(d);
    // faces normal to d run one further along d on the rank owning the closing face
    std::array<PetscInt, 3> end{};
    for (int a = 0; a < 3; ++a) {
      end[static_cast<std::size_t>(a)] = owned.begin[static_cast<std::size_t>(a)] + owned.count[static_cast<std::size_t>(a)] +
                                         (a == d ? owned.extra[static_cast<std::size_t>(a)] : 0);
    }
    for (PetscInt k = owned.begin[2]; k < end[2]; ++k)
      for (PetscInt j = owned.begin[1]; j < end[1]; ++j)
        for (PetscInt i = owned.begin[0]; i < end[0]; ++i) {
          const PetscInt index = d == 0 ? i : d == 1 ? j : k;
          if (!layout_.periodic(d) && (index == 0 || index == layout_.cells(d))) {
            const bool high = index != 0;
            g[k][j][i][slot] = 0.0;
            if (boundaries_.face[static_cast<std::size_t>(d)][high ? 1 : 0] == PressureBoundary::dirichlet_zero) {
              // p = 0 on the face, half a cell from the centre of the cell inside
              const PetscInt di = d == 0 && high, dj = d == 1 && high, dk = d == 2 && high;
              const double p_inside = p[k - dk][j - dj][i - di][sc];
              const double half = 0.5 * layout_.cell_width(d, high ? index - 1 : 0);
              g[k][j][i][slot] = high ? (0.0 - p_inside) / half : (p_inside - 0.0) / half;
            }
            continue;
          }
          const PetscInt di = d == 0, dj = d == 1, dk = d == 2;
          const double delta = layout_.centre_spacing(d, index);  // across the ends of a periodic axis: to the image
          g[k][j][i][slot] = (p[k][j][i][sc] - p[k - dk][j - dj][i - di][sc]) / delta;
        }
  }
}

}  // namespace clumpflow::flow
