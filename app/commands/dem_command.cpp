// SPDX-License-Identifier: BSD-3-Clause
// `clumpflow dem SCENE.yaml [-o DIR] [--resume | --overwrite] [--progress-interval S | --quiet]`: runs a DEM scene
// (docs/dem_scene.md, docs/cli.md).
#include <iostream>
#include <memory>

#include "clumpflow/dem_run/run.hpp"
#include "command_support.hpp"
#include "commands.hpp"

namespace clumpflow::app {

Command register_dem(CLI::App& app) {
  auto options = std::make_shared<RunCommandOptions>();
  auto* command = app.add_subcommand("dem", "Run a DEM scene: snapshots (HDF5 + XDMF), checkpoints, summary.json");
  command->add_option("scene", options->scene, "Scene file (YAML; docs/dem_scene.md)")->required();
  add_run_options(*command, *options);
  return {command, [options] {
            dem_run::RunOptions run;
            run.scene_file = options->scene;
            if (!options->output.empty()) run.output_directory = options->output;
            run.resume = options->resume;
            run.overwrite = options->overwrite;
            run.progress_interval = options->quiet ? 0.0 : options->progress_interval;
            run.version = CLUMPFLOW_VERSION;
            run.command_line = command_line();
            return dem_run::run_dem(run, std::cout, std::cerr);
          }};
}

}  // namespace clumpflow::app
