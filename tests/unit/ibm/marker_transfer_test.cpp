// SPDX-License-Identifier: BSD-3-Clause
// Kernel properties (Roma et al. 1999) and the interpolation/spreading pair on the grid.
#include "clumpflow/ibm/marker_transfer.hpp"

#include <gtest/gtest.h>

#include <random>

#include "clumpflow/ibm/delta_kernel.hpp"
#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/flow/stag_arrays.hpp"
#include "marker_test_support.hpp"

using namespace clumpflow;

TEST(DeltaKernel, PartitionOfUnityAndZeroFirstMoment) {
  for (double shift = 0.0; shift < 1.0; shift += 0.0625) {
    double sum = 0.0, moment = 0.0;
    for (int j = -3; j <= 3; ++j) {
      sum += ibm::roma_kernel(j - shift);
      moment += (j - shift) * ibm::roma_kernel(j - shift);
    }
    EXPECT_NEAR(sum, 1.0, 1e-14) << shift;
    EXPECT_NEAR(moment, 0.0, 1e-14) << shift;
  }
  EXPECT_DOUBLE_EQ(ibm::roma_kernel(1.5), 0.0);
  EXPECT_DOUBLE_EQ(ibm::roma_kernel(0.0), 2.0 / 3.0);
}

TEST(MarkerTransfer, InterpolationReproducesLinearFields) {
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, test::body_box());
  const ibm::MarkerTransfer transfer(layout, test::sphere_markers(layout));
  Vec u = nullptr;
  DMCreateGlobalVector(layout.face_dm(), &u);
  auto linear = [](int d, const std::array<double, 3>& x) { return 0.3 + (d + 1) * x[0] - 0.5 * x[1] + 0.25 * d * x[2]; };
  test::set_face_field(layout, u, linear);
  std::vector<Eigen::Vector3d> at_markers;
  transfer.interpolate(u, at_markers);
  ASSERT_FALSE(at_markers.empty());
  for (std::size_t l = 0; l < at_markers.size(); ++l) {
    const auto& p = transfer.local_markers()[l].position;
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(at_markers[l][d], linear(d, {p.x(), p.y(), p.z()}), 1e-12);
  }
  VecDestroy(&u);
}

// Spreading conserves the total force (partition of unity), and is the adjoint of interpolation:
// sum_f (S F)_f u_f h^3 = sum_l F_l . (I u)_l dV_l.
TEST(MarkerTransfer, SpreadingConservesForceAndIsAdjointToInterpolation) {
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, test::body_box());
  const ibm::MarkerTransfer transfer(layout, test::sphere_markers(layout));
  const auto [total, adjoint] = test::spread_checks(layout, transfer, PETSC_COMM_SELF);
  EXPECT_NEAR(total.grid, total.markers, 1e-12 * std::abs(total.markers));
  EXPECT_NEAR(adjoint.grid, adjoint.markers, 1e-12 * std::abs(adjoint.markers));
}
