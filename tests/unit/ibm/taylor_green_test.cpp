// The Taylor-Green vortex in [0, pi]^2 x [0, 1] satisfies free slip on every wall and is an exact
// Navier-Stokes solution: u = sin x cos y F, v = -cos x sin y F, w = 0, p = (cos 2x + cos 2y) F^2 / 4,
// F = exp(-2 nu t) (Taylor & Green 1937). The fractional step (CN + AB2 + projection) must converge at
// second order in h with dt proportional to h.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "clumpflow/ibm/face_loops.hpp"
#include "clumpflow/ibm/fractional_step.hpp"
#include "clumpflow/ibm/stag_arrays.hpp"

using namespace clumpflow;
using ibm::Index3;

namespace {

constexpr double kPi = std::numbers::pi;

double exact_velocity(int d, double x, double y, double decay) {
  if (d == 0) return std::sin(x) * std::cos(y) * decay;
  if (d == 1) return -std::cos(x) * std::sin(y) * decay;
  return 0.0;
}

std::array<double, 3> face_position(const ibm::StaggeredLayout& layout, int d, const Index3& f) {
  std::array<double, 3> x{};
  for (int a = 0; a < 3; ++a) {
    const auto& axis = layout.axis(a);
    const auto m = static_cast<std::size_t>(f[static_cast<std::size_t>(a)]);
    x[static_cast<std::size_t>(a)] = a == d ? axis.faces[m] : axis.centre(m);
  }
  return x;
}

/// Max error of the face velocity against the exact vortex after `steps` steps of size dt.
double taylor_green_error(const std::array<ibm::StretchedAxis, 3>& axes, double nu, double dt, int steps, double* divergence = nullptr) {
  const ibm::StaggeredLayout layout(PETSC_COMM_SELF, axes);
  ibm::FractionalStep solver(layout, nu, dt);
  {
    const ibm::StagArrayWrite u(layout.face_dm(), solver.velocity());
    for (int d = 0; d < 3; ++d) {
      ibm::for_each_owned_face(layout, d, [&](const Index3& f) {
        const auto x = face_position(layout, d, f);
        u.get()[f[2]][f[1]][f[0]][layout.face_slot(d)] = exact_velocity(d, x[0], x[1], 1.0);
      });
    }
    const ibm::StagArrayWrite p(layout.cell_dm(), solver.pressure());
    ibm::for_each_owned_cell(layout, [&](const Index3& c) {
      const double x = axes[0].centre(std::size_t(c[0])), y = axes[1].centre(std::size_t(c[1]));
      p.get()[c[2]][c[1]][c[0]][layout.cell_slot()] = 0.25 * (std::cos(2 * x) + std::cos(2 * y));
    });
  }
  for (int n = 0; n < steps; ++n) solver.step();
  const double decay = std::exp(-2.0 * nu * solver.time());
  double error = 0.0;
  {
    const ibm::StagArrayRead u(layout.face_dm(), solver.velocity());
    for (int d = 0; d < 3; ++d) {
      ibm::for_each_owned_face(layout, d, [&](const Index3& f) {
        const auto x = face_position(layout, d, f);
        error = std::max(error, std::abs(u.get()[f[2]][f[1]][f[0]][layout.face_slot(d)] - exact_velocity(d, x[0], x[1], decay)));
      });
    }
  }
  if (divergence) {
    Vec div = nullptr;
    DMCreateGlobalVector(layout.cell_dm(), &div);
    ibm::MacOperators(layout).divergence(solver.velocity(), div);
    VecNorm(div, NORM_INFINITY, divergence);
    VecDestroy(&div);
  }
  return error;
}

std::array<ibm::StretchedAxis, 3> vortex_box(int n, double ratio) {
  const double h = kPi / n;
  const auto xy = ibm::make_stretched_axis({0.0, kPi, ratio > 1.0 ? 0.3 * kPi : 0.0, ratio > 1.0 ? 0.7 * kPi : kPi, h, ratio}, "x");
  const auto z = ibm::make_stretched_axis({0.0, 1.0, 0.0, 1.0, 0.5, 1.0}, "z");
  return {xy, xy, z};
}

/// Errors at t = 1 for n = first, 2 first, 4 first cells across, dt = h / 2; the stretching ratio (if > 1)
/// goes to its square root with each halving of h.
std::vector<double> refinement_errors(int first, double ratio, double* divergence = nullptr) {
  const double nu = 0.1, end_time = 1.0;
  std::vector<double> errors;
  for (const int n : {first, 2 * first, 4 * first}) {
    const int steps = static_cast<int>(std::lround(end_time / (0.5 * kPi / n)));
    errors.push_back(taylor_green_error(vortex_box(n, ratio), nu, end_time / steps, steps, divergence));
    ratio = std::sqrt(ratio);
  }
  return errors;
}

}  // namespace

// h halves and dt = h / 2 halves with it: a second-order scheme cuts the error by 4 (>= 3.3 allows
// the pre-asymptotic range of 16 -> 32 -> 64 cells).
TEST(TaylorGreen, SecondOrderInSpaceAndTimeOnUniformGrid) {
  double divergence = 0.0;
  const auto errors = refinement_errors(16, 1.0, &divergence);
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
  const auto errors = refinement_errors(32, 1.1);
  std::printf("Taylor-Green, stretched: %.3e %.3e %.3e (ratios %.2f %.2f)\n", errors[0], errors[1], errors[2], errors[0] / errors[1],
              errors[1] / errors[2]);
  EXPECT_GT(errors[0] / errors[1], 3.0);
  EXPECT_GT(errors[1] / errors[2], 3.0);
}
