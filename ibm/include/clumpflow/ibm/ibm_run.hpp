// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief One resolved run (`clumpflow ibm SCENE.yaml`): places the body, builds the grid, steps the
/// flow to the scene's end criterion and writes summary.json, forces.csv (and fields on request) into
/// the output folder. PETSc must be initialised; every rank calls it.
#include <filesystem>
#include <string>

#include "clumpflow/ibm/ibm_scene.hpp"

namespace clumpflow::ibm {

struct IbmRunOptions {
  std::filesystem::path output_directory;
  std::string version;
  std::string command_line;
  double progress_interval = 5.0;  ///< wall seconds between progress lines on stderr (rank 0); 0: none
  bool resume = false;   ///< continue from output_directory/checkpoint.h5 (same scene up to end.max_time and
                         ///< output.checkpoint_interval, same ranks)
  bool overwrite = false;  ///< replace a previous run in output_directory (else a used folder is refused)
};

enum class RunStatus { converged, max_time_reached, diverged };

/// Runs the scene. Bad input (scene values the grid or body cannot take, unused PETSc options, a resume
/// without a matching checkpoint) throws InputError before anything is written. Checkpoints every
/// output.checkpoint_interval and at the end (run_checkpoint.hpp). A diverging run writes its summary with status "diverged" and
/// the step, location and cause, keeps the force history of the steps before, and returns `diverged`.
RunStatus run_ibm_scene(const IbmScene& scene, const IbmRunOptions& options);

}  // namespace clumpflow::ibm
