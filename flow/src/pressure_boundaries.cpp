// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/flow/pressure_boundaries.hpp"

namespace clumpflow::flow {

bool PressureBoundaries::all_neumann() const {
  for (const auto& axis : face)
    for (const auto side : axis)
      if (side != PressureBoundary::neumann) return false;
  return true;
}

}  // namespace clumpflow::flow
