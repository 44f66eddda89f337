// SPDX-License-Identifier: BSD-3-Clause
// `clumpflow study aoa-sweep STUDY.yaml [-o DIR] [--quiet] [PETSc options]`: resolved references over angles and Re.
#include <fmt/format.h>

#include <memory>

#include "clumpflow/core/scene_node.hpp"
#include "clumpflow/studies/aoa_sweep.hpp"
#include "command_support.hpp"
#include "commands.hpp"
#include "clumpflow/core/petsc_session.hpp"

namespace clumpflow::app {
namespace {

struct AoaSweepOptions {
  std::string study;
  std::string output;
  bool quiet = false;
};

int run_aoa_sweep_command(const AoaSweepOptions& options, const std::vector<std::string>& extras) {
  const auto sweep = studies::read_aoa_sweep(SceneNode::load_file(options.study));
  const PetscSession petsc(extras);
  ibm::IbmRunOptions run;
  const std::filesystem::path study(options.study);
  run.output_directory = options.output.empty() ? study.parent_path() / (study.stem().string() + "_sweep") : std::filesystem::path(options.output);
  run.version = CLUMPFLOW_VERSION;
  run.command_line = command_line();
  run.progress_interval = options.quiet ? 0.0 : 5.0;
  const auto progress = studies::run_aoa_sweep(sweep, run);
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  if (rank == 0) {
    std::fprintf(stderr, "clumpflow study aoa-sweep: %zu run, %zu skipped (finished before), %zu diverged; table %s\n", progress.run,
                 progress.skipped, progress.diverged, (run.output_directory / "aoa_table.csv").c_str());
  }
  return progress.diverged > 0 ? 1 : 0;
}

}  // namespace

Command register_study_aoa_sweep(CLI::App& study) {
  auto options = std::make_shared<AoaSweepOptions>();
  auto* command = study.add_subcommand("aoa-sweep", "Resolved c_D, c_L, c_T of one body over angles of attack and Reynolds numbers (resumable)");
  command->add_option("study", options->study, "Study file (YAML: scene + sweep; docs/ibm_scene.md)")->required()->check(CLI::ExistingFile);
  command->add_option("-o,--output", options->output, "Output folder (default: <study>_sweep next to the study file)");
  command->add_flag("--quiet", options->quiet, "No progress lines on stderr");
  command->allow_extras();
  return {command, [options, command] { return run_aoa_sweep_command(*options, command->remaining()); }};
}

}  // namespace clumpflow::app
