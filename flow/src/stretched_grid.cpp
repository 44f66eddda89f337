// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/flow/stretched_grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "clumpflow/core/input_error.hpp"

namespace clumpflow::flow {
namespace {

/// Sum h (r + r^2 + ... + r^m) of m cells growing from h.
double stretched_length(double h, double ratio, std::size_t cells) {
  double length = 0.0, size = h;
  for (std::size_t k = 0; k < cells; ++k) length += (size *= ratio);
  return length;
}

/// Cell sizes leaving a uniform region of spacing h to cover `distance` with ratio <= max_ratio:
/// the fewest cells that reach it at max_ratio, then the ratio in [1, max_ratio] that ends exactly there.
std::vector<double> stretched_sizes(double h, double distance, double max_ratio, double& ratio_used) {
  ratio_used = 1.0;
  if (distance <= 1e-12 * h) return {};
  std::size_t cells = 1;
  while (stretched_length(h, max_ratio, cells) < distance * (1.0 - 1e-12)) ++cells;
  if (stretched_length(h, 1.0, cells) >= distance) {
    // growth not needed: equal cells of size distance / cells (<= h keeps the grid no coarser than the box)
    return std::vector<double>(cells, distance / static_cast<double>(cells));
  }
  double low = 1.0, high = max_ratio;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double mid = 0.5 * (low + high);
    (stretched_length(h, mid, cells) < distance ? low : high) = mid;
  }
  ratio_used = 0.5 * (low + high);
  std::vector<double> sizes;
  double size = h;
  for (std::size_t k = 0; k < cells; ++k) sizes.push_back(size *= ratio_used);
  const double total = stretched_length(h, ratio_used, cells);
  for (double& s : sizes) s *= distance / total;  // remove the bisection's last 1e-16
  return sizes;
}

}  // namespace

StretchedAxis make_stretched_axis(const AxisSpec& spec, const std::string& source) {
  const auto value = [](double v) { return fmt::format("{}", v); };
  for (const double v : {spec.domain_begin, spec.domain_end, spec.uniform_begin, spec.uniform_end, spec.spacing, spec.max_stretch_ratio}) {
    if (!std::isfinite(v)) throw_input_error(source, "", value(v), "finite numbers");
  }
  if (!(spec.domain_begin <= spec.uniform_begin && spec.uniform_begin < spec.uniform_end && spec.uniform_end <= spec.domain_end)) {
    throw_input_error(source, "", fmt::format("domain [{}, {}], uniform box [{}, {}]", spec.domain_begin, spec.domain_end, spec.uniform_begin,
                                              spec.uniform_end),
                      "domain begin <= box begin < box end <= domain end");
  }
  if (!(spec.spacing > 0.0)) throw_input_error(source, "spacing", value(spec.spacing), "a cell size > 0");
  if (!(spec.max_stretch_ratio >= 1.0 && spec.max_stretch_ratio <= 1.5)) {
    throw_input_error(source, "stretch", value(spec.max_stretch_ratio), "a stretching ratio in [1, 1.5]");
  }
  StretchedAxis axis;
  const double box = spec.uniform_end - spec.uniform_begin;
  axis.uniform_count = static_cast<std::size_t>(std::max(1.0, std::round(box / spec.spacing)));
  if (axis.uniform_count > 100000) throw_input_error(source, "spacing", value(spec.spacing), "at most 100000 uniform cells");
  axis.uniform_spacing = box / static_cast<double>(axis.uniform_count);
  const double h = axis.uniform_spacing;
  auto low = stretched_sizes(h, spec.uniform_begin - spec.domain_begin, spec.max_stretch_ratio, axis.stretch_ratio_low);
  auto high = stretched_sizes(h, spec.domain_end - spec.uniform_end, spec.max_stretch_ratio, axis.stretch_ratio_high);
  axis.uniform_first = low.size();
  axis.faces.push_back(spec.domain_begin);
  for (auto it = low.rbegin(); it != low.rend(); ++it) axis.faces.push_back(axis.faces.back() + *it);
  axis.faces.back() = spec.uniform_begin;
  for (std::size_t k = 1; k <= axis.uniform_count; ++k) axis.faces.push_back(spec.uniform_begin + static_cast<double>(k) * h);
  axis.faces.back() = spec.uniform_end;
  for (const double size : high) axis.faces.push_back(axis.faces.back() + size);
  axis.faces.back() = spec.domain_end;
  return axis;
}

bool is_uniform_over(const StretchedAxis& axis, double begin, double end) {
  for (std::size_t cell = 0; cell < axis.cell_count(); ++cell) {
    if (axis.faces[cell + 1] <= begin || axis.faces[cell] >= end) continue;
    if (std::abs(axis.width(cell) - axis.uniform_spacing) > 1e-9 * axis.uniform_spacing) return false;
  }
  return true;
}

}  // namespace clumpflow::flow
