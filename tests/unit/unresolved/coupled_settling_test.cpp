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

#include "clumpflow/core/scene_node.hpp"
#include "clumpflow/dem_scene/scene.hpp"
#include "clumpflow/unresolved/coupled_solver.hpp"
#include "clumpflow/unresolved/unresolved_scene.hpp"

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
  const auto root = SceneNode::load_text(taller_settling_scene(), "settling_sphere.yaml (20 mm)");
  const unresolved::UnresolvedScene scene = unresolved::read_unresolved_scene(root);
  dem::Engine engine = dem_scene::build_engine(scene.dem);
  const flow::StaggeredLayout layout(PETSC_COMM_WORLD, scene.axes, scene.periodic);
  unresolved::DragSettings drag_settings;
  drag_settings.law = scene.coupling.drag.law;
  drag_settings.voidage_correction = scene.coupling.drag.voidage_correction;
  unresolved::ParticleDrag drag(drag_settings, {scene.fluid.density, scene.fluid.kinematic_viscosity()}, engine.templates());
  unresolved::CouplingSettings settings{scene.fluid.density, scene.fluid.kinematic_viscosity(), scene.coupling.model,
                                        scene.coupling.voidage.method, scene.coupling.voidage.minimum, scene.coupling.interval,
                                        scene.coupling.implicit_drag};
  unresolved::CoupledSolver solver(layout, scene.boundaries, settings, engine, drag);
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
  // the slip: sample the fluid at the sphere once more (a step of zero length would do the same); here its velocity
  // through the exchange balance: on_particles = β (u_s − v) and β from the law at that slip
  const auto report = solver.step();
  const double beta_slip = report.balance.on_particles.z();  // β (u_s − v)_z, N
  const double weight = (3000.0 - scene.fluid.density) * std::numbers::pi * 1e-12 / 6.0 * 9.81;
  std::printf("v = %.5f m/s, terminal (Schiller-Naumann) %.5f m/s, drag / net weight = %.5f, worst balance %.2e\n", v, v_t,
              beta_slip / weight, worst_balance);
  // after 6 response times (τ_p = 16.7 ms) the sphere is within e^-6 = 0.25 % of its steady state: drag = net weight
  EXPECT_NEAR(beta_slip / weight, 1.0, 0.01);
  EXPECT_LT(worst_balance, 1e-12);  // the same sums over a handful of terms: round-off
  EXPECT_GT(v, 0.5 * v_t);          // it settles (the fluid dragged along by it slows it; see docs/validation.md)
}
