// SPDX-License-Identifier: BSD-3-Clause
// The time step is the smaller of the free-stream CFL limit and the viscous-number cap (time_step.hpp).
#include "clumpflow/flow/time_step.hpp"

#include <gtest/gtest.h>

using clumpflow::flow::choose_time_step;

// Re 100, h = d_V/16, CFL 0.4: dt = 0.4/16 = 0.025, nu dt/h^2 = 0.01 * 0.025 * 256 = 0.064 (the PetIBM grid's)
TEST(IbmTimeStep, TheCflLimitSetsDtAtModerateReynoldsNumbers) {
  const auto step = choose_time_step(0.4, 8.0, 1.0 / 16.0, 1.0, 0.01);
  EXPECT_DOUBLE_EQ(step.dt, 0.025);
  EXPECT_DOUBLE_EQ(step.viscous_number, 0.064);
  EXPECT_DOUBLE_EQ(step.cfl, 0.4);
  EXPECT_FALSE(step.viscous_limited);
  EXPECT_EQ(limit_name(step), "cfl");
}

// Re 0.1, h = d_V/8: CFL 0.4 would give dt 0.05 (nu dt/h^2 = 32); the cap 8 gives 8 h^2/nu = 8/640 = 0.0125
TEST(IbmTimeStep, TheViscousCapSetsDtInStokesFlow) {
  const auto step = choose_time_step(0.4, 8.0, 1.0 / 8.0, 1.0, 10.0);
  EXPECT_DOUBLE_EQ(step.dt, 0.0125);
  EXPECT_DOUBLE_EQ(step.viscous_number, 8.0);
  EXPECT_DOUBLE_EQ(step.cfl, 0.1);
  EXPECT_TRUE(step.viscous_limited);
  EXPECT_EQ(limit_name(step), "viscous_number");
}
