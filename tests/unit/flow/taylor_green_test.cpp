// SPDX-License-Identifier: BSD-3-Clause
// The Taylor-Green vortex in [0, pi]^2 x [0, 1] satisfies free slip on every wall and is an exact
// Navier-Stokes solution: u = sin x cos y F, v = -cos x sin y F, w = 0, p = (cos 2x + cos 2y) F^2 / 4,
// F = exp(-2 nu t) (Taylor & Green 1937). The fractional step (CN + AB2 + projection) must converge at
// second order in h with dt proportional to h. The same vortex in the y-z plane of a box periodic in y
// and z (period 2 pi, shifted so the cells do not line up with the vortex) checks the periodic sides:
// v = sin y cos z F, w = -cos y sin z F.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/flow/fractional_step.hpp"
#include "clumpflow/flow/stag_arrays.hpp"
#include "flow_test_fields.hpp"

using namespace clumpflow;
using flow::Index3;

namespace {

constexpr double kPi = std::numbers::pi;

/// The vortex in the plane of axes (p, p + 1): p = 0 for the walled box, p = 1 for the periodic one.
struct Vortex {
  int p = 0;
  [[nodiscard]] double velocity(int d, const std::array<double, 3>& x, double decay) const {
    const double a = x[static_cast<std::size_t>(p)], b = x[static_cast<std::size_t>(p + 1)];
    if (d == p) return std::sin(a) * std::cos(b) * decay;
    if (d == p + 1) return -std::cos(a) * std::sin(b) * decay;
    return 0.0;
  }
  [[nodiscard]] double pressure(const std::array<double, 3>& x) const {
    return 0.25 * (std::cos(2 * x[static_cast<std::size_t>(p)]) + std::cos(2 * x[static_cast<std::size_t>(p + 1)]));
  }
  [[nodiscard]] std::array<bool, 3> periodic() const { return {false, p == 1, p == 1}; }
};

/// Max error of the face velocity against the exact vortex after `steps` steps of size dt.
double taylor_green_error(const Vortex& vortex, const std::array<flow::StretchedAxis, 3>& axes, double nu, double dt, int steps,
                          double* divergence = nullptr) {
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, axes, vortex.periodic());
  flow::FlowBoundaries boundaries;
  if (vortex.p == 1) boundaries.set_axis(1, flow::FlowBoundary::periodic), boundaries.set_axis(2, flow::FlowBoundary::periodic);
  flow::FractionalStep solver(layout, nu, dt, boundaries);
  {
    const flow::StagArrayWrite u(layout.face_dm(), solver.velocity());
    for (int d = 0; d < 3; ++d) {
      flow::for_each_owned_face(layout, d, [&](const Index3& f) {
        u.get()[f[2]][f[1]][f[0]][layout.face_slot(d)] = vortex.velocity(d, test::face_point(layout, d, f), 1.0);
      });
    }
    const flow::StagArrayWrite p(layout.cell_dm(), solver.pressure());
    flow::for_each_owned_cell(layout, [&](const Index3& c) {
      const std::array<double, 3> x{layout.centre(0, c[0]), layout.centre(1, c[1]), layout.centre(2, c[2])};
      p.get()[c[2]][c[1]][c[0]][layout.cell_slot()] = vortex.pressure(x);
    });
  }
  for (int n = 0; n < steps; ++n) solver.step();
  const double decay = std::exp(-2.0 * nu * solver.time());
  double error = 0.0;
  {
    const flow::StagArrayRead u(layout.face_dm(), solver.velocity());
    for (int d = 0; d < 3; ++d) {
      flow::for_each_owned_face(layout, d, [&](const Index3& f) {
        const double exact = vortex.velocity(d, test::face_point(layout, d, f), decay);
        error = std::max(error, std::abs(u.get()[f[2]][f[1]][f[0]][layout.face_slot(d)] - exact));
      });
    }
  }
  if (divergence) {
    Vec div = nullptr;
    DMCreateGlobalVector(layout.cell_dm(), &div);
    flow::MacOperators(layout).divergence(solver.velocity(), div);
    VecNorm(div, NORM_INFINITY, divergence);
    VecDestroy(&div);
  }
  return error;
}

/// Walled box [0, pi]^2 x [0, 1] (n cells across the plane), or for the periodic vortex [0, 1] x [s, s + 2 pi]^2
/// (2n cells across, s = 0.3); stretched outside the middle 40 % of the plane when ratio > 1.
std::array<flow::StretchedAxis, 3> vortex_box(const Vortex& vortex, int n, double ratio) {
  const double h = kPi / n;
  const double begin = vortex.p == 0 ? 0.0 : 0.3, length = vortex.p == 0 ? kPi : 2.0 * kPi;
  const bool stretched = ratio > 1.0;
  const auto plane = flow::make_stretched_axis(
      {begin, begin + length, stretched ? begin + 0.3 * length : begin, stretched ? begin + 0.7 * length : begin + length, h, ratio}, "plane");
  const auto across = flow::make_stretched_axis({0.0, 1.0, 0.0, 1.0, 0.5, 1.0}, "across");
  if (vortex.p == 0) return {plane, plane, across};
  return {across, plane, plane};
}

/// Errors at t = 1 for n = first, 2 first, 4 first cells across, dt = h / 2; the stretching ratio (if > 1)
/// goes to its square root with each halving of h.
std::vector<double> refinement_errors(const Vortex& vortex, int first, double ratio, double* divergence = nullptr) {
  const double nu = 0.1, end_time = 1.0;
  std::vector<double> errors;
  for (const int n : {first, 2 * first, 4 * first}) {
    const int steps = static_cast<int>(std::lround(end_time / (0.5 * kPi / n)));
    errors.push_back(taylor_green_error(vortex, vortex_box(vortex, n, ratio), nu, end_time / steps, steps, divergence));
    ratio = std::sqrt(ratio);
  }
  return errors;
}

}  // namespace

// h halves and dt = h / 2 halves with it: a second-order scheme cuts the error by 4 (>= 3.3 allows
// the pre-asymptotic range of 16 -> 32 -> 64 cells).
TEST(TaylorGreen, SecondOrderInSpaceAndTimeOnUniformGrid) {
  double divergence = 0.0;
  const auto errors = refinement_errors(Vortex{0}, 16, 1.0, &divergence);
  std::printf("Taylor-Green max velocity error at t = 1: %.3e %.3e %.3e (ratios %.2f %.2f); max |div u| %.1e\n", errors[0], errors[1],
              errors[2], errors[0] / errors[1], errors[1] / errors[2], divergence);
  EXPECT_GT(errors[0] / errors[1], 3.3);
  EXPECT_GT(errors[1] / errors[2], 3.3);
  EXPECT_LT(divergence, 1e-6);
}

// The same on grids stretched outside [0.3 pi, 0.7 pi]^2, refined by splitting every cell: h halves and the
// stretching ratio r goes to sqrt(r) (1.1, 1.049, 1.024), so both the O(h^2) and the O((r - 1) h)
// truncation terms fall by 4: second order again (>= 3.0 allows the pre-asymptotic range). The sequence
// starts at 32 cells across: at 16 the stretched parts hold only four cells each.
TEST(TaylorGreen, SecondOrderUnderRefinementOfAStretchedGrid) {
  const auto errors = refinement_errors(Vortex{0}, 32, 1.1);
  std::printf("Taylor-Green, stretched: %.3e %.3e %.3e (ratios %.2f %.2f)\n", errors[0], errors[1], errors[2], errors[0] / errors[1],
              errors[1] / errors[2]);
  EXPECT_GT(errors[0] / errors[1], 3.0);
  EXPECT_GT(errors[1] / errors[2], 3.0);
}

// Periodic y and z: the same vortex over a full period, not aligned with the cells (shifted by 0.3), so every
// wrapped stencil (viscous, convective, divergence, gradient, Poisson) is exercised; second order as above.
TEST(TaylorGreen, SecondOrderWithPeriodicSides) {
  double divergence = 0.0;
  const auto errors = refinement_errors(Vortex{1}, 8, 1.0, &divergence);
  std::printf("Taylor-Green, periodic y z: %.3e %.3e %.3e (ratios %.2f %.2f); max |div u| %.1e\n", errors[0], errors[1], errors[2],
              errors[0] / errors[1], errors[1] / errors[2], divergence);
  EXPECT_GT(errors[0] / errors[1], 3.3);
  EXPECT_GT(errors[1] / errors[2], 3.3);
  EXPECT_LT(divergence, 1e-6);
}

// Periodic and stretched: the largest cells of both ends meet across the period (as in a resolved run with
// periodic lateral sides); refined as in the stretched walled test.
TEST(TaylorGreen, SecondOrderWithPeriodicStretchedSides) {
  const auto errors = refinement_errors(Vortex{1}, 16, 1.1);
  std::printf("Taylor-Green, periodic stretched: %.3e %.3e %.3e (ratios %.2f %.2f)\n", errors[0], errors[1], errors[2],
              errors[0] / errors[1], errors[1] / errors[2]);
  EXPECT_GT(errors[0] / errors[1], 3.0);
  EXPECT_GT(errors[1] / errors[2], 3.0);
}
