// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The scene's block readers, one file each (read_scene.cpp calls them in order).
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "clumpflow/core/scene_node.hpp"
#include "clumpflow/dem_scene/scene.hpp"

namespace clumpflow::dem_scene::detail {

/// Runs `action`; an InputError from the engine (which knows no file) is re-thrown located at `node`.
void located_at(const SceneNode& node, const std::function<void()>& action);

/// entries() of a named map (at least one; a name written twice was refused when the file was parsed).
[[nodiscard]] std::vector<std::pair<std::string, SceneNode>> named_entries(const SceneNode& map, std::string_view what);

/// A direction [x, y, z], normalised; zero refused (walls and insertion regions).
[[nodiscard]] Eigen::Vector3d read_direction(const SceneNode& node);
/// `axial_range: [min, max]` (m along an axis from its point), min < max.
[[nodiscard]] std::pair<double, double> read_axial_range(const SceneNode& range);
/// An insertion `region:`, {low, high} (a box) or {cylinder: {axis_point, axis_direction, radius, axial_range}},
/// refused where it cannot hold one clump of each of `shapes` (at `high`, `radius` or `axial_range`).
[[nodiscard]] dem::InsertionRegion read_region(const SceneNode& region, const std::vector<const dem::ClumpTemplate*>& shapes);

/// A material index from a name written at `node`.
[[nodiscard]] std::size_t material_named(const dem::MaterialTable& materials, const SceneNode& node);

void read_materials(const SceneNode& materials, dem::MaterialTable& table);
void read_material_pairs(const SceneNode& pairs, dem::MaterialTable& table);
void read_templates(const SceneNode& templates, Scene& scene);
void read_walls(const SceneNode& walls, Scene& scene);
void read_insertions(const SceneNode& insertions, Scene& scene);
void read_contact(const SceneNode& contact, dem::EngineSettings& settings);
/// The time: block; needs the templates and walls for the Rayleigh/Hertz times.
void read_run_control(const SceneNode& time, Scene& scene);

}  // namespace clumpflow::dem_scene::detail
