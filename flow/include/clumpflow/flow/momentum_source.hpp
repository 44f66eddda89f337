// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief A momentum source of the fractional step (fractional_step.hpp), per unit mass: an explicit part added to
/// the right-hand side of the viscous solve, rhs += dt f, and a correction of the predicted velocity u* after that
/// solve and before the projection. The fluid core calls every source it holds in the order they were added.
#include <petscvec.h>

namespace clumpflow::flow {

class MomentumSource {
 public:
  virtual ~MomentumSource() = default;
  /// rhs += dt f for the step from `time` to `time + dt` (a face field on the layout's face DM).
  virtual void add_to_rhs(Vec rhs, double dt, double time) = 0;
  /// Corrects u* (the solution of the viscous solve) of the step from `time`; by default it leaves it alone.
  virtual void correct_prediction(Vec /*velocity*/, double /*dt*/, double /*time*/) {}
};

}  // namespace clumpflow::flow
