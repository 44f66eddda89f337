// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/core/run_summary.hpp"

#include "clumpflow/core/provenance.hpp"

namespace clumpflow {

nlohmann::ordered_json run_summary_keys(const RunIdentity& run, const std::string& status, bool resumed, double wall_seconds) {
  nlohmann::ordered_json keys;
  keys["command"] = run.command;
  keys["version"] = run.version;
  keys["provenance"] = provenance_json(run.version, run.scene_text);
  keys["scene_file"] = run.scene_file.string();
  keys["output_folder"] = run.output_folder.string();
  keys["command_line"] = run.command_line;
  keys["status"] = status;
  keys["resumed"] = resumed;
  keys["wall_seconds"] = wall_seconds;
  return keys;
}

}  // namespace clumpflow
