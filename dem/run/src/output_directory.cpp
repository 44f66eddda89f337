#include "clumpflow/dem_run/output_directory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <regex>
#include <string>

#include "clumpflow/core/input_error.hpp"

namespace clumpflow::dem_run {
namespace {

const std::regex kSnapshot(R"(particles_(\d{6,})\.h5)");
const std::regex kTemporary(R"((checkpoint\.h5|summary\.json|particles\.xdmf|particles_\d{6,}\.h5)\.tmp\.\d+)");

bool is_run_file(const std::string& name) {
  return name == "checkpoint.h5" || name == "summary.json" || name == "particles.xdmf" ||
         std::regex_match(name, kSnapshot) || std::regex_match(name, kTemporary);
}

}  // namespace

std::filesystem::path default_output_directory(const std::filesystem::path& scene_file) {
  return scene_file.parent_path() / (scene_file.stem().string() + "_output");
}

std::vector<std::filesystem::path> run_files(const std::filesystem::path& directory) {
  std::vector<std::filesystem::path> files;
  if (!std::filesystem::is_directory(directory)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(directory))
    if (entry.is_regular_file() && is_run_file(entry.path().filename().string())) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

void prepare_new_run_directory(const std::filesystem::path& directory, bool overwrite) {
  if (std::filesystem::exists(directory) && !std::filesystem::is_directory(directory))
    throw_input_error("--output", "", directory.string(), "a directory (this is a file)");
  const auto previous = run_files(directory);
  if (!previous.empty() && !overwrite)
    throw_input_error(directory.string(), "", fmt::format("a previous run ({}, ...)", previous.front().filename().string()),
                      "an output directory without a run in it: --resume continues it, --overwrite replaces it");
  for (const auto& file : previous) std::filesystem::remove(file);
  std::filesystem::create_directories(directory);
}

void clean_for_resume(const std::filesystem::path& directory, std::size_t snapshot_count) {
  for (const auto& file : run_files(directory)) {
    const std::string name = file.filename().string();
    std::smatch match;
    if (std::regex_match(name, kTemporary)) {
      std::filesystem::remove(file);
    } else if (std::regex_match(name, match, kSnapshot) && std::stoull(match[1].str()) >= snapshot_count) {
      std::filesystem::remove(file);
    }
  }
}

}  // namespace clumpflow::dem_run
