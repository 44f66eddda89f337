// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Boundary conditions of the flow. The stream runs along +x of the solver frame: uniform inflow at x low (u = U, v = w = 0), convective outflow at
/// x high (du/dt + U du/dx = 0 for the normal velocity, zero normal gradient for the tangential ones, the
/// outflow rescaled each step so the net flux through the box vanishes), free-slip walls elsewhere (zero
/// normal velocity, zero normal gradient of the tangential ones) or periodic lateral sides (the layout's
/// axis must then be periodic too). A box of free-slip walls is the default.
#include <array>

namespace clumpflow::flow {

enum class FlowBoundary { free_slip_wall, uniform_inflow, convective_outflow, periodic };

struct FlowBoundaries {
  /// [axis][0 = low, 1 = high]
  std::array<std::array<FlowBoundary, 2>, 3> face{{{FlowBoundary::free_slip_wall, FlowBoundary::free_slip_wall},
                                                   {FlowBoundary::free_slip_wall, FlowBoundary::free_slip_wall},
                                                   {FlowBoundary::free_slip_wall, FlowBoundary::free_slip_wall}}};
  double inflow_speed = 0.0;  ///< U, m/s

  /// Inflow at x low, outflow at x high, free slip (or periodic) on the four lateral sides.
  [[nodiscard]] static FlowBoundaries stream(double speed, bool periodic_lateral = false);

  [[nodiscard]] bool periodic(int axis) const { return at(axis, 0) == FlowBoundary::periodic; }

  [[nodiscard]] FlowBoundary at(int axis, int side) const { return face[static_cast<std::size_t>(axis)][static_cast<std::size_t>(side)]; }

  /// Tangential velocity on this side obeys a zero-gradient (mirror) condition (walls and outflow);
  /// otherwise (inflow) it is zero on the boundary (antisymmetric ghost).
  [[nodiscard]] bool tangential_mirrored(int axis, int side) const { return at(axis, side) != FlowBoundary::uniform_inflow; }

  /// Throws std::invalid_argument unless inflow/outflow appear only as x low/x high, periodic sides come in
  /// pairs, and U is finite (> 0 when an inflow exists).
  void validate() const;
};

}  // namespace clumpflow::flow
