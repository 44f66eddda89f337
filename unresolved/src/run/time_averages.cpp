// SPDX-License-Identifier: BSD-3-Clause
#include "time_averages.hpp"

#include <stdexcept>

#include "clumpflow/core/petsc_check.hpp"

namespace clumpflow::unresolved::run {

TimeAverages::TimeAverages(const flow::StaggeredLayout& layout) : layout_(layout) {
  CLUMPFLOW_PETSC(DMCreateGlobalVector(layout_.face_dm(), &velocity_));
  CLUMPFLOW_PETSC(DMCreateGlobalVector(layout_.cell_dm(), &pressure_));
  CLUMPFLOW_PETSC(DMCreateGlobalVector(layout_.cell_dm(), &fraction_));
  for (Vec v : {velocity_, pressure_, fraction_}) CLUMPFLOW_PETSC(VecZeroEntries(v));
}

TimeAverages::~TimeAverages() {
  for (Vec* v : {&velocity_, &pressure_, &fraction_}) VecDestroy(v);
}

void TimeAverages::add(const CoupledSolver& solver) {
  CLUMPFLOW_PETSC(VecAXPY(velocity_, 1.0, solver.fluid().velocity()));
  CLUMPFLOW_PETSC(VecAXPY(pressure_, 1.0, solver.fluid().pressure()));
  CLUMPFLOW_PETSC(VecAXPY(fraction_, 1.0, solver.fluid_fraction()));
  ++count_;
}

std::vector<flow::CellField> TimeAverages::fields(double fluid_density) const {
  if (count_ == 0) throw std::logic_error("time averages of no step");
  const double n = static_cast<double>(count_);
  flow::CellField velocity = flow::face_mean_field(layout_, velocity_, "mean_velocity");
  for (double& value : velocity.values) value /= n;
  std::vector<flow::CellField> fields;
  fields.push_back(std::move(velocity));
  fields.push_back(flow::cell_scalar_field(layout_, pressure_, "mean_pressure", fluid_density / n));
  fields.push_back(flow::cell_scalar_field(layout_, fraction_, "mean_fluid_fraction", 1.0 / n));
  return fields;
}

}  // namespace clumpflow::unresolved::run
