// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/flow/time_step.hpp"

#include <algorithm>

namespace clumpflow::flow {

TimeStep choose_time_step(double cfl, double viscous_number_max, double spacing, double speed, double kinematic_viscosity) {
  const double convective = cfl * spacing / speed;                                        // U dt / h = cfl
  const double viscous = viscous_number_max * spacing * spacing / kinematic_viscosity;  // nu dt / h^2 = cap
  TimeStep step;
  step.dt = std::min(convective, viscous);
  step.viscous_limited = viscous < convective;
  step.viscous_number = kinematic_viscosity * step.dt / (spacing * spacing);
  step.cfl = speed * step.dt / spacing;
  return step;
}

}  // namespace clumpflow::flow
