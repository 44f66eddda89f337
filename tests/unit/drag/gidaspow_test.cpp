// SPDX-License-Identifier: BSD-3-Clause
// Gidaspow (1994): Ergun (1952) below eps = 0.8, Wen & Yu (1966) from 0.8 on (docs/drag_models.md "Gidaspow").
// Checked against Ergun's packed-bed pressure drop, the Schiller-Naumann sphere as eps -> 1, and the two branches'
// values at the switch. Hand values: the printed formulas in 30-digit mpmath (and by hand where the numbers are round);
// 1e-12 relative covers double rounding of a handful of operations and one pow.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "clumpflow/drag/gidaspow.hpp"
#include "clumpflow/drag/sphere_drag.hpp"

namespace clumpflow::drag {
namespace {

constexpr double kHandTolerance = 1e-12;
const FluidProperties kWater{1000.0, 1e-6};  // mu = 1e-3 Pa s
const FluidProperties kAir{1.2, 1.5e-5};     // mu = 1.8e-5 Pa s

double relative_difference(double value, double reference) { return std::abs(value - reference) / std::abs(reference); }

// A packed bed (v = 0) at superficial velocity U has the interstitial slip u = U/eps; the fluid's momentum balance
// -eps dp/dz = beta u gives -dp/dz = beta U / eps^2, which must be Ergun's
//   -dp/dz = 150 mu (1 - eps)^2 U / (eps^3 d^2) + 1.75 rho (1 - eps) U^2 / (eps^3 d).
double ergun_pressure_gradient(const FluidProperties& fluid, double eps, double d, double superficial) {
  const double beta = gidaspow_exchange(fluid, eps, d, superficial / eps).beta;
  return beta * superficial / (eps * eps);
}

TEST(Gidaspow, DenseBranchIsErgunsPackedBedPressureDrop) {
  // Water, d = 1 mm, eps = 0.4, U = 0.01 m/s: 150e-3 * 0.36 * 0.01 / (0.064 * 1e-6) = 8437.5 Pa/m (viscous) and
  // 1.75 * 1000 * 0.6 * 1e-4 / (0.064 * 1e-3) = 1640.625 Pa/m (inertial): 10078.125 Pa/m.
  // (beta = 150 * 0.36 * 1e-3 / (0.4 * 1e-6) + 1.75 * 0.6 * 1000 * 0.025 / 1e-3 = 135000 + 26250 = 161250.)
  EXPECT_LT(relative_difference(ergun_pressure_gradient(kWater, 0.4, 1e-3, 0.01), 10078.125), kHandTolerance);
  EXPECT_LT(relative_difference(gidaspow_exchange(kWater, 0.4, 1e-3, 0.025).beta, 161250.0), kHandTolerance);
  // Air, d = 2 mm, eps = 0.5, U = 0.1 m/s: 150 * 1.8e-5 * 0.25 * 0.1 / (0.125 * 4e-6) = 135 Pa/m and
  // 1.75 * 1.2 * 0.5 * 0.01 / (0.125 * 2e-3) = 42 Pa/m: 177 Pa/m.
  EXPECT_LT(relative_difference(ergun_pressure_gradient(kAir, 0.5, 2e-3, 0.1), 177.0), kHandTolerance);
  // Water, d = 0.5 mm, eps = 0.7, U = 0.05 m/s: 150e-3 * 0.09 * 0.05 / (0.343 * 2.5e-7) = 7871.7201166180758 and
  // 1.75 * 1000 * 0.3 * 0.0025 / (0.343 * 5e-4) = 7653.0612244897959: 15524.781341107872 Pa/m (mpmath).
  EXPECT_LT(relative_difference(ergun_pressure_gradient(kWater, 0.7, 5e-4, 0.05), 15524.781341107872), kHandTolerance);
  const auto dense = gidaspow_exchange(kWater, 0.7, 5e-4, 0.05 / 0.7);
  EXPECT_EQ(dense.branch, GidaspowBranch::ergun);
  EXPECT_EQ(dense.drag_coefficient, 0.0);
  EXPECT_LT(relative_difference(dense.beta_per_solids * 0.3, dense.beta), 1e-15);
}

TEST(Gidaspow, DiluteLimitIsTheSchillerNaumannSphere) {
  // eps = 1: f = beta V_p/(1 - eps) U = 3/4 C_d rho |U| U (pi d^3/6) / d = (pi/8) C_d rho d^2 |U| U, the isolated
  // sphere with Schiller-Naumann at Re = 100 (water, d = 1 mm, |U| = 0.1 m/s): C_d = 1.0917310910948730,
  // f = 4.2872179693490278e-6 N (mpmath). The reference is computed from schiller_naumann_cd here.
  const double d = 1e-3;
  const double volume = std::numbers::pi * d * d * d / 6.0;
  const Eigen::Vector3d slip(0.0, 0.06, -0.08);  // |U| = 0.1
  const double re = 0.1 * d / kWater.kinematic_viscosity;
  const double sphere = schiller_naumann_cd(re) * 0.5 * kWater.density * 0.1 * std::numbers::pi / 4.0 * d * d;  // F/|U|
  const auto dilute = gidaspow_particle_force(kWater, d, volume, slip, 1.0);
  EXPECT_EQ(dilute.exchange.branch, GidaspowBranch::wen_yu);
  EXPECT_EQ(dilute.exchange.beta, 0.0);  // no particles per unit volume, but a finite force per particle
  EXPECT_LT(relative_difference(dilute.coefficient, sphere), kHandTolerance);
  EXPECT_LT(relative_difference(dilute.coefficient, 4.2872179693490278e-5), kHandTolerance);
  EXPECT_LT(relative_difference(dilute.force.z(), -0.08 * 4.2872179693490278e-5), kHandTolerance);
  EXPECT_LT(relative_difference(dilute.exchange.drag_coefficient, 1.0917310910948730), kHandTolerance);
  // Approaching 1: d ln f / d eps at eps = 1 is 0.687 * 0.15 Re^0.687 / (1 + 0.15 Re^0.687) - 2.65 = -2.114, so at
  // eps = 1 - 1e-6 the force is larger by about 2.114e-6; mpmath: 2.1140295337754559e-6. The ratio of two doubles
  // good to a few ulps each is good to ~1e-15 absolute.
  const auto near = gidaspow_particle_force(kWater, d, volume, slip, 1.0 - 1e-6);
  EXPECT_NEAR(near.coefficient / sphere - 1.0, 2.1140295337754559e-6, 1e-13);
  // Above Re_s = 1000 the Newton constant 0.44: eps = 0.9, |U| = 2 m/s, Re_s = 1800: beta = 78531.482305045684.
  const auto capped = wen_yu_exchange(kWater, 0.9, d, 2.0);
  EXPECT_EQ(capped.drag_coefficient, 0.44);
  EXPECT_LT(relative_difference(capped.beta, 78531.482305045684), kHandTolerance);
  // eps = 0.95, |U| = 0.01 m/s, Re_s = 9.5: C_d = 4.3057216324451441, beta = 1757.2488508819191.
  const auto slow = gidaspow_exchange(kWater, 0.95, d, 0.01);
  EXPECT_LT(relative_difference(slow.drag_coefficient, 4.3057216324451441), kHandTolerance);
  EXPECT_LT(relative_difference(slow.beta, 1757.2488508819191), kHandTolerance);
}

TEST(Gidaspow, DocumentedJumpAtTheSwitch) {
  // Water, d = 1 mm, slip 0.1 m/s (Re = 100, eps Re = 80) at eps = 0.8:
  //   Ergun:  150 * 0.04 * 1e-3 / (0.8 * 1e-6) + 1.75 * 0.2 * 1000 * 0.1 / 1e-3 = 7500 + 35000 = 42500
  //   Wen-Yu: C_d = 0.3 (1 + 0.15 * 80^0.687) = 1.2133460078185157, beta = 0.75 C_d 0.8 * 0.2 * 1e5 * 0.8^-2.65
  //           = 26301.313994425716 (mpmath): 38 % below Ergun. Gidaspow switches to Wen-Yu at 0.8 itself.
  const double below = std::nextafter(0.8, 0.0);
  const auto dense = gidaspow_exchange(kWater, below, 1e-3, 0.1);
  const auto dilute = gidaspow_exchange(kWater, 0.8, 1e-3, 0.1);
  EXPECT_EQ(dense.branch, GidaspowBranch::ergun);
  EXPECT_EQ(dilute.branch, GidaspowBranch::wen_yu);
  EXPECT_LT(relative_difference(dense.beta, 42500.0), 1e-12);  // one ulp below 0.8 moves beta by ~1e-16
  EXPECT_LT(relative_difference(ergun_exchange(kWater, 0.8, 1e-3, 0.1).beta, 42500.0), kHandTolerance);
  EXPECT_LT(relative_difference(dilute.beta, 26301.313994425716), kHandTolerance);
  EXPECT_LT(relative_difference(dilute.drag_coefficient, 1.2133460078185157), kHandTolerance);
  EXPECT_LT(relative_difference(wen_yu_exchange(kWater, below, 1e-3, 0.1).beta, 26301.313994425716), 1e-12);
}

TEST(Gidaspow, ViscousLimitAtZeroSlipIsFinite) {
  // W = 0: Ergun 150 (1 - eps)^2 mu/(eps d^2); Wen-Yu 3/4 * 24 mu (1 - eps)/d^2 eps^-2.65 = 18 mu (1 - eps) eps^-2.65/d^2.
  EXPECT_LT(relative_difference(gidaspow_exchange(kWater, 0.5, 1e-3, 0.0).beta, 150.0 * 0.25 * 1e-3 / (0.5 * 1e-6)), kHandTolerance);
  EXPECT_LT(relative_difference(gidaspow_exchange(kWater, 0.9, 1e-3, 0.0).beta, 18.0 * 1e-3 * 0.1 * std::pow(0.9, -2.65) / 1e-6),
            kHandTolerance);
  EXPECT_EQ(gidaspow_particle_force(kWater, 1e-3, 1e-9, Eigen::Vector3d::Zero(), 0.9).force, Eigen::Vector3d::Zero());
}

TEST(Gidaspow, RejectsBadArguments) {
  for (double eps : {0.0, -0.1, 1.0 + 1e-12, std::nan(""), HUGE_VAL}) {
    EXPECT_THROW((void)gidaspow_exchange(kWater, eps, 1e-3, 0.1), std::invalid_argument) << eps;
  }
  EXPECT_THROW((void)gidaspow_exchange(kWater, 0.5, 0.0, 0.1), std::invalid_argument);
  EXPECT_THROW((void)gidaspow_exchange(kWater, 0.5, 1e-3, -0.1), std::invalid_argument);
  EXPECT_THROW((void)ergun_exchange(FluidProperties{0.0, 1e-6}, 0.5, 1e-3, 0.1), std::invalid_argument);
  EXPECT_THROW((void)gidaspow_particle_force(kWater, 1e-3, 0.0, Eigen::Vector3d::UnitX(), 0.5), std::invalid_argument);
  EXPECT_THROW((void)gidaspow_particle_force(kWater, 1e-3, 1e-9, Eigen::Vector3d(std::nan(""), 0, 0), 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace clumpflow::drag
