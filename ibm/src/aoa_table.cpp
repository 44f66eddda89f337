#include "clumpflow/ibm/aoa_table.hpp"

#include <fmt/format.h>

#include <limits>

#include "clumpflow/core/atomic_file.hpp"

namespace clumpflow::ibm {
namespace {

double number_or_nan(const nlohmann::json& value) {
  return value.is_number() ? value.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

AoaTableRow aoa_table_row(double reynolds, double angle, const std::string& name, const nlohmann::json& summary) {
  AoaTableRow row;
  row.reynolds = reynolds, row.angle = angle, row.name = name;
  row.status = summary.value("status", "unknown");
  const auto& results = summary.at("results");
  row.c_d = number_or_nan(results["c_d"]["value"]);
  row.c_d_uncertainty = number_or_nan(results["c_d"]["uncertainty"]);
  row.c_l_y = number_or_nan(results["c_l_y"]["value"]);
  row.c_l_z = number_or_nan(results["c_l_z"]["value"]);
  row.c_t_x = number_or_nan(results["c_t_x"]["value"]);
  row.c_t_y = number_or_nan(results["c_t_y"]["value"]);
  row.c_t_z = number_or_nan(results["c_t_z"]["value"]);
  row.c_d_control_volume = number_or_nan(results["control_volume_last_step"]["c_d"]);
  row.resolution = number_or_nan(summary["scene"]["resolution_dv_over_h"]);
  row.blockage = number_or_nan(summary["grid"]["blockage_ratio"]);
  row.cells = summary["grid"]["cells"].get<long>();
  const auto& run = summary["run"];
  row.steps = run["steps"].get<long>();
  row.ranks = run["ranks"].get<long>();
  row.simulated_time = number_or_nan(run["simulated_time"]);
  row.wall_seconds = number_or_nan(run["wall_seconds"]);
  row.seconds_per_step = number_or_nan(run["seconds_per_step_median"]);
  return row;
}

void write_aoa_table(const std::vector<AoaTableRow>& rows, const std::filesystem::path& folder) {
  std::string text =
      "reynolds,angle_deg,case,status,c_d,c_d_uncertainty,c_l_y,c_l_z,c_t_x,c_t_y,c_t_z,c_d_control_volume,resolution_dv_over_h,"
      "blockage,cells,steps,ranks,simulated_time,wall_seconds,seconds_per_step\n";
  for (const auto& r : rows) {
    text += fmt::format("{:g},{:g},{},{},{:.6e},{:.3e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:g},{:.5f},{},{},{},{:.4f},{:.2f},{:.4f}\n",
                        r.reynolds, r.angle, r.name, r.status, r.c_d, r.c_d_uncertainty, r.c_l_y, r.c_l_z, r.c_t_x, r.c_t_y, r.c_t_z,
                        r.c_d_control_volume, r.resolution, r.blockage, r.cells, r.steps, r.ranks, r.simulated_time, r.wall_seconds,
                        r.seconds_per_step);
  }
  write_text_atomically(folder / "aoa_table.csv", text);
}

}  // namespace clumpflow::ibm
