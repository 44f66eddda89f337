// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The boundary condition of the pressure Poisson equation on each of the six faces of the box: no flux
/// (Neumann) or p = 0 on the face, half a cell from the last centre (Dirichlet).
#include <array>

namespace clumpflow::flow {

enum class PressureBoundary { neumann, dirichlet_zero };

struct PressureBoundaries {
  /// Per axis, the low and high face: [axis][0 = low, 1 = high].
  std::array<std::array<PressureBoundary, 2>, 3> face{{{PressureBoundary::neumann, PressureBoundary::neumann},
                                                       {PressureBoundary::neumann, PressureBoundary::neumann},
                                                       {PressureBoundary::neumann, PressureBoundary::neumann}}};
  [[nodiscard]] bool all_neumann() const;
};

}  // namespace clumpflow::flow
