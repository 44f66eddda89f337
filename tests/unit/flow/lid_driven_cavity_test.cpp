// SPDX-License-Identifier: BSD-3-Clause
// Lid-driven cavity at Re = 100 against Ghia, Ghia & Shin (1982), Tables I and II (tests/support/lid_driven_cavity.hpp;
// Re = 1000 is the validation test tests/validation/lid_driven_cavity_validation.cpp). Tolerance: 0.01 U for the
// reference itself (a 129 x 129 second-order solution: at Re = 1000 its v minimum -0.5155 lies 0.012 from the
// spectral -0.5271 of Botella & Peyret 1998) plus 0.01 U for this 32 x 32 grid (the deviation falls from 0.019 to 0.002
// in u from 16 to 32 cells and stays at 0.008-0.009 in v from 32 to 64: the reference's share).
#include <gtest/gtest.h>

#include <cstdio>

#include "lid_driven_cavity.hpp"

TEST(LidDrivenCavity, CentreLineVelocitiesAtRe100MatchGhiaGhiaShin) {
  const auto result = clumpflow::test::run_cavity(32, 100.0, 0.5, 1e-5, 40.0);
  std::printf("cavity Re 100, 32 x 32: max |u - Ghia| %.4f, max |v - Ghia| %.4f (steady to %.1e per unit time at t = %.0f, %ld steps)\n",
              result.largest_u_deviation, result.largest_v_deviation, result.last_change, result.time, result.steps);
  EXPECT_LT(result.last_change, 1e-5);  // steady before max_time
  EXPECT_LT(result.largest_u_deviation, 0.02);
  EXPECT_LT(result.largest_v_deviation, 0.02);
}
