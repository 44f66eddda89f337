// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Test scenes of `clumpflow unresolved` made from studies/unresolved/settling_sphere.yaml (one sphere of 100 µm
// settling in a closed 1.2 × 1.2 × 8 mm box, fluid dt 1e-5 s), and reading a coupled run's checkpoint back.
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

#include "clumpflow/core/hdf5_file.hpp"

namespace clumpflow::test {

struct SettlingOptions {
  std::string end = "0.005";                  ///< dem.time.end, s
  std::string checkpoint_interval = "0.0025"; ///< dem.time.checkpoint_interval, s
  std::string output_interval = "1.0e-3";     ///< dem.time.output_interval (snapshots, probe rows), s
  std::string output = "output: {fields: 0.0025, average_from: 0.002}\n";  ///< replaces the file's output block
  std::string probes = "probes:\n  pressure_drop: {axis: z, low: 0.0005, high: 0.0075}\n  bed_height: {axis: z}\n";
  bool rate_insertion = false;  ///< add spheres at 2000 per second in batches every 1 ms above the first
  std::string coupling_extra;   ///< appended inside the coupling block (e.g. "  implicit_drag: false\n")
};

inline std::string settling_scene(const SettlingOptions& options = {}) {
  std::ifstream in(std::string(CLUMPFLOW_SOURCE_DIR) + "/studies/unresolved/settling_sphere.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = std::regex_replace(text, std::regex("end: 0.05 "), "end: " + options.end + " ");
  text = std::regex_replace(text, std::regex("checkpoint_interval: 0.01"), "checkpoint_interval: " + options.checkpoint_interval);
  text = std::regex_replace(text, std::regex("output_interval: 1.0e-3 "), "output_interval: " + options.output_interval + " ");
  if (options.rate_insertion) {
    text = std::regex_replace(text, std::regex("  gravity: \\[0, 0, -9.81\\]"),
                              "    - {template: sphere, rate: 2000, interval: 0.001, region: {low: [2.0e-4, 2.0e-4, 5.0e-3], high: [1.0e-3, 1.0e-3, 6.5e-3]}, "
                              "seed: 4}\n  gravity: [0, 0, -9.81]");
  }
  if (!options.coupling_extra.empty())
    text = std::regex_replace(text, std::regex("  implicit_drag: true\n"), "  implicit_drag: true\n" + options.coupling_extra);
  text = text.substr(0, text.find("\noutput:") + 1) + options.probes + options.output;
  return text;
}

/// The datasets of a coupled run's checkpoint that the next step reads (fluid, ε, averages, DEM particles).
inline const char* const kCheckpointDatasets[] = {"velocity",         "pressure",          "potential",          "previous_convection",
                                                  "fluid_fraction",   "velocity_sum",      "pressure_sum",       "fraction_sum",
                                                  "dem/particles/id", "dem/particles/position", "dem/particles/orientation",
                                                  "dem/particles/velocity", "dem/particles/angular_momentum", "dem/particles/angular_velocity",
                                                  "dem/particles/force", "dem/particles/torque"};

/// "" when every dataset of kCheckpointDatasets and the run's step and time are equal bit for bit, else the first
/// that is not.
inline std::string checkpoint_difference(const std::string& a_path, const std::string& b_path) {
  const hdf5::File a = hdf5::File::open_read_only(a_path), b = hdf5::File::open_read_only(b_path);
  for (const char* name : kCheckpointDatasets) {
    if (std::string(name) == "dem/particles/id") {
      if (a.read_uint64(name).values != b.read_uint64(name).values) return name;
      continue;
    }
    const auto x = a.read_doubles(name), y = b.read_doubles(name);
    if (x.shape != y.shape || x.values != y.values) return name;  // == on doubles: bit for bit (no NaN here)
  }
  if (a.uint64_attribute("run", "fluid_steps") != b.uint64_attribute("run", "fluid_steps")) return "run fluid_steps";
  if (a.double_attribute("run", "time") != b.double_attribute("run", "time")) return "run time";
  if (a.uint64_attribute("run", "averaged_steps") != b.uint64_attribute("run", "averaged_steps")) return "run averaged_steps";
  return "";
}

}  // namespace clumpflow::test
