#include "clumpflow/drag_report/drag_sweep.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace clumpflow::drag_report {

Eigen::Vector3d direction_from_angle(double angle_degrees) {
  const double radians = angle_degrees * std::numbers::pi / 180.0;
  return {std::cos(radians), std::sin(radians), 0.0};
}

std::vector<SweepRow> sweep_drag(const ClumpDescription& clump, const std::vector<double>& angles_degrees,
                                 const std::vector<double>& reynolds_numbers, geometry::ShadowingVariant variant,
                                 const DragReportOptions& options) {
  std::vector<SweepRow> rows;
  for (const double angle : angles_degrees) {
    const DirectionDescription direction = describe_direction(clump, direction_from_angle(angle), variant);
    for (const double re : reynolds_numbers) {
      const DragReport report = evaluate_drag(clump, direction, re, options);
      for (const auto& model : report.models) rows.push_back({angle, re, model.model, model.drag_coefficient});
    }
  }
  return rows;
}

std::string format_sweep_csv(const std::vector<SweepRow>& rows) {
  std::string text = "angle_deg,re,model,cd\n";
  for (const auto& row : rows) {
    text += fmt::format("{:.17g},{:.17g},{},{:.17g}\n", row.angle_degrees, row.reynolds, drag::drag_model_info(row.model).name,
                        row.drag_coefficient);
  }
  return text;
}

}  // namespace clumpflow::drag_report
