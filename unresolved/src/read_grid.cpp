// SPDX-License-Identifier: BSD-3-Clause
// grid: per axis either {low, high, cells} (uniform) or {low, high, spacing, uniform: [a, b], max_stretch_ratio}
// (flow::make_stretched_axis: uniform cells of about `spacing` over [a, b], stretched outside), and `periodic`.
#include <fmt/format.h>

#include <cmath>

#include "scene_readers.hpp"

namespace clumpflow::unresolved::detail {
namespace {

constexpr long long kMaxCellsPerAxis = 100000;  // make_stretched_axis's bound on the uniform cells
constexpr long long kMinCellsPerAxis = 2;       // PETSc's DMStag needs a stencil's width of cells on each axis

flow::StretchedAxis read_axis(const SceneNode& node, bool& periodic) {
  node.require_map("axis keys, {low, high, cells} or {low, high, spacing, uniform: [a, b], max_stretch_ratio}");
  if (node.has("cells") == node.has("spacing"))
    node.fail("exactly one of 'cells' (uniform cells) and 'spacing' (a uniform box with stretched cells outside)");
  periodic = node.bool_or("periodic", false);
  flow::AxisSpec spec;
  spec.domain_begin = node.required("low").as_number();
  const SceneNode high = node.required("high");
  spec.domain_end = high.as_number();
  if (!(spec.domain_end > spec.domain_begin)) high.fail(fmt::format("an end above low = {} m", spec.domain_begin));
  const double length = spec.domain_end - spec.domain_begin;
  spec.uniform_begin = spec.domain_begin;
  spec.uniform_end = spec.domain_end;
  if (const auto cells = node.optional("cells")) {
    node.allow_only({"low", "high", "cells", "periodic"});
    const long long count = cells->as_integer_at_least(kMinCellsPerAxis);
    if (count > kMaxCellsPerAxis) cells->fail(fmt::format("at most {} cells", kMaxCellsPerAxis));
    spec.spacing = length / static_cast<double>(count);
    spec.max_stretch_ratio = 1.0;
  } else {
    node.allow_only({"low", "high", "spacing", "uniform", "max_stretch_ratio", "periodic"});
    if (const auto uniform = node.optional("uniform")) {
      const auto box = uniform->as_numbers(2);
      if (box.size() != 2 || !(spec.domain_begin <= box[0] && box[0] < box[1] && box[1] <= spec.domain_end))
        uniform->fail(fmt::format("[a, b] with low <= a < b <= high ({}, {} m)", spec.domain_begin, spec.domain_end));
      spec.uniform_begin = box[0];
      spec.uniform_end = box[1];
    }
    const SceneNode spacing = node.required("spacing");
    spec.spacing = spacing.as_positive();
    if (std::round((spec.uniform_end - spec.uniform_begin) / spec.spacing) > static_cast<double>(kMaxCellsPerAxis))
      spacing.fail(fmt::format("a spacing giving at most {} uniform cells", kMaxCellsPerAxis));
    if (const auto ratio = node.optional("max_stretch_ratio")) spec.max_stretch_ratio = ratio->as_number_in(1.0, 1.5);
  }
  // The checks above leave make_stretched_axis nothing to refuse; should it, its message names this axis.
  flow::StretchedAxis axis = flow::make_stretched_axis(spec, fmt::format("{}:{}", node.source(), node.location()));
  if (axis.cell_count() < static_cast<std::size_t>(kMinCellsPerAxis))
    node.fail(fmt::format("an axis of at least {} cells (this one has {})", kMinCellsPerAxis, axis.cell_count()));
  return axis;
}

}  // namespace

void read_grid(const SceneNode& grid, UnresolvedScene& scene) {
  grid.allow_only({"x", "y", "z"});
  for (int axis = 0; axis < 3; ++axis) {
    const auto a = static_cast<std::size_t>(axis);
    scene.axes[a] = read_axis(grid.required(axis_letter(axis)), scene.periodic[a]);
  }
}

}  // namespace clumpflow::unresolved::detail
