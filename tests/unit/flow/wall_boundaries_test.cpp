// SPDX-License-Identifier: BSD-3-Clause
// The general boundaries of the fluid core (flow_boundaries.hpp) against exact solutions and conservation:
// plane Couette flow (linear, exact on any grid), plane Poiseuille flow (parabolic, second order on uniform and
// stretched grids), a jet from an inlet patch into a box with a pressure outlet or a convective outflow (outflow =
// inflow), and the refusals of inconsistent boundaries.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "clumpflow/flow/fractional_step.hpp"
#include "clumpflow/flow/mac_operators.hpp"
#include "flow_test_fields.hpp"
#include "jet_box.hpp"

using namespace clumpflow;
using flow::FlowBoundary;
using flow::Index3;

namespace {

/// Channel between walls at y = 0 and y = 1, periodic in x and z (4 cells each); ratio > 1 stretches y outside
/// [0.3, 0.7].
flow::StaggeredLayout channel(int cells_across, double ratio) {
  const double h = 1.0 / cells_across;
  const bool stretched = ratio > 1.0;
  const auto along = flow::make_stretched_axis({0.0, 0.5, 0.0, 0.5, 0.125, 1.0}, "x");
  const auto across = flow::make_stretched_axis({0.0, 1.0, stretched ? 0.3 : 0.0, stretched ? 0.7 : 1.0, h, ratio}, "y");
  return flow::StaggeredLayout(PETSC_COMM_SELF, {along, across, along}, {true, false, true});
}

/// No-slip walls at y = 0 and 1 moving along x at the given speeds.
flow::FlowBoundaries channel_walls(double low_speed, double high_speed) {
  flow::FlowBoundaries b;
  b.set_axis(0, FlowBoundary::periodic);
  b.set_axis(2, FlowBoundary::periodic);
  b.face[1][0].kind = b.face[1][1].kind = FlowBoundary::no_slip_wall;
  b.face[1][0].velocity = Eigen::Vector3d(low_speed, 0.0, 0.0);
  b.face[1][1].velocity = Eigen::Vector3d(high_speed, 0.0, 0.0);
  return b;
}

/// Solves to 1e-12 relative while in scope, so solver residuals stay far below what the tests check.
struct TightSolves {
  TightSolves() {
    PetscOptionsSetValue(nullptr, "-flow_velocity_ksp_rtol", "1e-12");
    PetscOptionsSetValue(nullptr, "-flow_pressure_ksp_rtol", "1e-12");
  }
  ~TightSolves() {
    PetscOptionsClearValue(nullptr, "-flow_velocity_ksp_rtol");
    PetscOptionsClearValue(nullptr, "-flow_pressure_ksp_rtol");
  }
};

/// Plane Poiseuille flow driven by g along x, nu = 1, g = 8: u = 4 y (1 - y) (u_max = 1). Starting from it, 300 steps
/// of dt = 0.01 (t = 3: the slowest decay exp(-pi^2 nu t) = 1e-13) reach the discrete steady state; its max error.
double poiseuille_error(int cells_across, double ratio) {
  const TightSolves tight;
  const flow::StaggeredLayout layout = channel(cells_across, ratio);
  flow::FractionalStep solver(layout, 1.0, 0.01, channel_walls(0.0, 0.0));
  test::UniformAcceleration drive(layout, 0, 8.0);
  solver.add_source(drive);
  const auto exact = [](int d, const std::array<double, 3>& x) { return d == 0 ? 4.0 * x[1] * (1.0 - x[1]) : 0.0; };
  test::set_faces(layout, solver.velocity(), exact);
  for (int n = 0; n < 300; ++n) solver.step();
  return test::largest_face_deviation(layout, solver.velocity(), exact);
}

/// Runs the jet 40 steps (dt = 0.05, CFL 0.4 at the jet speed) and returns the worst |outflow - inflow| / inflow and
/// the worst |inflow - ramp(t) disc area| / disc area over the steps.
std::array<double, 2> jet_flux_errors(FlowBoundary top) {
  const TightSolves tight;
  test::JetBox jet(PETSC_COMM_SELF, top);
  const double dt = 0.05;
  flow::FractionalStep solver(jet.layout, 0.01, dt, jet.boundaries);
  const double area = jet.disc_area();
  std::array<double, 2> worst{};
  for (int n = 1; n <= 40; ++n) {
    solver.step();
    const auto q = jet.fluxes(solver.velocity());
    const double expected_inflow = area * std::min(1.0, n * dt / test::JetBox::kRamp);
    worst[0] = std::max(worst[0], std::abs(q[1] - q[0]) / q[0]);
    worst[1] = std::max(worst[1], std::abs(q[0] - expected_inflow) / area);
  }
  return worst;
}

}  // namespace

// Couette flow u = U_0 + (U_1 - U_0) y (H = 1) is linear: the three-point viscous stencil and the antisymmetric ghosts
// of the moving walls are exact for it on any grid, so the profile must stay what it is to the solver tolerance
// (1e-12). That checks each wall's share of the Crank-Nicolson right-hand side on both sides (with steady walls the
// two time levels are not told apart; the ramped inlet of the jet below is the time-dependent case).
TEST(WallBoundaries, CouetteFlowBetweenMovingWallsIsSteadyOnUniformAndStretchedGrids) {
  const TightSolves tight;
  for (const auto& [low, high] : {std::pair{0.0, 1.0}, std::pair{-0.5, 1.0}}) {
    for (const double ratio : {1.0, 1.2}) {
      const flow::StaggeredLayout layout = channel(16, ratio);
      flow::FractionalStep solver(layout, 0.1, 0.05, channel_walls(low, high));
      const auto exact = [low = low, high = high](int d, const std::array<double, 3>& x) { return d == 0 ? low + (high - low) * x[1] : 0.0; };
      test::set_faces(layout, solver.velocity(), exact);
      for (int n = 0; n < 40; ++n) solver.step();
      EXPECT_LT(test::largest_face_deviation(layout, solver.velocity(), exact), 1e-10) << "walls " << low << ", " << high << ", stretching " << ratio;
    }
  }
}

// A uniform stream along -x (inlet on the high side, convective outflow on the low side) is an exact steady solution:
// the low-side outflow update and the outflow balance keep it to the solver tolerance.
TEST(WallBoundaries, AStreamTowardsTheLowSideIsSteady) {
  const TightSolves tight;
  const auto x = flow::make_stretched_axis({0.0, 2.0, 0.5, 1.5, 0.125, 1.1}, "x");
  const auto y = flow::make_stretched_axis({-0.5, 0.5, -0.5, 0.5, 0.125, 1.0}, "y");
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, {x, y, y}, {false, false, false});
  flow::FlowBoundaries b;
  b.face[0][1].kind = FlowBoundary::velocity_inlet;
  b.face[0][1].velocity = Eigen::Vector3d(-1.0, 0.0, 0.0);
  b.face[0][0].kind = FlowBoundary::convective_outflow;
  b.face[0][0].convection_speed = 1.0;
  flow::FractionalStep solver(layout, 0.01, 0.05, b);
  const auto stream = [](int d, const std::array<double, 3>&) { return d == 0 ? -1.0 : 0.0; };
  test::set_faces(layout, solver.velocity(), stream);
  for (int n = 0; n < 20; ++n) solver.step();
  EXPECT_LT(test::largest_face_deviation(layout, solver.velocity(), stream), 1e-9);
}

// And from rest it approaches that profile: after t = 10 (the slowest mode decays as exp(-pi^2 nu t) = 5e-5 at nu = 0.1)
// the error is below 1e-4.
TEST(WallBoundaries, CouetteFlowFromRestReachesTheLinearProfile) {
  const flow::StaggeredLayout layout = channel(16, 1.0);
  flow::FractionalStep solver(layout, 0.1, 0.05, channel_walls(0.0, 1.0));
  for (int n = 0; n < 200; ++n) solver.step();
  EXPECT_LT(test::largest_face_deviation(layout, solver.velocity(), [](int d, const std::array<double, 3>& x) { return d == 0 ? x[1] : 0.0; }),
            1e-4);
}

// Poiseuille flow: the wall ghost is first order in truncation for a parabola (uniform cells), the stretched grid's
// stencil first order where the spacing changes; the global error is second order in both. Halving h (and taking
// the square root of the stretching ratio) cuts it by 4 on uniform cells (measured: 4.00 and 4.00). On the stretched
// grids the solved end ratios (stretched_grid.hpp) make the sequence not quite self-similar, so each halving must
// give > 3.3 and both together an order >= 1.8 (measured 3.74 and 3.50, order 1.85). The stretched sequence starts
// at 32 cells across with ratio 1.1, as the Taylor-Green one does.
TEST(WallBoundaries, PoiseuilleFlowIsSecondOrderOnUniformAndStretchedGrids) {
  for (const auto& [first, first_ratio] : {std::pair{8, 1.0}, std::pair{32, 1.1}}) {
    std::vector<double> errors;
    double ratio = first_ratio;
    for (const int n : {first, 2 * first, 4 * first}) {
      errors.push_back(poiseuille_error(n, ratio));
      ratio = std::sqrt(ratio);
    }
    std::printf("Poiseuille max error, %d/%d/%d cells, stretching %.2f: %.3e %.3e %.3e (ratios %.2f %.2f)\n", first, 2 * first, 4 * first,
                first_ratio, errors[0], errors[1], errors[2], errors[0] / errors[1], errors[1] / errors[2]);
    EXPECT_GT(errors[0] / errors[1], 3.3) << "stretching ratio " << first_ratio;
    EXPECT_GT(errors[1] / errors[2], 3.3) << "stretching ratio " << first_ratio;
    EXPECT_GE(0.5 * std::log2(errors[0] / errors[2]), 1.8) << "stretching ratio " << first_ratio;
    EXPECT_LT(errors[2], 1e-3);  // and small: a tenth of a per cent of u_max
  }
}

// Mass conservation with a jet: the projection (Poisson to 1e-12) makes the box's net flux vanish, so what leaves
// through the pressure outlet is what the patch lets in, step by step; the patch lets in its ramped velocity times
// its discrete area.
TEST(WallBoundaries, AJetThroughAnInletPatchLeavesThroughThePressureOutletAsItCameIn) {
  const auto errors = jet_flux_errors(FlowBoundary::pressure_outlet);
  std::printf("jet, pressure outlet: max |Q_out - Q_in| / Q_in = %.2e, max |Q_in - ramp A| / A = %.2e\n", errors[0], errors[1]);
  EXPECT_LT(errors[0], 1e-9);
  EXPECT_LT(errors[1], 1e-14);
}

// The same with a convective outflow on top: the uniform shift of the outflow balances the flux before the
// (all-Neumann) projection.
TEST(WallBoundaries, AJetLeavesThroughAConvectiveOutflowAsItCameIn) {
  const auto errors = jet_flux_errors(FlowBoundary::convective_outflow);
  std::printf("jet, convective outflow: max |Q_out - Q_in| / Q_in = %.2e\n", errors[0]);
  EXPECT_LT(errors[0], 1e-9);
  EXPECT_LT(errors[1], 1e-14);
}

TEST(WallBoundaries, InconsistentBoundariesAreRefusedNamingTheFace) {
  const auto refusal = [](const flow::FlowBoundaries& b) {
    try {
      b.validate();
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  flow::FlowBoundaries one_sided;
  one_sided.face[1][0].kind = FlowBoundary::periodic;
  EXPECT_EQ(refusal(one_sided), "y low: a periodic side needs a periodic side opposite it");
  flow::FlowBoundaries leaking_wall;
  leaking_wall.face[2][1].kind = FlowBoundary::no_slip_wall;
  leaking_wall.face[2][1].velocity = Eigen::Vector3d(1.0, 0.0, 0.5);
  EXPECT_EQ(refusal(leaking_wall), "z high: a wall moves only along itself (normal velocity 0.5 instead of 0)");
  flow::FlowBoundaries no_exit;
  no_exit.face[0][0].kind = FlowBoundary::velocity_inlet;
  no_exit.face[0][0].velocity = Eigen::Vector3d(1.0, 0.0, 0.0);
  EXPECT_EQ(refusal(no_exit), "an inlet needs a convective outflow or a pressure outlet");
  flow::FlowBoundaries patched_wall;
  patched_wall.face[0][0].patches.emplace_back();
  EXPECT_EQ(refusal(patched_wall), "x low: only a velocity inlet has patches");
  auto unplaced = test::JetBox(PETSC_COMM_SELF, FlowBoundary::pressure_outlet).boundaries;
  unplaced.face[2][0].patches[0].centre[1] = std::nan("");
  EXPECT_EQ(refusal(unplaced), "z low: a patch's centre and corners must be finite");
  auto doubled = test::JetBox(PETSC_COMM_SELF, FlowBoundary::pressure_outlet).boundaries;
  doubled.face[2][0].velocity = Eigen::Vector3d(0.0, 0.0, 0.1);
  EXPECT_EQ(refusal(doubled), "z low: an inlet with patches has no uniform velocity or ramp (each patch has its own)");
  flow::FlowBoundaries still_outflow;
  still_outflow.face[0][1].kind = FlowBoundary::convective_outflow;
  EXPECT_EQ(refusal(still_outflow), "x high: the convective outflow needs a finite convection speed > 0 (got 0)");
  EXPECT_EQ(refusal(test::JetBox(PETSC_COMM_SELF, FlowBoundary::pressure_outlet).boundaries), "accepted");
}
