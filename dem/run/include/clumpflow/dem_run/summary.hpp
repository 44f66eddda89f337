// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief summary.json of a DEM run (architecture: every run writes one; studies read summaries, never logs).
/// Keys are documented in docs/cli.md (`clumpflow dem`) and are only ever added.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "clumpflow/dem/engine.hpp"
#include "clumpflow/dem/rate_insertion.hpp"
#include "clumpflow/dem_run/checkpoint.hpp"
#include "clumpflow/dem_scene/scene.hpp"

namespace clumpflow::dem_run {

struct SummaryInput {
  const dem_scene::Scene& scene;
  const dem::Engine& engine;
  const RunRecord& record;
  std::filesystem::path output_directory;
  std::string version;
  double wall_seconds = 0.0;             ///< all sessions of the run
  std::optional<std::uint64_t> checkpoint_step;  ///< of the last checkpoint written, if any
  bool finished = false;                 ///< reached the end time
  std::optional<std::string> failure;    ///< why the run stopped early (non-finite state)
  const std::vector<dem::RateInsertion>* rate_insertions = nullptr;  ///< the scene's, with their counters
  std::string command_line;              ///< as the user typed it (app/command_support.hpp)
  bool resumed = false;                  ///< this session continued a checkpoint
};

[[nodiscard]] nlohmann::json make_summary(const SummaryInput& input);

}  // namespace clumpflow::dem_run
