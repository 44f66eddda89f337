// SPDX-License-Identifier: BSD-3-Clause
// ProgressReporter: the line shows step, time, the rate done/elapsed and ETA = steps left / rate.
#include <gtest/gtest.h>

#include <sstream>

#include "clumpflow/core/progress.hpp"

namespace clumpflow {
namespace {

TEST(Progress, LineShowsRateAndTimeLeft) {
  std::ostringstream out;
  const ProgressReporter progress(out, "dem", 1.0, 1000, 5000);
  // 1000 steps done since the start (step 1000 -> 2000) in 4 s: 250 steps/s; 3000 steps left: 12 s
  EXPECT_EQ(progress.line(2000, 0.002, 4.0), "dem: step 2000/5000 (40.0 %), t = 0.002 s, 250 steps/s, ETA 12.0 s");
  EXPECT_EQ(format_duration(185.0), "3 min 05 s");
  EXPECT_EQ(format_duration(3725.0), "1 h 02 min");
}

// A command's own figures end the line; a stride of 1 reads the clock every step (for seconds-long fluid steps).
TEST(Progress, ExtraFiguresEndTheLineAndAStrideOfOneReportsTheFirstStep) {
  std::ostringstream out;
  const ProgressReporter reporter(out, "ibm", 1.0, 0, 40, 1);
  EXPECT_EQ(reporter.line(10, 0.25, 5.0, "c_D = 1.25617"), "ibm: step 10/40 (25.0 %), t = 0.25 s, 2 steps/s, ETA 15.0 s, c_D = 1.25617");
  ProgressReporter eager(out, "ibm", 1e-9, 0, 40, 1);
  eager.update(1, 0.025, "c_D = 29.07");
  EXPECT_NE(out.str().find("ibm: step 1/40"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find(", c_D = 29.07\n"), std::string::npos) << out.str();
}

TEST(Progress, SilentWhenOff) {
  std::ostringstream out;
  ProgressReporter progress(out, "dem", 0.0, 0, 100);
  for (std::uint64_t step = 1; step <= 100; ++step) progress.update(step, 0.0);
  EXPECT_TRUE(out.str().empty());
}

}  // namespace
}  // namespace clumpflow
