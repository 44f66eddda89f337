// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief A momentum source of the fractional step (fractional_step.hpp), per unit mass: an explicit part added to
/// the right-hand side of the viscous solve, rhs += dt f, and a correction of the predicted velocity u* after that
/// solve and before the projection. The fluid core calls every source it holds in the order they were added.
/// A source whose correction is backward Euler in the velocity, u* <- (u* + dt b) / (1 + dt a) with a rate a >= 0 per
/// face, reports a (implicit_rate): the projection then corrects the velocity by G phi / (1 + dt a) and solves
/// D (1 + dt a)^-1 G phi = D u*, so that the new pressure is the one the implicit term would have met
/// (projection.hpp, set_correction_scale).
#include <petscvec.h>

namespace clumpflow::flow {

class MomentumSource {
 public:
  virtual ~MomentumSource() = default;
  /// rhs += dt f for the step from `time` to `time + dt` (a face field on the layout's face DM).
  virtual void add_to_rhs(Vec rhs, double dt, double time) = 0;
  /// Corrects u* (the solution of the viscous solve) of the step from `time`; by default it leaves it alone.
  virtual void correct_prediction(Vec /*velocity*/, double /*dt*/, double /*time*/) {}
  /// The rate a (1/s, face DM, >= 0) of a correction u* <- (u* + dt b) / (1 + dt a) for the step that
  /// correct_prediction just corrected, or nullptr (the default: the correction does not depend on u* that way).
  [[nodiscard]] virtual Vec implicit_rate() const { return nullptr; }
};

}  // namespace clumpflow::flow
