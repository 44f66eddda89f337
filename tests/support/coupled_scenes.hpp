// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Scene texts of the coupled solver's tests: a walled box of fluid with soft particles of one material, and the
// settling column several tests share.
#include <fmt/format.h>

#include <array>
#include <string>

namespace clumpflow::test {

struct BoxScene {
  double fluid_density = 1000.0;             ///< kg/m³
  double viscosity = 1e-3;                   ///< dynamic, Pa s
  std::array<double, 3> size{};              ///< m, from the origin
  std::array<int, 3> cells{};
  std::string bottom = "{type: wall}";       ///< the z- boundary
  std::string top = "{type: wall}";          ///< the z+ boundary
  double particle_density = 2500.0;          ///< kg/m³
  std::string templates;                     ///< the templates block's entries, one per line, indented 4
  std::string insertion;                     ///< the insertion list's entries, each "    - {...}"
  std::string time;                          ///< the DEM time block as a flow map
  std::string coupling;                      ///< the coupling block's entries, indented 2
};

inline std::string box_scene_text(const BoxScene& b) {
  return fmt::format(R"(
fluid: {{density: {}, viscosity: {}}}
grid:
  x: {{low: 0, high: {}, cells: {}}}
  y: {{low: 0, high: {}, cells: {}}}
  z: {{low: 0, high: {}, cells: {}}}
boundaries:
  x-: {{type: wall}}
  x+: {{type: wall}}
  y-: {{type: wall}}
  y+: {{type: wall}}
  z-: {}
  z+: {}
dem:
  materials:
    particle: {{youngs_modulus: 5.0e6, poisson_ratio: 0.45, density: {}, restitution: 0.3, friction: 0.5}}
    wall: {{youngs_modulus: rigid, poisson_ratio: 0.45, restitution: 0.3, friction: 0.5}}
  templates:
{}
  walls:
    box: {{type: box, low: [0, 0, 0], high: [{}, {}, {}], material: wall}}
  insertion:
{}
  gravity: [0, 0, -9.81]
  time: {}
coupling:
{}
)",
                     b.fluid_density, b.viscosity, b.size[0], b.cells[0], b.size[1], b.cells[1], b.size[2], b.cells[2], b.bottom, b.top,
                     b.particle_density, b.templates, b.size[0], b.size[1], b.size[2], b.insertion, b.time, b.coupling);
}

/// 600 beads of 1 mm settling against a weak upflow (velocity inlet at the bottom, pressure outlet on top) in a
/// 20 × 20 × 40 mm column of 2.5 mm cells, Di Felice drag.
inline std::string settling_column(const std::string& model, const std::string& voidage_method, double inflow = 0.002) {
  BoxScene b;
  b.viscosity = 0.05;
  b.size = {0.02, 0.02, 0.04};
  b.cells = {8, 8, 16};
  b.bottom = fmt::format("{{type: velocity_inlet, velocity: [0, 0, {}]}}", inflow);
  b.top = "{type: pressure_outlet}";
  b.templates = "    bead: {diameter: 1.0e-3, material: particle}";
  b.insertion = "    - {template: bead, count: 600, region: {low: [0.002, 0.002, 0.01], high: [0.018, 0.018, 0.035]}}";
  b.time = "{step: 1.0e-5, impact_velocity: 0.2, end: 0.03, output_interval: 0.01}";
  b.coupling = fmt::format("  model: {}\n  interval: 10\n  drag: {{law: di-felice}}\n  voidage: {{method: {}, minimum: 0.3}}", model, voidage_method);
  return box_scene_text(b);
}

}  // namespace clumpflow::test
