// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/core/run_folder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <utility>

#include "clumpflow/core/input_error.hpp"

namespace clumpflow {
namespace {

bool all_digits(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

std::filesystem::path default_run_folder(const std::filesystem::path& scene_file) {
  return scene_file.parent_path() / (scene_file.stem().string() + "_output");
}

RunFolder::RunFolder(std::filesystem::path folder, std::function<bool(std::string_view)> is_output)
    : folder_(std::move(folder)), is_output_(std::move(is_output)) {}

bool RunFolder::is_temporary(std::string_view name) const {
  const auto at = name.rfind(".tmp");
  if (at == std::string_view::npos || !is_output_(name.substr(0, at))) return false;
  const std::string_view rest = name.substr(at + 4);
  return rest.empty() || (rest[0] == '.' && all_digits(rest.substr(1)));
}

std::vector<std::filesystem::path> RunFolder::run_files() const {
  std::vector<std::filesystem::path> files;
  if (!std::filesystem::is_directory(folder_)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(folder_)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && (is_output_(name) || is_temporary(name))) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

void RunFolder::check_new_run(bool overwrite) const {
  if (std::filesystem::exists(folder_) && !std::filesystem::is_directory(folder_)) {
    throw_input_error("--output", "", folder_.string(), "a folder (this is a file)");
  }
  const auto previous = run_files();
  if (!previous.empty() && !overwrite) {
    throw_input_error(folder_.string(), "", fmt::format("a previous run ({}, ...)", previous.front().filename().string()),
                      "an output folder without a run in it: --resume continues it, --overwrite replaces it");
  }
}

void RunFolder::prepare_new_run(bool overwrite) const {
  check_new_run(overwrite);
  for (const auto& file : run_files()) std::filesystem::remove(file);
  std::filesystem::create_directories(folder_);
}

void RunFolder::prepare_resume(std::string_view checkpoint) const {
  const auto path = folder_ / std::string(checkpoint);
  if (!std::filesystem::is_regular_file(path)) {
    throw_input_error("--resume", "", folder_.string(), fmt::format("an output folder holding {} of an earlier run", checkpoint));
  }
  for (const auto& file : run_files()) {
    if (is_temporary(file.filename().string())) std::filesystem::remove(file);
  }
}

}  // namespace clumpflow
