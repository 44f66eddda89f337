// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Gidaspow (1994, Multiphase Flow and Fluidization): the interphase momentum-exchange coefficient beta,
/// kg/(m^3 s) per unit mixture volume, Ergun (1952) in dense and Wen & Yu (1966) in dilute suspensions
/// (docs/theory.md §4.2-4.4; docs/drag_models.md "Gidaspow"). W = |u - v| is the interstitial slip, d the diameter:
///   eps <  0.8  Ergun:  beta = 150 (1 - eps)^2 mu / (eps d^2) + 1.75 (1 - eps) rho W / d
///   eps >= 0.8  Wen-Yu: beta = 3/4 C_d eps (1 - eps) rho W / d eps^-2.65,
///               C_d = 24/Re_s (1 + 0.15 Re_s^0.687) for Re_s <= 1000, else 0.44;  Re_s = eps Re, Re = rho d W / mu
/// Force on one particle of volume V_p: f = beta V_p / (1 - eps) (u - v). The switch is discontinuous (a jump of
/// about -38 % at eps = 0.8, Re = 100); at eps = 0.8 itself Wen-Yu applies (OpenFOAM GidaspowErgunWenYu; MFiX
/// DRAG_GIDASPOW takes Ergun there). beta / (1 - eps) is formed without dividing by 1 - eps, so it is finite at eps = 1,
/// and C_d Re_s is formed as 24 (1 + 0.15 Re_s^0.687), so W = 0 gives the finite viscous limit.
#include <Eigen/Core>

#include "clumpflow/drag/fluid.hpp"

namespace clumpflow::drag {

/// Gidaspow's switch: Ergun below, Wen-Yu from here on.
inline constexpr double kGidaspowSwitch = 0.8;

enum class GidaspowBranch { ergun, wen_yu };

struct MomentumExchange {
  double beta = 0.0;              ///< beta, kg/(m^3 s), per unit mixture volume
  double beta_per_solids = 0.0;   ///< beta / (1 - eps), kg/(m^3 s), per unit particle volume (finite at eps = 1)
  GidaspowBranch branch = GidaspowBranch::ergun;
  double reynolds = 0.0;          ///< Re = rho d W / mu (interstitial slip, not times eps)
  double drag_coefficient = 0.0;  ///< Wen-Yu C_d(eps Re) (0 on the Ergun branch and at W = 0)
};

/// Ergun's beta at any eps in (0, 1] (Gidaspow uses it below 0.8). Throws std::invalid_argument for bad fluid,
/// eps outside (0, 1], d not finite > 0 or W not finite >= 0 (as do the two below).
[[nodiscard]] MomentumExchange ergun_exchange(const FluidProperties& fluid, double void_fraction, double diameter,
                                              double slip_speed);

/// Wen & Yu's beta at any eps in (0, 1] (Gidaspow uses it from 0.8 on).
[[nodiscard]] MomentumExchange wen_yu_exchange(const FluidProperties& fluid, double void_fraction, double diameter,
                                               double slip_speed);

/// Gidaspow: Ergun for eps < 0.8, Wen-Yu for eps >= 0.8.
[[nodiscard]] MomentumExchange gidaspow_exchange(const FluidProperties& fluid, double void_fraction, double diameter,
                                                 double slip_speed);

struct ParticleExchangeForce {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< f = coefficient (u - v), N
  double coefficient = 0.0;                         ///< beta V_p / (1 - eps), kg/s
  MomentumExchange exchange;
};

/// Gidaspow's force on one particle of diameter d and volume V_p (> 0) at slip U = u - v (interstitial).
[[nodiscard]] ParticleExchangeForce gidaspow_particle_force(const FluidProperties& fluid, double diameter,
                                                            double particle_volume, const Eigen::Vector3d& slip_velocity,
                                                            double void_fraction);

}  // namespace clumpflow::drag
