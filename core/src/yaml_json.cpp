// SPDX-License-Identifier: BSD-3-Clause
// The scene echo: YAML as JSON for summary.json and the resume fingerprints (dem, unresolved).
#include "clumpflow/core/yaml_json.hpp"

#include "clumpflow/core/number_parsing.hpp"

namespace clumpflow {

nlohmann::json yaml_to_json(const YAML::Node& node) {
  if (node.IsMap()) {
    nlohmann::json object = nlohmann::json::object();
    for (const auto& entry : node) object[entry.first.as<std::string>()] = yaml_to_json(entry.second);
    return object;
  }
  if (node.IsSequence()) {
    nlohmann::json array = nlohmann::json::array();
    for (const auto& item : node) array.push_back(yaml_to_json(item));
    return array;
  }
  if (node.IsScalar()) {
    const std::string& text = node.Scalar();
    if (text == "true") return true;
    if (text == "false") return false;
    if (const auto number = parse_finite_double(text)) return *number;
    return text;
  }
  return nullptr;
}

}  // namespace clumpflow
