// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Each command registers its CLI11 subcommand and the action run when it is chosen.
#include <CLI/CLI.hpp>
#include <functional>

namespace clumpflow::app {

using CommandAction = std::function<int()>;

struct Command {
  CLI::App* subcommand = nullptr;  ///< chosen when subcommand->parsed()
  CommandAction action;
};

/// `clumpflow clump info FILE [--json]`
Command register_clump_info(CLI::App& clump);

/// `clumpflow clump make SHAPE [shape options] --spheres N -o FILE`
Command register_clump_make(CLI::App& clump);

/// `clumpflow drag FILE --re RE (--angle DEG | --dir X,Y,Z) ...` and its sweep form
Command register_drag(CLI::App& app);

/// `clumpflow dem SCENE.yaml [-o DIR] [--resume | --overwrite]`
Command register_dem(CLI::App& app);

/// `clumpflow ibm SCENE.yaml [-o DIR] [PETSc options]`
Command register_ibm(CLI::App& app);

/// `clumpflow unresolved SCENE.yaml [-o DIR] [--resume | --overwrite] [PETSc options]`
Command register_unresolved(CLI::App& app);

/// `clumpflow study aoa-sweep STUDY.yaml [-o DIR] [PETSc options]`
Command register_study_aoa_sweep(CLI::App& study);

}  // namespace clumpflow::app
