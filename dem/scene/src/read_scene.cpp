// SPDX-License-Identifier: BSD-3-Clause
// read_scene: the top-level blocks in dependency order (docs/dem_scene.md).
#include <fmt/format.h>

#include "clumpflow/core/yaml_json.hpp"
#include "readers.hpp"

namespace clumpflow::dem_scene {

Scene read_scene(const std::filesystem::path& file) { return read_scene(SceneNode::load_file(file)); }

Scene read_scene(const SceneNode& root) {
  root.allow_only({"materials", "material_pairs", "templates", "walls", "insertion", "gravity", "contact", "time"});
  Scene scene;
  scene.file = root.source();
  scene.file_text = root.document_text();
  scene.echo = yaml_to_json(root.yaml());
  detail::read_materials(root.required("materials"), scene.materials);
  if (const auto pairs = root.optional("material_pairs")) detail::read_material_pairs(*pairs, scene.materials);
  detail::read_templates(root.required("templates"), scene);
  if (const auto walls = root.optional("walls")) detail::read_walls(*walls, scene);
  if (const auto contact = root.optional("contact")) detail::read_contact(*contact, scene.settings);
  if (const auto gravity = root.optional("gravity")) scene.settings.gravity = gravity->as_vector3();
  detail::read_insertions(root.required("insertion"), scene);
  detail::read_run_control(root.required("time"), scene);
  return scene;
}

std::string physics_fingerprint(const Scene& scene) {
  nlohmann::json physics = scene.echo;
  if (physics.contains("time")) {
    for (const char* key : {"end", "output_interval", "checkpoint_interval"}) physics["time"].erase(key);
  }
  nlohmann::json templates = nlohmann::json::array();
  for (const auto& t : scene.templates)
    templates.push_back({{"name", t.name}, {"sphere_count", t.sphere_count()}, {"mass", t.mass}});
  physics["resolved_templates"] = templates;
  return physics.dump();
}

}  // namespace clumpflow::dem_scene
