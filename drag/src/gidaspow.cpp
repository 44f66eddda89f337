// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/drag/gidaspow.hpp"

#include <cmath>

#include "clumpflow/drag/argument_checks.hpp"

namespace clumpflow::drag {
namespace {

void check_exchange_arguments(const char* function, const FluidProperties& fluid, double void_fraction, double diameter,
                              double slip_speed) {
  check_fluid(function, fluid);
  require_open_closed_unit_interval(function, "void fraction eps", void_fraction);
  require_positive(function, "diameter d", diameter);
  require_non_negative(function, "slip speed |u - v|", slip_speed);
}

MomentumExchange ergun_unchecked(const FluidProperties& fluid, double eps, double d, double slip) {
  const double mu = fluid.density * fluid.kinematic_viscosity;
  MomentumExchange result;
  result.branch = GidaspowBranch::ergun;
  result.reynolds = slip * d / fluid.kinematic_viscosity;  // Re = rho d |u - v| / mu
  // Ergun 1952 as beta (Gidaspow 1994; MFiX DRAG_GIDASPOW): beta/(1 - eps) = 150 (1 - eps) mu/(eps d^2) + 1.75 rho W/d
  result.beta_per_solids = 150.0 * (1.0 - eps) * mu / (eps * d * d) + 1.75 * fluid.density * slip / d;
  result.beta = (1.0 - eps) * result.beta_per_solids;
  return result;
}

MomentumExchange wen_yu_unchecked(const FluidProperties& fluid, double eps, double d, double slip) {
  const double mu = fluid.density * fluid.kinematic_viscosity;
  MomentumExchange result;
  result.branch = GidaspowBranch::wen_yu;
  result.reynolds = slip * d / fluid.kinematic_viscosity;
  const double re_s = eps * result.reynolds;  // Wen & Yu 1966: C_d at eps Re (docs/theory.md §4.2)
  // C_d Re_s: Schiller-Naumann 24 (1 + 0.15 Re_s^0.687) up to Re_s = 1000 (as schiller_naumann_cd), 0.44 Re_s above.
  const double cd_re = re_s <= 1000.0 ? 24.0 * (1.0 + 0.15 * std::pow(re_s, 0.687)) : 0.44 * re_s;
  result.drag_coefficient = re_s > 0.0 ? cd_re / re_s : 0.0;
  // beta/(1 - eps) = 3/4 C_d eps rho W / d eps^-2.65 = 3/4 (C_d Re_s) mu / d^2 eps^-2.65 (Wen & Yu 1966; eps rho W/d = Re_s mu/d^2)
  result.beta_per_solids = 0.75 * cd_re * mu / (d * d) * std::pow(eps, -2.65);
  result.beta = (1.0 - eps) * result.beta_per_solids;
  return result;
}

}  // namespace

MomentumExchange ergun_exchange(const FluidProperties& fluid, double void_fraction, double diameter, double slip_speed) {
  check_exchange_arguments("ergun", fluid, void_fraction, diameter, slip_speed);
  return ergun_unchecked(fluid, void_fraction, diameter, slip_speed);
}

MomentumExchange wen_yu_exchange(const FluidProperties& fluid, double void_fraction, double diameter, double slip_speed) {
  check_exchange_arguments("wen-yu", fluid, void_fraction, diameter, slip_speed);
  return wen_yu_unchecked(fluid, void_fraction, diameter, slip_speed);
}

MomentumExchange gidaspow_exchange(const FluidProperties& fluid, double void_fraction, double diameter, double slip_speed) {
  check_exchange_arguments("gidaspow", fluid, void_fraction, diameter, slip_speed);
  // Gidaspow 1994: Ergun below eps = 0.8, Wen-Yu from 0.8 on (the switch of OpenFOAM's GidaspowErgunWenYu)
  return void_fraction < kGidaspowSwitch ? ergun_unchecked(fluid, void_fraction, diameter, slip_speed)
                                         : wen_yu_unchecked(fluid, void_fraction, diameter, slip_speed);
}

ParticleExchangeForce gidaspow_particle_force(const FluidProperties& fluid, double diameter, double particle_volume,
                                              const Eigen::Vector3d& slip_velocity, double void_fraction) {
  constexpr auto function = "gidaspow_particle_force";
  require_positive(function, "particle volume V_p", particle_volume);
  for (int axis = 0; axis < 3; ++axis) require_finite(function, "slip velocity component", slip_velocity[axis]);
  ParticleExchangeForce result;
  result.exchange = gidaspow_exchange(fluid, void_fraction, diameter, slip_velocity.norm());
  result.coefficient = result.exchange.beta_per_solids * particle_volume;  // beta V_p / (1 - eps) (Gidaspow 1994)
  result.force = result.coefficient * slip_velocity;
  return result;
}

}  // namespace clumpflow::drag
