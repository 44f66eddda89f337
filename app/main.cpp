// SPDX-License-Identifier: BSD-3-Clause
// clumpflow: drag of non-spherical particles, resolved and modelled. Thin driver: every command
// lives in commands/; bad input becomes one line on stderr and exit status 2.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>
#include <vector>

#include "clumpflow/core/input_error.hpp"
#include "command_support.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  using namespace clumpflow;
  CLI::App app{"clumpflow " CLUMPFLOW_VERSION ": drag of multi-sphere clumps, from the Lohse-Palzer model and classic correlations",
               "clumpflow"};
  app.set_version_flag("--version", CLUMPFLOW_VERSION);
  app.require_subcommand(1);
  auto* clump = app.add_subcommand("clump", "Inspect or generate clump files");
  clump->require_subcommand(1);

  auto* study = app.add_subcommand("study", "Run a study: many runs gathered into one table");
  study->require_subcommand(1);

  const std::vector<app::Command> commands = {
      app::register_clump_info(*clump),
      app::register_clump_make(*clump),
      app::register_drag(app),
      app::register_dem(app),
      app::register_ibm(app),
      app::register_unresolved(app),
      app::register_study_aoa_sweep(*study),
  };

  app::record_command_line(argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() == 0) return app.exit(error);
    std::cerr << "clumpflow: " << error.what() << " (run with --help for usage)\n";
    return kInputErrorExitStatus;
  }
  try {
    for (const auto& command : commands) {
      if (command.subcommand->parsed()) return command.action();
    }
    std::cerr << "clumpflow: no command chosen (run with --help for usage)\n";
    return kInputErrorExitStatus;
  } catch (const InputError& error) {
    std::cerr << "clumpflow: " << error.what() << '\n';
    return kInputErrorExitStatus;
  } catch (const std::exception& error) {
    std::cerr << "clumpflow: error: " << error.what() << '\n';
    return 1;
  }
}
