// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/drag_report/terminal_velocity.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace clumpflow::drag_report {
namespace {
void check(const SettlingConditions& c) {
  for (const double value : {c.particle_density, c.fluid_density, c.kinematic_viscosity, c.gravity}) {
    if (!std::isfinite(value) || !(value > 0.0)) throw std::invalid_argument("terminal velocity: densities, viscosity and gravity must be finite and > 0");
  }
  if (!(c.particle_density > c.fluid_density)) throw std::invalid_argument("terminal velocity: the particle must be denser than the fluid to settle");
}

// c_D of `model` (lohse-palzer when not a registry model of the report) at Re
double drag_coefficient(const ClumpDescription& clump, const DirectionDescription& direction, double re, const DragReportOptions& options,
                        std::size_t model_index) {
  const DragReport report = evaluate_drag(clump, direction, re, options);
  return model_index < report.models.size() ? report.models[model_index].drag_coefficient : report.clump_model.drag_coefficient;
}
}  // namespace

std::vector<TerminalVelocity> terminal_velocities(const ClumpDescription& clump, const DirectionDescription& direction,
                                                  const SettlingConditions& conditions, const DragReportOptions& options) {
  check(conditions);
  const double d = clump.mass.volume_equivalent_diameter;
  const double nu = conditions.kinematic_viscosity;
  // c_D Re² = (4/3) (ρ_p/ρ − 1) g d_V³ / ν²  (force balance in Re)
  const double target = 4.0 / 3.0 * (conditions.particle_density / conditions.fluid_density - 1.0) * conditions.gravity * d * d * d / (nu * nu);
  const auto models = selected_models(options);
  const bool lohse_palzer_listed = std::find(models.begin(), models.end(), drag::DragModel::lohse_palzer) != models.end();
  std::vector<TerminalVelocity> out;
  const std::size_t count = models.size() + (lohse_palzer_listed ? 0 : 1);
  for (std::size_t m = 0; m < count; ++m) {
    const drag::DragModel model = m < models.size() ? models[m] : drag::DragModel::lohse_palzer;
    const std::size_t index = m;  // past the report's models: its clump model
    auto balance = [&](double ln_re) {
      const double re = std::exp(ln_re);
      return drag_coefficient(clump, direction, re, options, index) * re * re - target;
    };
    double low = std::log(1e-6), high = std::log(1e7);
    if (balance(low) > 0.0 || balance(high) < 0.0) {
      throw std::invalid_argument(fmt::format("terminal velocity: Re_t outside [1e-6, 1e7] for c_D Re² = {:.4g}", target));
    }
    for (int k = 0; k < 200 && high - low > 1e-14; ++k) {
      const double mid = 0.5 * (low + high);
      (balance(mid) > 0.0 ? high : low) = mid;
    }
    const double re = std::exp(0.5 * (low + high));
    out.push_back({model, re * nu / d, re, drag_coefficient(clump, direction, re, options, index)});
  }
  return out;
}

}  // namespace clumpflow::drag_report
