// SPDX-License-Identifier: BSD-3-Clause
// `clumpflow ibm SCENE.yaml [-o DIR] [--quiet] [--resume] [PETSc options]`: the resolved drag of a fixed body.
#include <fmt/format.h>

#include <memory>

#include "clumpflow/core/scene_node.hpp"
#include "clumpflow/ibm/ibm_run.hpp"
#include "clumpflow/ibm/ibm_scene.hpp"
#include "commands.hpp"
#include "clumpflow/core/petsc_session.hpp"

namespace clumpflow::app {
namespace {

struct IbmCommandOptions {
  std::string scene;
  std::string output;
  bool quiet = false;
  bool resume = false;
};

std::filesystem::path default_output(const std::filesystem::path& scene) {
  return scene.parent_path() / (scene.stem().string() + "_ibm");
}

int run_ibm_command(const IbmCommandOptions& options, const std::vector<std::string>& extras) {
  const auto root = SceneNode::load_file(options.scene);
  const auto scene = ibm::read_ibm_scene(root);
  const PetscSession petsc(extras);
  ibm::IbmRunOptions run;
  run.output_directory = options.output.empty() ? default_output(options.scene) : std::filesystem::path(options.output);
  run.version = CLUMPFLOW_VERSION;
  run.command_line = "clumpflow ibm " + options.scene;
  for (const auto& word : extras) run.command_line += " " + word;
  run.progress = !options.quiet;
  run.resume = options.resume;
  const auto status = ibm::run_ibm_scene(scene, run);
  return status == ibm::RunStatus::diverged ? 1 : 0;
}

}  // namespace

Command register_ibm(CLI::App& app) {
  auto options = std::make_shared<IbmCommandOptions>();
  auto* command = app.add_subcommand("ibm", "Resolved drag of a fixed body (immersed boundary, PETSc); extra -options go to PETSc");
  command->add_option("scene", options->scene, "Scene file (YAML; docs/ibm_scene.md)")->required()->check(CLI::ExistingFile);
  command->add_option("-o,--output", options->output, "Output folder (default: <scene>_ibm next to the scene)");
  command->add_flag("--quiet", options->quiet, "No progress lines on stderr");
  command->add_flag("--resume", options->resume, "Continue from the output folder's checkpoint.h5 (same scene up to end.max_time, same ranks)");
  command->allow_extras();
  return {command, [options, command] { return run_ibm_command(*options, command->remaining()); }};
}

}  // namespace clumpflow::app
