// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The grid of a resolved run around a placed body: on each axis a uniform box of whole cells of
/// size h = 1/resolution covering the body's extent plus a margin (at least 4 h, so every marker's
/// 3-cell kernel stays in uniform cells and the control volume of the force cross-check fits between the
/// kernels and the box edge, 2 h from each), geometric stretching from there to the domain ends.
#include <array>

#include "clumpflow/ibm/ibm_scene.hpp"
#include "clumpflow/ibm/placed_body.hpp"
#include "clumpflow/flow/stretched_grid.hpp"

namespace clumpflow::ibm {

struct BodyGrid {
  std::array<flow::StretchedAxis, 3> axes;
  double spacing = 0.0;            ///< h, d_V
  double margin = 0.0;             ///< uniform cells beyond the body's extent, d_V (>= 4 h)
  bool body_in_uniform_cells = false;  ///< every cell under the body's bounding box is uniform
  double blockage_ratio = 0.0;     ///< projected body area / domain cross-section
  std::size_t cell_count = 0;
};

/// Throws InputError naming the scene's domain keys when the body does not fit inside the domain.
[[nodiscard]] BodyGrid make_body_grid(const IbmScene& scene, const PlacedBody& body);

}  // namespace clumpflow::ibm
