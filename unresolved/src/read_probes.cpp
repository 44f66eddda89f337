// SPDX-License-Identifier: BSD-3-Clause
// probes: the pressure drop between two planes and the bed height, along an axis of the grid (default z).
#include <fmt/format.h>

#include "scene_readers.hpp"

namespace clumpflow::unresolved::detail {
namespace {

int read_probe_axis(const SceneNode& probe) { return probe.has("axis") ? read_axis_name(probe.required("axis")) : 2; }

PressureDropProbe read_pressure_drop(const SceneNode& node, const UnresolvedScene& scene) {
  node.allow_only({"axis", "low", "high"});
  PressureDropProbe probe;
  probe.axis = read_probe_axis(node);
  const flow::StretchedAxis& axis = scene.axes[static_cast<std::size_t>(probe.axis)];
  const auto in_grid = [&](const SceneNode& plane) {
    const double at = plane.as_number();
    if (!axis.contains(at))
      plane.fail(fmt::format("a plane in the grid ({} in [{}, {}] m)", axis_letter(probe.axis), axis.faces.front(), axis.faces.back()));
    return at;
  };
  probe.low = in_grid(node.required("low"));
  const SceneNode high = node.required("high");
  probe.high = in_grid(high);
  if (!(probe.high > probe.low)) high.fail(fmt::format("a plane above low = {} m", probe.low));
  return probe;
}

}  // namespace

void read_probes(const SceneNode& probes, UnresolvedScene& scene) {
  probes.allow_only({"pressure_drop", "bed_height"});
  if (const auto drop = probes.optional("pressure_drop")) scene.probes.pressure_drop = read_pressure_drop(*drop, scene);
  if (const auto bed = probes.optional("bed_height")) {
    bed->allow_only({"axis"});
    scene.probes.bed_height = BedHeightProbe{read_probe_axis(*bed)};
  }
}

}  // namespace clumpflow::unresolved::detail
