// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief A scene's YAML as JSON, the inputs every summary.json echoes and the resume checks compare: numbers as
/// numbers, true/false as booleans, other scalars as strings, null as null.
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

namespace clumpflow {

[[nodiscard]] nlohmann::json yaml_to_json(const YAML::Node& node);

}  // namespace clumpflow
