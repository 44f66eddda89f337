// SPDX-License-Identifier: BSD-3-Clause
// Cost of the coupling's drag per sphere (unresolved/particle_drag.hpp; docs/unresolved.md, "Drag per sphere"): every
// law on a DEM engine of rigid tori (12 overlapping spheres r = 1 mm on a 3 mm ring, bench/dem_settling_scenes.hpp) at
// random orientations, velocities and spins in a sheared stream with a varying fluid fraction. Prints the construction
// time (tables) and ns per sphere of evaluate(); asserts nothing. Usage:
//   particle_drag_benchmark [clumps] [repeats] [direction_table_cells]   (defaults: 1000 50 8)
#include <fmt/format.h>

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "clumpflow/unresolved/particle_drag.hpp"
#include "dem_settling_scenes.hpp"

int main(int argc, char** argv) {
  using namespace clumpflow;
  const std::size_t clumps = argc > 1 ? std::stoul(argv[1]) : 1000;
  const int repeats = argc > 2 ? std::stoi(argv[2]) : 50;
  const int cells = argc > 3 ? std::stoi(argv[3]) : 8;

  dem::MaterialTable materials;
  const std::size_t m = materials.add(bench::settling_material());
  dem::EngineSettings settings;
  settings.time_step = 1e-5;
  dem::Engine engine(materials, settings);
  const std::size_t t = engine.add_template(dem::make_clump_template(bench::torus_clump(), materials, m));
  std::mt19937 random(7);
  std::normal_distribution<double> gaussian;
  const std::size_t side = static_cast<std::size_t>(std::ceil(std::cbrt(static_cast<double>(clumps))));
  for (std::size_t k = 0; k < clumps; ++k) {  // a lattice of 1 cm: the tori (outer radius 4 mm) do not touch
    const Eigen::Vector3d x(0.01 * static_cast<double>(k % side), 0.01 * static_cast<double>(k / side % side),
                            0.01 * static_cast<double>(k / (side * side)));
    const Eigen::Quaterniond q = Eigen::Quaterniond(gaussian(random), gaussian(random), gaussian(random), gaussian(random)).normalized();
    const Eigen::Vector3d v = 0.05 * Eigen::Vector3d(gaussian(random), gaussian(random), gaussian(random));
    const Eigen::Vector3d omega = 50.0 * Eigen::Vector3d(gaussian(random), gaussian(random), gaussian(random));
    engine.add_particle({t, x, q, v, omega});
  }
  engine.prepare();
  const dem::Spheres& spheres = engine.spheres();
  std::vector<Eigen::Vector3d> velocity(spheres.size());
  std::vector<double> fraction(spheres.size());
  std::vector<double> beta(spheres.size());
  auto sample = [&](double phase) {  // a sheared, turning stream; eps in [0.45, 0.95]
    for (std::size_t s = 0; s < spheres.size(); ++s) {
      const Eigen::Vector3d& x = spheres.position[s];
      velocity[s] = Eigen::Vector3d(0.2 * std::cos(phase) + 5.0 * x.z(), 0.2 * std::sin(phase), -0.05 + 3.0 * x.x());
      fraction[s] = 0.7 + 0.25 * std::sin(300.0 * x.x() + 200.0 * x.y() + phase);
    }
  };
  fmt::print("clumps = {}\nspheres = {}\nrepeats = {}\ndirection_table_cells = {}\n", engine.particles().size(), spheres.size(), repeats, cells);
  const drag::FluidProperties water{1000.0, 1e-6};
  for (std::string_view name : unresolved::drag_law_names()) {
    unresolved::DragSettings drag_settings;
    drag_settings.law = *unresolved::find_drag_law(name);
    drag_settings.direction_table_cells = cells;
    const auto built = std::chrono::steady_clock::now();
    unresolved::ParticleDrag drag(drag_settings, water, engine.templates());
    const double construction = std::chrono::duration<double>(std::chrono::steady_clock::now() - built).count();
    sample(0.0);
    unresolved::DragReport report = drag.evaluate(engine, velocity, fraction, beta);  // warm-up
    double seconds = 0.0, cpu_seconds = 0.0, checksum = 0.0;
    for (int r = 0; r < repeats; ++r) {
      sample(0.1 * (r + 1));  // new directions every repeat (not timed)
      const auto start = std::chrono::steady_clock::now();
      const std::clock_t cpu_start = std::clock();
      report = drag.evaluate(engine, velocity, fraction, beta);
      cpu_seconds += static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      for (double b : beta) checksum += b;
    }
    const double evaluations = static_cast<double>(repeats) * static_cast<double>(spheres.size());
    fmt::print("{:<18} construction_s = {:8.3f}  ns_per_sphere = {:7.1f}  cpu_ns_per_sphere = {:7.1f}  largest_Re = {:6.1f}  "
               "clamped = {}  mean_beta = {:.4e} kg/s\n",
               name, construction, 1e9 * seconds / evaluations, 1e9 * cpu_seconds / evaluations, report.largest_reynolds,
               report.clamped, checksum / evaluations);
  }
  return 0;
}
