// SPDX-License-Identifier: BSD-3-Clause
// output: field and probe intervals and the start of time averaging, resolved to whole fluid steps, and the DEM
// block's checkpoint and snapshot intervals in fluid steps (a checkpoint holds the coupled state, so it falls on a fluid
// step; so do the particle snapshots).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "scene_readers.hpp"

namespace clumpflow::unresolved::detail {
namespace {

/// round(interval / fluid dt), >= 1; refuses an interval shorter than one fluid step.
std::uint64_t fluid_steps_per(const SceneNode& node, double interval, double fluid_time_step) {
  if (interval < fluid_time_step * (1.0 - 1e-12))
    node.fail(fmt::format("an interval >= the fluid step {:.6g} s (coupling.interval × dem.time.step)", fluid_time_step));
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(interval / fluid_time_step)));
}

}  // namespace

void read_output(const std::optional<SceneNode>& output, UnresolvedScene& scene) {
  const dem_scene::RunControl& run = scene.dem.run;
  const double fluid_dt = scene.coupling.fluid_time_step;
  OutputSpec& spec = scene.output;
  spec.probe_interval = static_cast<double>(run.steps_per_output) * run.time_step;  // the DEM snapshot interval
  spec.fluid_steps_per_probe_row = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(spec.probe_interval / fluid_dt)));
  const auto per_fluid_step = static_cast<std::uint64_t>(scene.coupling.interval);
  spec.fluid_steps_per_checkpoint =
      std::max<std::uint64_t>(1, (run.steps_per_checkpoint + per_fluid_step / 2) / per_fluid_step);  // rounded
  spec.fluid_steps_per_snapshot = std::max<std::uint64_t>(1, (run.steps_per_output + per_fluid_step / 2) / per_fluid_step);
  if (!output) return;
  output->allow_only({"fields", "probes", "average_from"});
  if (const auto fields = output->optional("fields")) {
    spec.field_interval = fields->as_non_negative();
    if (spec.field_interval > 0.0) spec.fluid_steps_per_field_output = fluid_steps_per(*fields, spec.field_interval, fluid_dt);
  }
  if (const auto probes = output->optional("probes")) {
    spec.probe_interval = probes->as_positive();
    spec.fluid_steps_per_probe_row = fluid_steps_per(*probes, spec.probe_interval, fluid_dt);
  }
  if (const auto start = output->optional("average_from")) {
    spec.average_start = start->as_non_negative();
    if (!(*spec.average_start < run.end_time))
      start->fail(fmt::format("a time before the run's end {} s (dem.time.end)", run.end_time));
  }
}

}  // namespace clumpflow::unresolved::detail
