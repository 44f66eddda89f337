// SPDX-License-Identifier: BSD-3-Clause
// Inflow / convective outflow / free-slip box: a uniform stream is an exact steady solution, the box's
// net flux stays zero, and the implicit viscous step is stable far beyond the explicit diffusion limit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "clumpflow/flow/fractional_step.hpp"
#include "clumpflow/flow/mac_operators.hpp"
#include "flow_test_fields.hpp"

using namespace clumpflow;
using flow::Index3;

namespace {

std::array<flow::StretchedAxis, 3> channel_box() {
  const auto x = flow::make_stretched_axis({-2.0, 6.0, -0.5, 1.5, 0.125, 1.1}, "x");
  const auto y = flow::make_stretched_axis({-2.0, 2.0, -0.5, 0.5, 0.125, 1.1}, "y");
  return {x, y, y};
}

/// Max |u - U|, |v|, |w| over all faces.
double deviation_from_stream(const flow::StaggeredLayout& layout, Vec velocity, double speed) {
  return test::largest_face_deviation(layout, velocity, [speed](int d, const std::array<double, 3>&) { return d == 0 ? speed : 0.0; });
}

}  // namespace

TEST(StreamBoundaries, UniformStreamIsSteady) {
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, channel_box());
  flow::FractionalStep solver(layout, 0.01, 0.05, flow::FlowBoundaries::stream(1.0));
  test::set_faces(layout, solver.velocity(), [](int d, const std::array<double, 3>&) { return d == 0 ? 1.0 : 0.0; });
  for (int n = 0; n < 20; ++n) solver.step();
  EXPECT_LT(deviation_from_stream(layout, solver.velocity(), 1.0), 1e-9);
}

// A disturbance in the stream: the outflow correction keeps the net flux zero and the projection keeps the
// field divergence-free (|D u| at the Poisson tolerance, against O(0.1) in the disturbance); at nu = 10
// (Re = U L / nu = 0.1 on the unit box) and dt = 0.05 the step is about 190 times the explicit diffusion limit
// h^2 / (6 nu) with h = 1/8, yet the disturbance must decay monotonically (Crank-Nicolson is A-stable).
TEST(StreamBoundaries, ViscousStepStableFarBeyondTheExplicitLimit) {
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, channel_box());
  flow::FractionalStep solver(layout, 10.0, 0.05, flow::FlowBoundaries::stream(1.0));
  const double pi = std::numbers::pi;
  test::set_faces(layout, solver.velocity(), [&](int d, const std::array<double, 3>& at) {
    const double x = at[0], y = at[1], z = at[2];
    const double bump = std::exp(-(x - 1) * (x - 1) - y * y - z * z);
    return d == 0 ? 1.0 + 0.2 * bump : d == 1 ? 0.1 * bump * std::sin(pi * z) : 0.0;
  });
  double previous = deviation_from_stream(layout, solver.velocity(), 1.0);
  Vec div = nullptr;
  DMCreateGlobalVector(layout.cell_dm(), &div);
  for (int n = 0; n < 10; ++n) {
    solver.step();
    const double now = deviation_from_stream(layout, solver.velocity(), 1.0);
    EXPECT_LT(now, previous) << "step " << n;
    previous = now;
    flow::MacOperators(layout).divergence(solver.velocity(), div);
    PetscReal divergence = 0.0;
    VecNorm(div, NORM_INFINITY, &divergence);
    EXPECT_LT(divergence, 1e-6) << "step " << n;
  }
  EXPECT_TRUE(std::isfinite(previous));
  VecDestroy(&div);
}
