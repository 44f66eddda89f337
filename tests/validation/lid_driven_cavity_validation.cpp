// SPDX-License-Identifier: BSD-3-Clause
// Lid-driven cavity at Re = 1000 on 128 x 128 cells against Ghia, Ghia & Shin (1982), Tables I and II (label
// validation: 16 minutes on one core). Tolerance: 0.012 U for the reference itself (its v minimum -0.5155 lies 0.012
// from the spectral -0.5271 of Botella & Peyret 1998) plus 0.01 U for this grid (the deviation falls from 0.018 (u)
// and 0.020 (v) at 64 cells to 0.0030 and 0.0124 at 128; docs/validation.md).
#include <gtest/gtest.h>

#include <cstdio>

#include "lid_driven_cavity.hpp"

TEST(LidDrivenCavityValidation, CentreLineVelocitiesAtRe1000MatchGhiaGhiaShin) {
  const auto result = clumpflow::test::run_cavity(128, 1000.0, 0.5, 1e-5, 150.0);
  std::printf("cavity Re 1000, 128 x 128: max |u - Ghia| %.4f, max |v - Ghia| %.4f (steady to %.1e per unit time at t = %.0f, %ld steps)\n",
              result.largest_u_deviation, result.largest_v_deviation, result.last_change, result.time, result.steps);
  EXPECT_LT(result.last_change, 1e-5);
  EXPECT_LT(result.largest_u_deviation, 0.022);
  EXPECT_LT(result.largest_v_deviation, 0.022);
}
