// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The CFD-DEM scene's block readers, one file each (read_unresolved_scene.cpp calls them in order).
#include <array>
#include <functional>
#include <optional>

#include "clumpflow/core/scene_node.hpp"
#include "clumpflow/unresolved/unresolved_scene.hpp"

namespace clumpflow::unresolved::detail {

/// Runs `action`; an InputError or std::invalid_argument from code that knows no file is re-thrown located at `node`
/// ("file:line:col (key.path): <its message>").
void located_at(const SceneNode& node, const std::function<void()>& action);

/// `axis: x | y | z` as 0, 1, 2.
[[nodiscard]] int read_axis_name(const SceneNode& node);
/// "x", "y", "z".
[[nodiscard]] const char* axis_letter(int axis);

void read_fluid(const SceneNode& fluid, FluidSpec& spec);
/// grid: the three axes and which are periodic.
void read_grid(const SceneNode& grid, UnresolvedScene& scene);
/// boundaries: one face per non-periodic side (`boundaries` may be absent when every axis is periodic); needs the axes
/// (inlet patches must lie on their face). `scene_root` locates a missing block.
void read_boundaries(const std::optional<SceneNode>& boundaries, const SceneNode& scene_root, UnresolvedScene& scene);
/// coupling: model, interval, implicit_drag, drag, voidage; needs the DEM block (its step and run length).
void read_coupling(const SceneNode& coupling, UnresolvedScene& scene);
/// probes: pressure_drop, bed_height; needs the axes.
void read_probes(const SceneNode& probes, UnresolvedScene& scene);
/// output: fields, probes, average_from; needs the coupling (the fluid step) and the DEM block (run length and
/// intervals). Called with nullopt when the block is absent (the defaults are still resolved).
void read_output(const std::optional<SceneNode>& output, UnresolvedScene& scene);

}  // namespace clumpflow::unresolved::detail
