// SPDX-License-Identifier: BSD-3-Clause
// RunFolder: the output-folder policy every run command shares (default <stem>_output, a used folder refused unless
// overwritten, only the command's own files removed, --resume needs the checkpoint and drops interrupted temporaries).
#include "clumpflow/core/run_folder.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "clumpflow/core/input_error.hpp"
#include "scratch_directory.hpp"

namespace clumpflow {
namespace {

namespace fs = std::filesystem;

bool is_output(std::string_view name) { return name == "checkpoint.h5" || name == "summary.json" || name == "forces.csv"; }

void touch(const fs::path& path) { std::ofstream(path) << "x"; }

TEST(RunFolder, DefaultIsTheSceneStemWithOutputNextToTheScene) {
  EXPECT_EQ(default_run_folder("studies/x/sphere_re100.yaml"), fs::path("studies/x/sphere_re100_output"));
}

TEST(RunFolder, AUsedFolderIsRefusedUnlessOverwrittenAndOnlyOurFilesGo) {
  const fs::path dir = test::fresh_scratch_directory("run_folder_used");
  const RunFolder folder(dir, is_output);
  folder.prepare_new_run(false);  // created
  touch(dir / "notes.txt");
  EXPECT_NO_THROW(folder.check_new_run(false));  // a foreign file is no run
  touch(dir / "summary.json");
  touch(dir / "forces.csv.tmp.4711");
  touch(dir / "checkpoint.h5.tmp");
  touch(dir / "forces.csv.tmpx");  // not a temporary of ours
  EXPECT_EQ(folder.run_files(), (std::vector<fs::path>{dir / "checkpoint.h5.tmp", dir / "forces.csv.tmp.4711", dir / "summary.json"}));
  try {
    folder.prepare_new_run(false);
    ADD_FAILURE() << "a used folder was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("--resume continues it, --overwrite replaces it"), std::string::npos) << error.what();
  }
  EXPECT_TRUE(fs::exists(dir / "summary.json"));  // the refusal changed nothing
  folder.prepare_new_run(true);
  EXPECT_TRUE(folder.run_files().empty());
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
  EXPECT_TRUE(fs::exists(dir / "forces.csv.tmpx"));
}

TEST(RunFolder, AFileIsNoFolder) {
  const fs::path dir = test::fresh_scratch_directory("run_folder_file");
  touch(dir / "plain");
  EXPECT_THROW(RunFolder(dir / "plain", is_output).check_new_run(true), InputError);
}

TEST(RunFolder, ResumeNeedsTheCheckpointAndDropsTemporaries) {
  const fs::path dir = test::fresh_scratch_directory("run_folder_resume");
  const RunFolder folder(dir, is_output);
  try {
    folder.prepare_resume("checkpoint.h5");
    ADD_FAILURE() << "a resume without a checkpoint was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("an output folder holding checkpoint.h5 of an earlier run"), std::string::npos) << error.what();
  }
  touch(dir / "checkpoint.h5");
  touch(dir / "forces.csv");
  touch(dir / "summary.json.tmp.12");
  folder.prepare_resume("checkpoint.h5");
  EXPECT_EQ(folder.run_files(), (std::vector<fs::path>{dir / "checkpoint.h5", dir / "forces.csv"}));
}

}  // namespace
}  // namespace clumpflow
