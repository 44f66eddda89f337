// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Time averages of a coupled run from output.average_from: sums of the face velocity, the pressure and ε over the
// fluid steps since then (the mean is the sum over the count; the face-to-cell mean of the summed velocity is the sum
// of the cell-centred velocities, so the sums can stay on the faces). Their vectors go into the checkpoint as they
// are, so a resumed run averages bit for bit the same.
#include <petscvec.h>

#include <cstdint>
#include <vector>

#include "clumpflow/flow/field_output.hpp"
#include "clumpflow/flow/staggered_layout.hpp"
#include "clumpflow/unresolved/coupled_solver.hpp"

namespace clumpflow::unresolved::run {

class TimeAverages {
 public:
  explicit TimeAverages(const flow::StaggeredLayout& layout);
  ~TimeAverages();
  TimeAverages(const TimeAverages&) = delete;
  TimeAverages& operator=(const TimeAverages&) = delete;

  /// Adds the solver's state of this step. Collective.
  void add(const CoupledSolver& solver);
  [[nodiscard]] std::uint64_t count() const { return count_; }
  void set_count(std::uint64_t count) { count_ = count; }

  /// mean_velocity (m/s), mean_pressure (p' in Pa: ρ times the summed kinematic pressure), mean_fluid_fraction, for
  /// the field file. Collective; count() must be > 0.
  [[nodiscard]] std::vector<flow::CellField> fields(double fluid_density) const;

  /// The sums, for the checkpoint: face DM, cell DM, cell DM.
  [[nodiscard]] Vec velocity_sum() const { return velocity_; }
  [[nodiscard]] Vec pressure_sum() const { return pressure_; }
  [[nodiscard]] Vec fraction_sum() const { return fraction_; }

 private:
  const flow::StaggeredLayout& layout_;
  Vec velocity_ = nullptr, pressure_ = nullptr, fraction_ = nullptr;
  std::uint64_t count_ = 0;
};

}  // namespace clumpflow::unresolved::run
