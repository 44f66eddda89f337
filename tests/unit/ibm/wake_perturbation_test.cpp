// SPDX-License-Identifier: BSD-3-Clause
// The scene's wake perturbation: its face field holds the acceleration exactly on the faces inside its box, and
// in a stream with periodic sides a push over the whole box gives every face far from the inflow the impulse
// a (end - start) and nothing before its start (Newton's second law; the push is uniform, so neither the
// projection nor the viscous or convective terms change it there).
#include <gtest/gtest.h>

#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/flow/fractional_step.hpp"
#include "clumpflow/flow/stag_arrays.hpp"
#include "clumpflow/ibm/wake_perturbation.hpp"

using namespace clumpflow;
using flow::Index3;

namespace {

/// Position of the d-face f along axis b: its own coordinate along d, the cell centre across.
double face_coordinate(const flow::StaggeredLayout& layout, int d, const Index3& f, int b) {
  const auto m = std::size_t(f[std::size_t(b)]);
  return b == d ? layout.axis(b).faces[m] : layout.axis(b).centre(m);
}

ibm::WakePerturbationSpec push(Eigen::Vector3d acceleration, Eigen::Vector3d low, Eigen::Vector3d high, double start, double duration) {
  ibm::WakePerturbationSpec spec;
  spec.acceleration = acceleration, spec.low = low, spec.high = high, spec.start = start, spec.duration = duration;
  return spec;
}

}  // namespace

TEST(WakePerturbation, TheFieldHoldsTheAccelerationOnTheFacesInsideItsBoxOnly) {
  const auto x = flow::make_stretched_axis({-2.0, 6.0, -0.5, 1.5, 0.125, 1.1}, "x");
  const auto y = flow::make_stretched_axis({-2.0, 2.0, -0.5, 0.5, 0.125, 1.1}, "y");
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, {x, y, y});
  const Eigen::Vector3d low(0.5, -0.5, -0.5), high(1.5, 0.5, 0.5), acceleration(0.0, 0.3, -0.1);
  ibm::WakePerturbation perturbation(layout, push(acceleration, low, high, 1.0, 2.0));
  EXPECT_EQ(perturbation.start(), 1.0);
  EXPECT_EQ(perturbation.end(), 3.0);
  const flow::StagArrayRead field(layout.face_dm(), perturbation.acceleration());
  int inside = 0;
  for (int d = 0; d < 3; ++d)
    flow::for_each_owned_face(layout, d, [&](const Index3& f) {
      bool in_box = !flow::is_boundary_face(layout, d, f);
      for (int b = 0; b < 3; ++b) {
        const double c = face_coordinate(layout, d, f, b);
        in_box = in_box && c >= low[b] && c <= high[b];
      }
      const double value = field.get()[f[2]][f[1]][f[0]][layout.face_slot(d)];
      EXPECT_EQ(value, in_box ? acceleration[d] : 0.0) << "face " << d << " at " << f[0] << " " << f[1] << " " << f[2];
      inside += in_box && d == 1;
    });
  // the uniform cells (h = 1/8) hold 8 x 9 x 8 y-faces in [0.5, 1.5] x [-0.5, 0.5]^2 (y-faces on the box's ends count),
  // and as many z-faces
  EXPECT_EQ(inside, 8 * 9 * 8);
  EXPECT_EQ(perturbation.faces(), 2 * 8 * 9 * 8);
}

TEST(WakePerturbation, AUniformPushGivesTheStreamItsImpulseAndNothingBeforeItStarts) {
  const auto x = flow::make_stretched_axis({-2.0, 4.0, -2.0, 4.0, 0.125, 1.0}, "x");
  const auto y = flow::make_stretched_axis({-1.0, 1.0, -1.0, 1.0, 0.125, 1.0}, "y");
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, {x, y, y}, {false, true, true});
  const double dt = 0.05, a = 0.2;
  // solves to 1e-12 relative (defaults 1e-8, 1e-6), so that their residuals stay far below what is checked
  PetscOptionsSetValue(nullptr, "-flow_velocity_ksp_rtol", "1e-12");
  PetscOptionsSetValue(nullptr, "-flow_pressure_ksp_rtol", "1e-12");
  flow::FractionalStep solver(layout, 0.01, dt, flow::FlowBoundaries::stream(1.0, true));
  PetscOptionsClearValue(nullptr, "-flow_velocity_ksp_rtol");
  PetscOptionsClearValue(nullptr, "-flow_pressure_ksp_rtol");
  // acts on the steps starting at t = 0.1, 0.15, 0.2, 0.25 (start 0.075, end 0.275): impulse 4 dt a
  ibm::WakePerturbation perturbation(layout, push({0.0, a, 0.0}, {-10.0, -10.0, -10.0}, {10.0, 10.0, 10.0}, 0.075, 0.2));
  solver.add_source(perturbation);
  {
    const flow::StagArrayWrite u(layout.face_dm(), solver.velocity());
    flow::for_each_owned_face(layout, 0, [&](const Index3& f) { u.get()[f[2]][f[1]][f[0]][layout.face_slot(0)] = 1.0; });
  }
  // the inflow's v = 0 reaches x = -2 + U t plus a diffusion length sqrt(nu t) ~ 0.1: faces beyond x = 0 never see it here
  auto largest_deviation = [&](double expected_v) {
    double worst = 0.0;
    const flow::StagArrayRead u(layout.face_dm(), solver.velocity());
    flow::for_each_owned_face(layout, 1, [&](const Index3& f) {
      if (face_coordinate(layout, 1, f, 0) < 0.0) return;
      worst = std::max(worst, std::abs(u.get()[f[2]][f[1]][f[0]][layout.face_slot(1)] - expected_v));
    });
    return worst;
  };
  for (int n = 0; n < 2; ++n) solver.step();
  EXPECT_EQ(largest_deviation(0.0), 0.0);  // t = 0.1: not started
  for (int n = 0; n < 8; ++n) solver.step();
  // t = 0.5: 4 dt a = 0.04 everywhere downstream, to the solver tolerances (ten solves at 1e-12 of |u| ~ 1)
  EXPECT_LT(largest_deviation(4.0 * dt * a), 1e-10);
}
