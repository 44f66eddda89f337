// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief What a run's numerical guards need (docs/architecture.md "Numerical guards"): the exception a failed guard
/// throws, where the velocity is non-finite or fastest, and a CFL bound. The run decides the limits and checks them
/// after every step (finite velocity, CFL below its limit, converged linear solves), stopping at once with the step,
/// the location and the cause.
#include <petscvec.h>

#include <optional>
#include <stdexcept>
#include <string>

#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::flow {

class RunDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// First non-finite face velocity on any rank, as "u at (x, y, z)"; nullopt when `largest_speed` (the velocity's
/// infinity norm, which is non-finite exactly when an entry is) is finite. Collective when it is not.
[[nodiscard]] std::optional<std::string> locate_non_finite_velocity(const StaggeredLayout& layout, Vec velocity, double largest_speed);

/// The face of largest |velocity| over all ranks, as "1.52, u at (x, y, z)" (value, component, where: a CFL violation). Collective.
[[nodiscard]] std::string locate_fastest_velocity(const StaggeredLayout& layout, Vec velocity);

/// max |u| dt / min h: an upper bound of the CFL number from the velocity's infinity norm.
[[nodiscard]] double cfl_bound(const StaggeredLayout& layout, double largest_speed, double dt);

}  // namespace clumpflow::flow
