// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The time step of a run: the CFL limit at a reference speed, capped by a viscous-number limit.
/// The viscous term is implicit (Crank-Nicolson), so the cap is not for stability but for the accuracy of
/// momentum sources carried into the implicit solve: with nu dt/h^2 >> 1 they are spread away from where they
/// act each step and a steady state is approached ever more slowly (measured in docs/ibm.md, time step).
#include <string_view>

namespace clumpflow::flow {

struct TimeStep {
  double dt = 0.0;              ///< in the time unit of speed and spacing
  double viscous_number = 0.0;  ///< nu dt / h^2
  double cfl = 0.0;             ///< U dt / h (below the scene's when the cap sets dt)
  bool viscous_limited = false; ///< the viscous-number cap, not the CFL number, set dt
};

/// dt = min(cfl h / speed, viscous_number_max h^2 / nu).
[[nodiscard]] TimeStep choose_time_step(double cfl, double viscous_number_max, double spacing, double speed, double kinematic_viscosity);

[[nodiscard]] constexpr std::string_view limit_name(const TimeStep& step) { return step.viscous_limited ? "viscous_number" : "cfl"; }

}  // namespace clumpflow::flow
