// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/flow/flow_boundaries.hpp"

#include <cmath>
#include <stdexcept>

namespace clumpflow::flow {

FlowBoundaries FlowBoundaries::stream(double speed, bool periodic_lateral) {
  FlowBoundaries b;
  b.face[0] = {FlowBoundary::uniform_inflow, FlowBoundary::convective_outflow};
  if (periodic_lateral) b.face[1] = b.face[2] = {FlowBoundary::periodic, FlowBoundary::periodic};
  b.inflow_speed = speed;
  return b;
}

void FlowBoundaries::validate() const {
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const auto b = at(axis, side);
      if (b == FlowBoundary::uniform_inflow && !(axis == 0 && side == 0)) throw std::invalid_argument("inflow must be the x-low face");
      if (b == FlowBoundary::convective_outflow && !(axis == 0 && side == 1)) throw std::invalid_argument("outflow must be the x-high face");
    }
  for (int axis = 0; axis < 3; ++axis) {
    if ((at(axis, 0) == FlowBoundary::periodic) != (at(axis, 1) == FlowBoundary::periodic)) {
      throw std::invalid_argument("a periodic side needs a periodic side opposite it");
    }
  }
  if (!std::isfinite(inflow_speed)) throw std::invalid_argument("inflow speed must be finite");
  if (at(0, 0) == FlowBoundary::uniform_inflow && !(inflow_speed > 0.0)) throw std::invalid_argument("inflow speed must be > 0");
  if ((at(0, 0) == FlowBoundary::uniform_inflow) != (at(0, 1) == FlowBoundary::convective_outflow)) {
    throw std::invalid_argument("an inflow needs an outflow opposite it, and the reverse");
  }
}

}  // namespace clumpflow::flow
