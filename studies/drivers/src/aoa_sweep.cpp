// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/studies/aoa_sweep.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <petscsys.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "clumpflow/geometry/clump.hpp"
#include "clumpflow/studies/aoa_table.hpp"

namespace clumpflow::studies {
namespace {

std::vector<double> read_values(const SceneNode& node, double low, double high) {
  std::vector<double> values;
  for (const auto& item : node.elements()) values.push_back(item.as_number_in(low, high));
  if (values.empty()) node.fail("a non-empty list");
  return values;
}

/// The summary.json of a case folder, or null when there is none (or it cannot be read).
nlohmann::json read_summary(const std::filesystem::path& folder) {
  std::ifstream in(folder / "summary.json");
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

/// A case killed part way has a checkpoint and no summary saying it diverged: it continues from there (a diverged
/// case starts again, so that a scene changed to cure the divergence is not refused by the resume check).
bool resumable(const std::filesystem::path& folder) {
  if (!std::filesystem::exists(folder / "checkpoint.h5")) return false;
  const nlohmann::json summary = read_summary(folder);
  return summary.is_null() || summary.value("status", "") != "diverged";
}

/// The summary of a case that finished (converged or ran to max_time), or null.
nlohmann::json finished_summary(const std::filesystem::path& folder) {
  nlohmann::json summary = read_summary(folder);
  if (summary.is_null()) return nullptr;
  const auto status = summary.value("status", "");
  return status == "converged" || status == "max_time_reached" ? summary : nullptr;
}

}  // namespace

AoaSweep read_aoa_sweep(const SceneNode& root) {
  root.allow_only({"scene", "sweep"});
  AoaSweep sweep;
  const auto scene = root.required("scene");
  if (scene.has("flow")) scene.required("flow").fail("no 'flow' block (the sweep sets Re and the angle)");
  sweep.scene = ibm::read_ibm_scene(scene, false);
  const auto cases = root.required("sweep");
  cases.allow_only({"reynolds", "angles"});
  sweep.reynolds = read_values(cases.required("reynolds"), 1e-6, 1e7);
  for (const double re : sweep.reynolds) {
    if (!(re > 0.0)) cases.required("reynolds").fail("Reynolds numbers > 0");
  }
  sweep.angles = read_values(cases.required("angles"), -360.0, 360.0);
  return sweep;
}

std::string sweep_case_name(double reynolds, double angle) { return fmt::format("re{:g}_angle{:g}", reynolds, angle); }

SweepProgress run_aoa_sweep(const AoaSweep& sweep, const ibm::IbmRunOptions& options) {
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  SweepProgress progress;
  std::vector<AoaTableRow> rows;
  for (const double re : sweep.reynolds) {
    for (const double angle : sweep.angles) {
      const auto name = sweep_case_name(re, angle);
      const auto folder = options.output_directory / name;
      nlohmann::json summary = finished_summary(folder);
      if (!summary.is_null()) {
        ++progress.skipped;
        if (rank == 0) std::fprintf(stderr, "clumpflow study aoa-sweep: %s finished before, skipped\n", name.c_str());
      } else {
        ibm::IbmScene scene = sweep.scene;
        scene.reynolds = re;
        scene.angle_degrees = angle;
        scene.flow_direction = geometry::flow_direction(angle);
        ibm::IbmRunOptions run = options;
        run.output_directory = folder;
        run.command_line += fmt::format(" [case {}]", name);
        run.resume = resumable(folder);
        run.overwrite = !run.resume;  // the sweep owns its case folders: a case run afresh replaces what it left
        if (rank == 0)
          std::fprintf(stderr, "clumpflow study aoa-sweep: %s %s\n", run.resume ? "resuming" : "running", name.c_str());
        const auto status = ibm::run_ibm_scene(scene, run);
        ++progress.run;
        if (status == ibm::RunStatus::diverged) ++progress.diverged;
        summary = read_summary(folder);
        if (summary.is_null()) throw std::runtime_error(fmt::format("aoa-sweep: case {} wrote no readable summary.json", name));
      }
      rows.push_back(aoa_table_row(re, angle, name, summary));
    }
  }
  if (rank == 0) write_aoa_table(rows, options.output_directory);
  return progress;
}

}  // namespace clumpflow::studies
