// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The output folder of a run, one policy for every command (docs/cli.md, "Output folders"): by default
/// "<scene folder>/<scene stem>_output"; a new run refuses a folder that holds a run of the same command unless told
/// to overwrite it (then it removes exactly that run's files, nothing else); --resume needs the folder's checkpoint and
/// removes the temporaries an interrupted atomic write left ("<file>.tmp" and "<file>.tmp.<pid>").
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace clumpflow {

/// "<scene folder>/<scene stem>_output".
[[nodiscard]] std::filesystem::path default_run_folder(const std::filesystem::path& scene_file);

class RunFolder {
 public:
  /// `is_output(file name)` says which files a run of this command writes (checkpoint, summary, snapshots, ...).
  RunFolder(std::filesystem::path folder, std::function<bool(std::string_view)> is_output);

  [[nodiscard]] const std::filesystem::path& path() const { return folder_; }

  /// A temporary of one of our outputs: "<output>.tmp" or "<output>.tmp.<digits>".
  [[nodiscard]] bool is_temporary(std::string_view name) const;
  /// Our outputs and their temporaries in the folder, sorted (empty if there is no folder).
  [[nodiscard]] std::vector<std::filesystem::path> run_files() const;

  /// Throws what prepare_new_run would throw, changing nothing (every rank of a parallel run can call it).
  void check_new_run(bool overwrite) const;

  /// For a new run: creates the folder (with its parents), or, if it holds a run, removes that run's files when
  /// `overwrite`, else throws InputError naming the folder and the first file (--resume continues it, --overwrite
  /// replaces it). A path that is a file is refused too. Files not ours are left alone.
  void prepare_new_run(bool overwrite) const;

  /// For --resume: throws InputError unless `checkpoint` (a file name in the folder) exists; removes temporaries.
  void prepare_resume(std::string_view checkpoint) const;

 private:
  std::filesystem::path folder_;
  std::function<bool(std::string_view)> is_output_;
};

}  // namespace clumpflow
