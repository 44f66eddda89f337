// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The angle-of-attack sweep (`clumpflow study aoa-sweep STUDY.yaml`): one resolved run per
/// (Re, angle) of one body, each in its own folder, gathered into one reference table (CSV and HDF5)
/// with every run's metadata. Resumable: a case whose summary.json says it finished is not run again,
/// so a killed sweep continues where it stopped (the interrupted case continues from its last checkpoint; a case
/// that left none, or diverged, starts again).
/// Schema: docs/ibm_scene.md, "Sweeps".
#include <filesystem>
#include <string>
#include <vector>

#include "clumpflow/ibm/ibm_run.hpp"
#include "clumpflow/ibm/ibm_scene.hpp"

namespace clumpflow::studies {

struct AoaSweep {
  ibm::IbmScene scene;                  ///< body, domain, resolution, end criterion shared by all cases
  std::vector<double> reynolds;    ///< > 0
  std::vector<double> angles;      ///< degrees, flow e = (cos, sin, 0) in the body frame
};

/// Reads a study file: `scene:` (an ibm scene without `flow`) and `sweep: {reynolds: [...], angles: [...]}`.
[[nodiscard]] AoaSweep read_aoa_sweep(const SceneNode& root);

/// Folder name of one case, e.g. "re100_angle30".
[[nodiscard]] std::string sweep_case_name(double reynolds, double angle);

struct SweepProgress {
  std::size_t run = 0, skipped = 0, diverged = 0;
};

/// Runs the missing cases into <output>/<case>/ and writes <output>/aoa_table.csv and aoa_table.h5.
SweepProgress run_aoa_sweep(const AoaSweep& sweep, const ibm::IbmRunOptions& options);

}  // namespace clumpflow::studies
