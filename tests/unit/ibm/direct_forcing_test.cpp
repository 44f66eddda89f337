// SPDX-License-Identifier: BSD-3-Clause
// Multi-direct forcing: more iterations leave less slip at the markers (the kernel overlap of
// neighbouring markers is iterated out; Breugem 2012), and the body force balances the momentum removed.
#include "clumpflow/ibm/direct_forcing.hpp"

#include <gtest/gtest.h>

#include "marker_test_support.hpp"

using namespace clumpflow;

namespace {
ibm::ForcingResult force_uniform_stream(int iterations, double& momentum_change) {
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, test::body_box());
  ibm::DirectForcing forcing(layout, test::sphere_markers(layout), iterations, Eigen::Vector3d::Zero());
  Vec u = nullptr;
  DMCreateGlobalVector(layout.face_dm(), &u);
  test::set_face_field(layout, u, [](int d, const std::array<double, 3>&) { return d == 0 ? 1.0 : 0.0; });
  PetscScalar before = 0.0, after = 0.0;
  VecSum(u, &before);
  const auto result = forcing.apply(u, 0.01);
  VecSum(u, &after);
  const double h = layout.axis(0).uniform_spacing;
  momentum_change = (after - before) * h * h * h;  // all changed faces lie in the uniform box (cell volume h^3)
  VecDestroy(&u);
  return result;
}
}  // namespace

TEST(DirectForcing, IterationsReduceMarkerSlip) {
  double change1 = 0.0, change4 = 0.0;
  const auto once = force_uniform_stream(1, change1);
  const auto four = force_uniform_stream(4, change4);
  std::printf("max marker slip after 1 iteration %.3e, after 4 %.3e\n", once.max_marker_slip, four.max_marker_slip);
  EXPECT_LT(four.max_marker_slip, 0.5 * once.max_marker_slip);
  // the body takes what the fluid loses: F dt = -(change of fluid momentum), dt = 0.01, per unit density
  EXPECT_NEAR(four.body_force.x() * 0.01, -change4, 1e-10 * std::abs(change4));
  EXPECT_GT(four.body_force.x(), 0.0);  // the stream pushes the body downstream
}
