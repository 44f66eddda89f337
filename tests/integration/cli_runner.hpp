#pragma once
// Runs the clumpflow binary with arguments and captures exit status, stdout and stderr.
#include <string>

namespace clumpflow::test {

struct CommandResult {
  int exit_status = -1;
  std::string out;
  std::string err;
};

/// `arguments` is appended to the binary path as shell words (quote them yourself if needed).
[[nodiscard]] CommandResult run_clumpflow(const std::string& arguments);

/// A fresh empty directory under the system temp directory.
[[nodiscard]] std::string make_temp_directory(const std::string& stem);

/// Writes `content` to directory/name and returns the path.
std::string write_file(const std::string& directory, const std::string& name, const std::string& content);

/// Path of a file in the source tree.
[[nodiscard]] std::string source_path(const std::string& relative);

}  // namespace clumpflow::test
