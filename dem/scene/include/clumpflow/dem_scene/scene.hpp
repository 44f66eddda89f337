// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief A DEM scene (docs/dem_scene.md): materials, clump templates, walls, insertions, gravity, contact
/// settings and run control, read strictly from one YAML file, and the Engine built from it.
/// Every bad key or value is refused with file:line:col (key.path), the value and the expectation (InputError).
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "clumpflow/core/scene_node.hpp"
#include "clumpflow/dem/engine.hpp"
#include "clumpflow/dem/insertion.hpp"
#include "clumpflow/dem/material.hpp"
#include "clumpflow/dem/rate_insertion.hpp"
#include "clumpflow/dem/time_step.hpp"

namespace clumpflow::dem_scene {

/// One `insertion:` entry with a `count`: placed at t = 0. `request` holds every setting (its template_index is
/// the first template of `distribution`), `distribution` the templates and number fractions (one: fraction 1).
struct Insertion {
  std::string template_name;  ///< the template, or the names of `templates:` joined by ", "
  dem::InsertionRequest request;
  std::vector<dem::TemplateFraction> distribution;
  std::string count_location;  ///< "<file>:<line>:<col> (insertion[k].count)"
};

/// One `insertion:` entry with a `rate`: batches during the run (dem::RateInsertion).
struct RateInsertionEntry {
  std::string template_name;  ///< as Insertion::template_name
  std::size_t index = 0;      ///< k of insertion[k]
  dem::RateInsertionSettings settings;
};

/// The `time:` block, resolved to whole numbers of steps.
struct RunControl {
  double time_step = 0.0;                        ///< s (given, or rayleigh_fraction × the Rayleigh time)
  std::optional<double> rayleigh_fraction;       ///< when the step was given as a fraction
  double end_time = 0.0;                         ///< s, as written
  std::uint64_t total_steps = 0;                 ///< ceil(end / dt)
  std::uint64_t steps_per_output = 0;            ///< round(output_interval / dt), >= 1
  std::uint64_t steps_per_checkpoint = 0;        ///< round(checkpoint_interval / dt), >= 1
  double impact_velocity = 0.0;                  ///< m/s, for the Hertz-time check
  bool force = false;                            ///< run even above the time-step limits
  dem::TimeStepReport time_step_report;          ///< against the templates and walls of the scene
  bool within_time_step_limits = true;
};

struct Scene {
  std::filesystem::path file;
  std::string file_text;  ///< the scene file's text, hashed into summary.json's provenance
  dem::MaterialTable materials;
  std::vector<dem::ClumpTemplate> templates;  ///< index = template index of the engine
  std::vector<std::string> template_sources;  ///< "sphere, diameter 0.002 m" or the clump file path
  std::vector<dem::Wall> walls;
  std::vector<Insertion> insertions;                ///< at t = 0, in list order
  std::vector<RateInsertionEntry> rate_insertions;  ///< during the run, in list order
  dem::EngineSettings settings;  ///< gravity, contact settings, skin, time step
  RunControl run;
  nlohmann::json echo;  ///< the scene file as JSON (inputs echoed into summary.json)
};

/// Reads and checks the whole scene, including the time step against the engine's limits
/// (dem::check_time_step, refused unless `time.force: true`). Throws InputError.
[[nodiscard]] Scene read_scene(const std::filesystem::path& file);

/// The same from a block already parsed: the root of a `clumpflow dem` scene file, or the `dem:` block of a
/// CFD-DEM scene (docs/unresolved_scene.md), whose messages then name `dem.materials...`. Relative paths (clump
/// and mesh files) are relative to the folder of the file the block was read from. `file` is the block's source,
/// `file_text` that whole file's text, `echo` the block alone.
[[nodiscard]] Scene read_scene(const SceneNode& block);

/// The engine with the scene's materials, templates and walls, and no particles.
[[nodiscard]] dem::Engine build_empty_engine(const Scene& scene);

/// build_empty_engine() plus every insertion at t = 0 (not the rate insertions' batches). Throws InputError (at
/// the insertion's count) when a region cannot hold the requested number of clumps.
[[nodiscard]] dem::Engine build_engine(const Scene& scene);

/// The scene's rate insertions, none done yet (the run loop calls insert_due after each step, and once at t = 0).
[[nodiscard]] std::vector<dem::RateInsertion> make_rate_insertions(const Scene& scene);

/// What must not change between a run and its --resume: the scene echo without the run-length keys
/// (time.end, time.output_interval, time.checkpoint_interval), plus each template's sphere count and mass
/// (a clump file may change under the same name). Compact JSON text.
[[nodiscard]] std::string physics_fingerprint(const Scene& scene);

}  // namespace clumpflow::dem_scene
