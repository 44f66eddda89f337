#pragma once
/// @brief The time step of a resolved run: the free-stream CFL limit, capped by a viscous-number limit.
/// The viscous term is implicit (Crank-Nicolson), so the cap is not for stability: with nu dt/h^2 >> 1 the
/// marker forcing carried into the implicit solve is spread away from the markers each step, and the steady
/// state is approached over ever more steps (broadside spheroid, Re 0.1, D/h 8: at nu dt/h^2 = 8 c_D settles to
/// 1e-5 by t = 10; at 16 it is still 0.14 % low at t = 19, at 32 0.4 % low at t = 30; docs/ibm.md).
#include <string_view>

namespace clumpflow::ibm {

struct TimeStep {
  double dt = 0.0;              ///< d_V/U
  double viscous_number = 0.0;  ///< nu dt / h^2
  bool viscous_limited = false; ///< the viscous-number cap, not the CFL number, set dt
};

/// dt = min(cfl h / speed, viscous_number_max h^2 / nu).
[[nodiscard]] TimeStep choose_time_step(double cfl, double viscous_number_max, double spacing, double speed, double kinematic_viscosity);

[[nodiscard]] constexpr std::string_view limit_name(const TimeStep& step) { return step.viscous_limited ? "viscous_number" : "cfl"; }

}  // namespace clumpflow::ibm
