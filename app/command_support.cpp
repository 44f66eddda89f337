// SPDX-License-Identifier: BSD-3-Clause
#include "command_support.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "clumpflow/core/input_error.hpp"
#include "clumpflow/core/number_parsing.hpp"

namespace clumpflow::app {

Eigen::Vector3d parse_direction(const std::string& option, const std::string& text) {
  const auto values = parse_double_list(text);
  if (!values || values->size() != 3) throw_input_error(option, "", text, "three finite numbers 'X,Y,Z'");
  const Eigen::Vector3d direction((*values)[0], (*values)[1], (*values)[2]);
  if (!(direction.norm() > 0.0) || !std::isfinite(direction.norm())) throw_input_error(option, "", text, "a non-zero direction of finite length");
  return direction;
}

std::vector<double> parse_range_or_list(const std::string& option, const std::string& text) {
  if (text.find(':') == std::string::npos) {
    const auto values = parse_double_list(text);
    if (!values || values->empty()) throw_input_error(option, "", text, "a list of numbers 'a,b,c' or a range 'start:stop:step'");
    return *values;
  }
  const auto parts = parse_double_list(text, ':');
  if (!parts || parts->size() != 3) throw_input_error(option, "", text, "a range 'start:stop:step'");
  const double start = (*parts)[0], stop = (*parts)[1], step = (*parts)[2];
  if (!(step > 0.0) || stop < start) throw_input_error(option, "", text, "start <= stop and step > 0");
  const double count = std::floor((stop - start) / step + 1e-9) + 1.0;
  if (count > 100000) throw_input_error(option, "", text, "at most 100000 values");
  std::vector<double> values;
  for (int k = 0; k < static_cast<int>(count); ++k) values.push_back(start + k * step);
  return values;
}

double require_positive(const std::string& option, double value) {
  if (!std::isfinite(value) || value <= 0.0) throw_input_error(option, "", fmt::format("{}", value), "a finite number > 0");
  return value;
}

double require_reynolds(const std::string& option, double value) {
  if (!std::isfinite(value) || value < kLowestReynolds || value > kHighestReynolds) {
    throw_input_error(option, "", fmt::format("{}", value), fmt::format("a Reynolds number in [{:g}, {:g}]", kLowestReynolds, kHighestReynolds));
  }
  return value;
}

CLI::Validator finite_number(double minimum) {
  const std::string expected = std::isfinite(minimum) ? fmt::format("a finite number >= {:g}", minimum) : "a finite number";
  return CLI::Validator(
      [minimum, expected](std::string& text) {
        const auto value = parse_finite_double(text);
        return value && *value >= minimum ? std::string() : fmt::format("got '{}', expected {}", text, expected);
      },
      "NUMBER");
}

namespace {
std::string& recorded_command_line() {
  static std::string text;
  return text;
}
}  // namespace

void record_command_line(int argc, char** argv) {
  std::string& text = recorded_command_line();
  text = "clumpflow";
  for (int k = 1; k < argc; ++k) text += std::string(" ") + argv[k];
}

const std::string& command_line() { return recorded_command_line(); }

void add_run_options(CLI::App& command, RunCommandOptions& options) {
  command.add_option("-o,--output", options.output, "Output folder (default: <scene folder>/<scene name>_output)");
  auto* resume_flag = command.add_flag("--resume", options.resume, "Continue from checkpoint.h5 in the output folder");
  auto* overwrite_flag = command.add_flag("--overwrite", options.overwrite, "Replace a previous run in the output folder");
  resume_flag->excludes(overwrite_flag);
  auto* interval = command.add_option("--progress-interval", options.progress_interval, "Seconds of wall time between progress lines on stderr (0: none)")
                       ->check(finite_number(0.0))
                       ->capture_default_str();
  command.add_flag("--quiet", options.quiet, "No progress lines on stderr")->excludes(interval);
}

nlohmann::json to_json(const Eigen::Vector3d& vector) { return nlohmann::json::array({vector.x(), vector.y(), vector.z()}); }

nlohmann::json to_json(const Eigen::Matrix3d& matrix) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({matrix(i, 0), matrix(i, 1), matrix(i, 2)});
  return rows;
}

void print_json(const nlohmann::json& document) { std::cout << document.dump(2) << '\n'; }

}  // namespace clumpflow::app
