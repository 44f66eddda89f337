// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief `clumpflow dem SCENE.yaml`: reads the scene, builds the engine (or restores the last checkpoint with
/// --resume), runs to the end time writing snapshots, the XDMF file, checkpoints and summary.json, with progress
/// on stderr. A non-finite state stops the run at the step it appears: the error (step, particle) is reported,
/// summary.json says finished: false, and the last checkpoint and snapshots stay as they were.
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

namespace clumpflow::dem_run {

struct RunOptions {
  std::filesystem::path scene_file;
  std::optional<std::filesystem::path> output_directory;  ///< default: default_output_directory(scene_file)
  bool resume = false;
  bool overwrite = false;
  double progress_interval = 2.0;  ///< s of wall time between progress lines; <= 0: none
  std::string version;
  std::string command_line;  ///< echoed into summary.json
};

/// Returns 0 when the end time was reached, 1 when the run stopped on a non-finite state.
/// Throws InputError for bad input (nothing written then) and std::exception for other failures.
int run_dem(const RunOptions& options, std::ostream& out, std::ostream& log);

}  // namespace clumpflow::dem_run
