#pragma once
/// @brief Small helpers shared by the commands: parsing option values into checked numbers,
/// printing JSON, and turning library exceptions into InputError for the user.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace clumpflow::app {

/// "X,Y,Z" -> a finite non-zero vector; InputError naming `option` otherwise.
[[nodiscard]] Eigen::Vector3d parse_direction(const std::string& option, const std::string& text);

/// "start:stop:step" (inclusive stop) or "a,b,c" -> values; InputError naming `option` otherwise.
[[nodiscard]] std::vector<double> parse_range_or_list(const std::string& option, const std::string& text);

/// A finite positive number given to `option`; InputError otherwise.
double require_positive(const std::string& option, double value);

[[nodiscard]] nlohmann::json to_json(const Eigen::Vector3d& vector);
[[nodiscard]] nlohmann::json to_json(const Eigen::Matrix3d& matrix);

/// Prints JSON with 17 significant digits so values read back exactly.
void print_json(const nlohmann::json& document);

}  // namespace clumpflow::app
