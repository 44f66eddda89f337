// SPDX-License-Identifier: BSD-3-Clause
// One sphere settling in a closed box of quiescent fluid (CFDEMcoupling's settlingTestMPI particle and fluid:
// d = 100 µm, ρ_p = 3000 kg/m³, ρ = 10 kg/m³, ν = 1e-5 m²/s), Schiller–Naumann drag, model A: after 6 response times
// the slip between the fluid sampled at the sphere and the sphere is the terminal velocity of the same law solved
// here by bisection, (ρ_p − ρ) V g = 3πμ d v (1 + 0.15 Re^0.687); every step the exchange balances
// (Σ on the fluid = −Σ on the particles) to round-off, and the fluid keeps D(ε u) = −∂ε/∂t.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <regex>

#include "clumpflow/drag_report/terminal_velocity.hpp"
#include "clumpflow/geometry/clump_io.hpp"
#include "coupled_rig.hpp"
#include "coupled_scenes.hpp"

using namespace clumpflow;

namespace {
// The study's scene, made 20 mm tall with the sphere near the top, so it can fall for 0.1 s (12 mm); 50 DEM steps per
// fluid step.
std::string taller_settling_scene() {
  std::ifstream in(std::string(CLUMPFLOW_SOURCE_DIR) + "/studies/unresolved/settling_sphere.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = std::regex_replace(text, std::regex("z: \\{low: 0, high: 8.0e-3, cells: 20\\}"), "z: {low: 0, high: 2.0e-2, cells: 50}");
  text = std::regex_replace(text, std::regex("high: \\[1.2e-3, 1.2e-3, 8.0e-3\\]"), "high: [1.2e-3, 1.2e-3, 2.0e-2]");
  text = std::regex_replace(text, std::regex("7.3499e-3\\]"), "19.3499e-3]");
  text = std::regex_replace(text, std::regex("7.4501e-3\\]"), "19.4501e-3]");
  text = std::regex_replace(text, std::regex("end: 0.05 "), "end: 0.1 ");
  text = std::regex_replace(text, std::regex("interval: 10 "), "interval: 50 ");  // fluid dt 5e-5 s: CFL 0.02
  return text;
}

double schiller_naumann_terminal_velocity(double d, double rho_p, double rho, double mu, double g) {
  const double weight = (rho_p - rho) * std::numbers::pi * d * d * d / 6.0 * g;
  double low = 0.0, high = 10.0;
  for (int k = 0; k < 200; ++k) {
    const double v = 0.5 * (low + high);
    const double re = rho * v * d / mu;
    (3.0 * std::numbers::pi * mu * d * v * (1.0 + 0.15 * std::pow(re, 0.687)) > weight ? high : low) = v;
  }
  return 0.5 * (low + high);
}
}  // namespace

TEST(CoupledSettling, TheSlipReachesTheTerminalVelocityOfTheDragLawAndTheExchangeBalances) {
  test::CoupledRig rig(taller_settling_scene(), "settling_sphere.yaml (20 mm)");
  const auto& scene = rig.scene;
  auto& engine = rig.engine;
  auto& solver = rig.solver;
  solver.start();
  const auto steps = static_cast<int>(std::lround(0.1 / solver.fluid_time_step()));
  double worst_balance = 0.0;
  for (int n = 0; n < steps; ++n) {
    const auto report = solver.step();
    const double scale = report.balance.on_particles.norm();
    if (scale > 0.0) worst_balance = std::max(worst_balance, (report.balance.on_fluid + report.balance.on_particles).norm() / scale);
    ASSERT_GT(report.fluid.pressure_reason, 0) << "step " << n;
  }
  const double v_t = schiller_naumann_terminal_velocity(1e-4, 3000.0, scene.fluid.density, scene.fluid.dynamic_viscosity, 9.81);
  const double v = -engine.particles().velocity[0].z();
  const double slip = solver.sampled_velocity()[0].z() + v;  // u_s − v along gravity, sampled at the last step's start
  std::printf("v = %.5f m/s, slip %.5f m/s, terminal (Schiller-Naumann) %.5f m/s, worst balance %.2e\n", v, slip, v_t, worst_balance);
  // after 6 response times (τ_p = 16.7 ms) the sphere is within e^-6 = 0.25 % of its steady state; −V∇p' adds
  // ~ρ/ρ_p of the weight's share at most (0.3 %)
  EXPECT_NEAR(slip / v_t, 1.0, 0.01);
  EXPECT_LT(worst_balance, 1e-12);  // the same sums over a handful of terms: round-off
  EXPECT_GT(v, 0.5 * v_t);          // it settles (the fluid dragged along by it slows it; see docs/validation.md)
}

// The 12-sphere torus of studies/clumps (d_V = 4.47 mm, ρ_p = 2500 kg/m³) settling flat (its axis along gravity, a
// node of the direction table) in a viscous fluid (ρ = 1000 kg/m³, ν = 1e-4 m²/s) under the clump model: with cells
// of 20 mm all twelve spheres sample one cell, so the clump sees a uniform stream, and its slip must reach the
// terminal velocity that `clumpflow drag --terminal` computes from the exact geometry (drag_report), 0.0512 m/s at
// Re 2.3, within 1 %; it keeps its orientation (no torque by symmetry). The cell is 170 times the clump's volume:
// in model A the clump also feels −V ∇p' of the pressure that carries its own drag in its cell, about V/V_cell of its
// weight (0.6 % here; 10 mm cells, V/V_cell = 4.7 %, left the slip 2.5 % low).
TEST(CoupledSettling, AFlatTorusSlipsAtTheTerminalVelocityOfTheDragCommand) {
  const std::string clump = std::string(CLUMPFLOW_SOURCE_DIR) + "/studies/clumps/torus_12spheres.txt";
  test::BoxScene b;
  b.viscosity = 0.1;
  b.size = {0.06, 0.06, 0.20};
  b.cells = {3, 3, 10};
  b.templates = "    torus: {clump: " + clump + ", material: particle}";
  b.insertion = "    - {template: torus, count: 1, random_orientation: false, region: {low: [0.025999, 0.025999, 0.175999], high: [0.034001, 0.034001, 0.184001]}}";
  b.time = "{step: 1.0e-5, impact_velocity: 0.5, end: 0.4, output_interval: 0.1}";
  b.coupling = "  model: A\n  interval: 10\n  drag: {law: lohse-palzer, voidage_correction: false, direction_table_cells: 8}\n  voidage: {method: centre, minimum: 0.1}";
  const std::string text = test::box_scene_text(b);
  test::CoupledRig rig(text, "flat torus");
  const auto& t = rig.engine.clump_template(0);
  // the principal frame's third axis (largest moment) is the torus axis: along gravity with random_orientation false
  ASSERT_GT(t.principal_inertia[2], 1.5 * t.principal_inertia[1]);
  rig.solver.start();
  const auto steps = static_cast<int>(std::lround(0.4 / rig.solver.fluid_time_step()));
  for (int n = 0; n < steps; ++n) ASSERT_GT(rig.solver.step().fluid.pressure_reason, 0);
  rig.solver.step();
  const auto& particles = rig.engine.particles();
  const auto shares = rig.drag.volume_shares(0);
  Eigen::Vector3d mean_fluid = Eigen::Vector3d::Zero();
  for (std::size_t s = 0; s < shares.size(); ++s) mean_fluid += shares[s] * rig.solver.sampled_velocity()[s];
  const double slip = (mean_fluid - particles.velocity[0]).z();
  // the reference: the drag command's computation, exact descriptors, flow along the torus axis (x of the clump file)
  const auto read = geometry::read_clump_file(clump);
  const auto described = drag_report::describe_clump(read.clump);
  const auto direction = drag_report::describe_direction(described, Eigen::Vector3d::UnitX(), geometry::ShadowingVariant::flux_weighted);
  drag_report::DragReportOptions options;
  options.models = {drag::DragModel::lohse_palzer};
  const auto terminal = drag_report::terminal_velocities(described, direction, {2500.0, 1000.0, 1e-4, 9.81}, options);
  const Eigen::Vector3d axis = particles.orientation[0] * Eigen::Vector3d::UnitZ();
  std::printf("torus: v = %.5f m/s, slip %.5f m/s, drag command %.5f m/s (Re %.3f), axis tilt %.2e rad\n", -particles.velocity[0].z(), slip,
              terminal[0].velocity, terminal[0].reynolds, std::acos(std::min(1.0, std::abs(axis.z()))));
  EXPECT_NEAR(slip / terminal[0].velocity, 1.0, 0.01);
  EXPECT_LT(std::acos(std::min(1.0, std::abs(axis.z()))), 1e-6);
}
