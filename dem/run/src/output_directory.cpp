// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/dem_run/output_directory.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string_view>
#include <string>

#include "clumpflow/core/run_folder.hpp"

namespace clumpflow::dem_run {
namespace {

bool all_digits(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

/// The number N of "particles_N.h5" (N of at least six digits), or nullopt.
std::optional<std::uint64_t> snapshot_number(std::string_view name) {
  constexpr std::string_view prefix = "particles_", suffix = ".h5";
  if (!name.starts_with(prefix) || !name.ends_with(suffix)) return std::nullopt;
  const std::string_view digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.size() < 6 || digits.size() > 18 || !all_digits(digits)) return std::nullopt;
  return std::stoull(std::string(digits));
}

bool is_output_file(std::string_view name) {
  return name == "checkpoint.h5" || name == "summary.json" || name == "particles.xdmf" || snapshot_number(name);
}

RunFolder dem_folder(const std::filesystem::path& directory) { return RunFolder(directory, is_output_file); }

}  // namespace

std::filesystem::path default_output_directory(const std::filesystem::path& scene_file) { return default_run_folder(scene_file); }

std::vector<std::filesystem::path> run_files(const std::filesystem::path& directory) { return dem_folder(directory).run_files(); }

void prepare_new_run_directory(const std::filesystem::path& directory, bool overwrite) { dem_folder(directory).prepare_new_run(overwrite); }

void clean_for_resume(const std::filesystem::path& directory, std::size_t snapshot_count) {
  const RunFolder folder = dem_folder(directory);
  for (const auto& file : folder.run_files()) {
    const std::string name = file.filename().string();
    const auto number = snapshot_number(name);
    if (folder.is_temporary(name) || (number && *number >= snapshot_count)) std::filesystem::remove(file);
  }
}

}  // namespace clumpflow::dem_run
