// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a --resume checks the scene against: the physics of the checkpointed run.
#include <string>

#include "clumpflow/unresolved/unresolved_scene.hpp"

namespace clumpflow::unresolved::run {

/// The scene echo without the keys a resume may change (the run-length and output-interval keys dem.time.end,
/// dem.time.output_interval, dem.time.checkpoint_interval, output.fields, output.probes), plus what the files behind
/// the scene hold: each template's sphere count and mass (as dem_scene::physics_fingerprint) and the drag law's
/// Eq. 4 weights (a coefficient file may change under the same name). Compact JSON text.
[[nodiscard]] std::string resume_fingerprint(const UnresolvedScene& scene);

/// Where two fingerprints first differ: the dotted key path and the value on each side ("absent" when missing).
struct FingerprintDifference {
  std::string key;
  std::string before;
  std::string now;
};
[[nodiscard]] FingerprintDifference first_difference(const std::string& before, const std::string& now);

}  // namespace clumpflow::unresolved::run
