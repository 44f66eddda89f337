// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief One coupled CFD-DEM run (`clumpflow unresolved SCENE.yaml`, docs/cli.md and docs/unresolved.md, "Run"):
/// builds the DEM engine, the grid, the drag and the coupled solver from the scene, steps it to dem.time.end with the
/// DEM's rate insertions, and writes into the run folder the fluid fields (fields_<k>.h5 + fields.xdmf), the particle
/// snapshots of `clumpflow dem` (particles_<k>.h5 + particles.xdmf), probes.csv, checkpoints (checkpoint.h5, atomic;
/// --resume continues bit for bit on the same number of ranks) and summary.json, with progress on stderr. Guards after
/// every step: a finite fluid velocity, CFL below 1, converged linear solves, a finite DEM state, and the explicit
/// drag's stability; a failed guard stops the run with its step, time and place, keeps the last good checkpoint and
/// writes status "diverged". PETSc must be initialised; every rank calls it.
#include <filesystem>
#include <string>

#include "clumpflow/unresolved/unresolved_scene.hpp"

namespace clumpflow::unresolved {

struct UnresolvedRunOptions {
  std::filesystem::path output_directory;  ///< the run folder (the command defaults it to <scene stem>_output)
  std::string version;
  std::string command_line;        ///< echoed into summary.json
  double progress_interval = 2.0;  ///< wall seconds between progress lines on stderr (rank 0); <= 0: none
  bool resume = false;             ///< continue from output_directory/checkpoint.h5
  bool overwrite = false;          ///< replace a previous run in output_directory (else a used folder is refused)
};

enum class UnresolvedRunStatus { finished, diverged };

/// Runs the scene. Bad input (a used folder, insertions that do not fit, unused PETSc options, a resume without a
/// matching checkpoint or with changed physics) throws InputError before anything is written.
UnresolvedRunStatus run_unresolved_scene(const UnresolvedScene& scene, const UnresolvedRunOptions& options);

}  // namespace clumpflow::unresolved
