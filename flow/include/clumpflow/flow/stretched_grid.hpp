// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief One axis of a Cartesian grid: uniform cells of size h over a box (around a body, a jet, a
/// bed), geometrically stretched cells outside it up to the domain ends (as PetIBM's
/// "stretched" grid segments). The stretching ratio actually used on each side is solved so the cells
/// end exactly on the domain boundary, and never exceeds the requested ratio.
#include <algorithm>
#include <string>
#include <vector>

namespace clumpflow::flow {

struct AxisSpec {
  double domain_begin = 0.0;   ///< m
  double domain_end = 0.0;     ///< m
  double uniform_begin = 0.0;  ///< start of the uniform box, m (domain_begin <= uniform_begin)
  double uniform_end = 0.0;    ///< end of the uniform box, m (<= domain_end)
  double spacing = 0.0;        ///< target uniform cell size h, m
  double max_stretch_ratio = 1.1;  ///< largest ratio of neighbouring cell sizes outside the box, >= 1
};

struct StretchedAxis {
  std::vector<double> faces;        ///< n + 1 increasing face coordinates
  double uniform_spacing = 0.0;     ///< h actually used (the box holds a whole number of cells)
  std::size_t uniform_first = 0;    ///< index of the first uniform cell
  std::size_t uniform_count = 0;    ///< number of uniform cells
  double stretch_ratio_low = 1.0;   ///< ratio used below the box
  double stretch_ratio_high = 1.0;  ///< ratio used above the box

  [[nodiscard]] std::size_t cell_count() const { return faces.size() - 1; }
  [[nodiscard]] double width(std::size_t cell) const { return faces[cell + 1] - faces[cell]; }
  [[nodiscard]] double centre(std::size_t cell) const { return 0.5 * (faces[cell] + faces[cell + 1]); }
  /// Whether x lies in the domain [faces.front(), faces.back()] (false for NaN).
  [[nodiscard]] bool contains(double x) const { return x >= faces.front() && x <= faces.back(); }
  /// The cell holding x, which must lie in the domain: faces[m] <= x < faces[m + 1], the last cell closed.
  [[nodiscard]] std::size_t cell_at(double x) const {
    const auto upper = std::upper_bound(faces.begin(), faces.end(), x);
    return std::min(static_cast<std::size_t>(upper - faces.begin()) - 1, cell_count() - 1);
  }
};

/// Builds the axis; throws InputError (naming `source`, e.g. "scene.yaml:domain.x") on an inconsistent spec.
[[nodiscard]] StretchedAxis make_stretched_axis(const AxisSpec& spec, const std::string& source);

/// True when every cell in [begin, end] has the uniform spacing (to 1e-9 relative).
[[nodiscard]] bool is_uniform_over(const StretchedAxis& axis, double begin, double end);

}  // namespace clumpflow::flow
