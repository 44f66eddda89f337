// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// summary.json of a coupled run (docs/cli.md, `clumpflow unresolved`): the keys every run writes, then the run's own.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "clumpflow/dem/engine.hpp"
#include "clumpflow/dem/rate_insertion.hpp"
#include "clumpflow/flow/staggered_layout.hpp"
#include "clumpflow/unresolved/unresolved_run.hpp"
#include "clumpflow/unresolved/unresolved_scene.hpp"
#include "probes.hpp"
#include "run_checkpoint.hpp"

namespace clumpflow::unresolved::run {

struct SummaryInput {
  const UnresolvedScene& scene;
  const UnresolvedRunOptions& options;
  const dem::Engine& engine;
  const flow::StaggeredLayout& layout;
  const RunRecord& record;  ///< its totals with this session's wall time
  const std::vector<dem::RateInsertion>& rate_insertions;
  std::string status;  ///< "finished", "diverged", "incomplete"
  std::optional<std::string> failure;
  bool resumed = false;
  std::optional<std::uint64_t> resumed_from_step;
  std::optional<std::uint64_t> checkpoint_step;
  std::optional<ProbeValues> last_probe;  ///< measured at the end (or the last row)
  int ranks = 1;
  std::string petsc_options;
};

[[nodiscard]] nlohmann::ordered_json make_run_summary(const SummaryInput& input);

}  // namespace clumpflow::unresolved::run
