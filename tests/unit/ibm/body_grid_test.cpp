// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/ibm/body_grid.hpp"

#include <gtest/gtest.h>

#include "clumpflow/core/input_error.hpp"

using namespace clumpflow::ibm;
using clumpflow::flow::is_uniform_over;

// domain.wake: the uniform box of a body grid reaches `wake` further downstream (+x, the stream direction of the
// solver frame) and nowhere else; without it the cells there are stretched.
TEST(BodyGrid, TheWakeBlockExtendsTheUniformBoxDownstreamOnly) {
  IbmScene scene;
  scene.resolution = 8;
  PlacedBody body;
  body.extent_low = Eigen::Vector3d::Constant(-0.5);
  body.extent_high = Eigen::Vector3d::Constant(0.5);
  body.projected_area = 0.785;
  const BodyGrid plain = make_body_grid(scene, body);
  scene.domain.wake = 3.0;
  const BodyGrid wake = make_body_grid(scene, body);
  const double h = 1.0 / 8, reach = 0.5 + wake.margin;  // margin: at least 4 h
  EXPECT_TRUE(is_uniform_over(wake.axes[0], -reach, reach + 3.0));
  EXPECT_FALSE(is_uniform_over(plain.axes[0], reach, reach + 3.0));
  EXPECT_FALSE(is_uniform_over(wake.axes[0], -reach - 2.0 * h, reach + 3.0));  // upstream as before
  for (int a : {1, 2}) EXPECT_EQ(wake.axes[a].faces, plain.axes[a].faces);
  EXPECT_GT(wake.cell_count, plain.cell_count);
  scene.domain.wake = 9.5;  // the uniform box would reach the outflow plane at x = 10
  EXPECT_THROW((void)make_body_grid(scene, body), clumpflow::InputError);
}
