// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The terminal velocity of a clump held at a fixed orientation, falling through a fluid at rest, for every
/// model of a drag report: the speed where drag balances the net weight,
///   c_D(Re) ρ/2 U² π/4 d_V² = (ρ_p − ρ) V g   ⇔   c_D(Re) Re² = (4/3) (ρ_p/ρ − 1) g d_V³ / ν²,   Re = U d_V/ν,
/// solved by bisection in ln Re (c_D Re² increases with Re for every model here: it is the drag at fixed ρ, ν, d_V).
/// The validation reference of an unresolved settling clump (docs/validation.md).
#include <vector>

#include "clumpflow/drag_report/clump_description.hpp"
#include "clumpflow/drag_report/drag_report.hpp"

namespace clumpflow::drag_report {

struct SettlingConditions {
  double particle_density = 0.0;     ///< ρ_p, kg/m³ (> ρ: it sinks)
  double fluid_density = 0.0;        ///< ρ, kg/m³
  double kinematic_viscosity = 0.0;  ///< ν, m²/s
  double gravity = 9.81;             ///< |g|, m/s²
};

struct TerminalVelocity {
  drag::DragModel model;
  double velocity = 0.0;          ///< U_t, m/s
  double reynolds = 0.0;          ///< U_t d_V / ν
  double drag_coefficient = 0.0;  ///< c_D(Re_t)
};

/// One entry per model of the report (selected_models), then lohse-palzer's clump model if it is not among them.
/// The clump's lengths are in metres. Throws std::invalid_argument for conditions that are not finite, > 0, ρ_p > ρ,
/// or a terminal Re outside [1e-6, 1e7].
[[nodiscard]] std::vector<TerminalVelocity> terminal_velocities(const ClumpDescription& clump, const DirectionDescription& direction,
                                                                const SettlingConditions& conditions, const DragReportOptions& options);

}  // namespace clumpflow::drag_report
