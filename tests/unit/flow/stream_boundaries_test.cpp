// SPDX-License-Identifier: BSD-3-Clause
// Inflow / convective outflow / free-slip box: a uniform stream is an exact steady solution, the box's
// net flux stays zero, and the implicit viscous step is stable far beyond the explicit diffusion limit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/flow/fractional_step.hpp"
#include "clumpflow/flow/stag_arrays.hpp"

using namespace clumpflow;
using flow::Index3;

namespace {

std::array<flow::StretchedAxis, 3> channel_box() {
  const auto x = flow::make_stretched_axis({-2.0, 6.0, -0.5, 1.5, 0.125, 1.1}, "x");
  const auto y = flow::make_stretched_axis({-2.0, 2.0, -0.5, 0.5, 0.125, 1.1}, "y");
  return {x, y, y};
}

/// Sets every owned face to value(d, x, y, z) (positions of the face centres).
template <class Value>
void set_faces(const flow::StaggeredLayout& layout, Vec velocity, Value&& value) {
  const flow::StagArrayWrite a(layout.face_dm(), velocity);
  for (int d = 0; d < 3; ++d)
    flow::for_each_owned_face(layout, d, [&](const Index3& f) {
      std::array<double, 3> x{};
      for (int b = 0; b < 3; ++b) {
        const auto m = std::size_t(f[std::size_t(b)]);
        x[std::size_t(b)] = b == d ? layout.axis(b).faces[m] : layout.axis(b).centre(m);
      }
      a.get()[f[2]][f[1]][f[0]][layout.face_slot(d)] = value(d, x[0], x[1], x[2]);
    });
}

/// Max |u - U|, |v|, |w| over all faces.
double deviation_from_stream(const flow::StaggeredLayout& layout, Vec velocity, double speed) {
  double worst = 0.0;
  const flow::StagArrayRead a(layout.face_dm(), velocity);
  for (int d = 0; d < 3; ++d)
    flow::for_each_owned_face(layout, d, [&](const Index3& f) {
      const double v = a.get()[f[2]][f[1]][f[0]][layout.face_slot(d)];
      worst = std::max(worst, std::abs(d == 0 ? v - speed : v));
    });
  return worst;
}

}  // namespace

TEST(StreamBoundaries, UniformStreamIsSteady) {
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, channel_box());
  flow::FractionalStep solver(layout, 0.01, 0.05, flow::FlowBoundaries::stream(1.0));
  set_faces(layout, solver.velocity(), [](int d, double, double, double) { return d == 0 ? 1.0 : 0.0; });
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
  set_faces(layout, solver.velocity(), [&](int d, double x, double y, double z) {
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
