// SPDX-License-Identifier: BSD-3-Clause
#include "resume_fingerprint.hpp"

#include <nlohmann/json.hpp>

namespace clumpflow::unresolved::run {
namespace {

using Json = nlohmann::json;

void erase_path(Json& json, const char* block, const char* inner, const char* key) {
  if (!json.contains(block) || !json[block].is_object()) return;
  Json& at = inner ? json[block][inner] : json[block];
  if (at.is_object()) at.erase(key);
}

/// The dotted path of the first difference ("" when equal), depth first in key order.
std::string difference_path(const Json& a, const Json& b, const std::string& prefix) {
  if (a == b) return "";
  if (!a.is_object() || !b.is_object()) return prefix;
  for (const auto& [key, value] : a.items()) {
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (!b.contains(key)) return path;
    if (auto inner = difference_path(value, b[key], path); !inner.empty()) return inner;
  }
  for (const auto& [key, value] : b.items())
    if (!a.contains(key)) return prefix.empty() ? key : prefix + "." + key;
  return prefix;
}

std::string value_at(const Json& json, const std::string& path) {
  const Json* at = &json;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!at->is_object() || !at->contains(key)) return "absent";
    at = &(*at)[key];
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return at->dump();
}

}  // namespace

std::string resume_fingerprint(const UnresolvedScene& scene) {
  Json physics = scene.echo;
  for (const char* key : {"end", "output_interval", "checkpoint_interval"}) erase_path(physics, "dem", "time", key);
  for (const char* key : {"fields", "probes"}) erase_path(physics, "output", nullptr, key);
  if (physics.contains("output") && physics["output"].empty()) physics.erase("output");
  Json templates = Json::array();
  for (const auto& t : scene.dem.templates) templates.push_back({{"name", t.name}, {"sphere_count", t.sphere_count()}, {"mass", t.mass}});
  const drag::WeightCoefficients& w = scene.coupling.drag.weights;
  physics["resolved"] = {{"templates", templates},
                         {"drag_weights", w.values()}};
  return physics.dump();
}

FingerprintDifference first_difference(const std::string& before, const std::string& now) {
  const Json old_json = Json::parse(before, nullptr, false);
  const Json new_json = Json::parse(now);
  if (old_json.is_discarded()) return {"(the whole scene)", "unreadable", "the scene"};
  std::string key = difference_path(new_json, old_json, "");
  if (key.empty()) key = "(nothing)";
  return {key, value_at(old_json, key), value_at(new_json, key)};
}

}  // namespace clumpflow::unresolved::run
