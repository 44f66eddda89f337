// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The keys of summary.json that every run command writes the same way (docs/cli.md, "summary.json"), so a
/// study reads any run alike: command, version, provenance (git describe, build id, scene hash), scene_file,
/// output_folder, command_line, status (how the run ended), resumed (whether a session continued a checkpoint) and
/// wall_seconds (all sessions). A command adds its own sections (inputs, results, the end state) next to them.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace clumpflow {

struct RunIdentity {
  std::string command;                ///< "dem", "ibm"
  std::string version;                ///< the program version
  std::filesystem::path scene_file;
  std::string scene_text;             ///< the scene file's text, for the provenance hash
  std::filesystem::path output_folder;
  std::string command_line;
};

/// The shared keys (an ordered object: a command that writes ordered JSON keeps them first).
[[nodiscard]] nlohmann::ordered_json run_summary_keys(const RunIdentity& run, const std::string& status, bool resumed, double wall_seconds);

}  // namespace clumpflow
