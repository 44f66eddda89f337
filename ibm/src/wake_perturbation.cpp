// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/ibm/wake_perturbation.hpp"

#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/core/petsc_check.hpp"
#include "clumpflow/flow/stag_arrays.hpp"

namespace clumpflow::ibm {

WakePerturbation::WakePerturbation(const flow::StaggeredLayout& layout, const WakePerturbationSpec& spec)
    : start_(spec.start), end_(spec.start + spec.duration) {
  CLUMPFLOW_PETSC(DMCreateGlobalVector(layout.face_dm(), &field_));
  CLUMPFLOW_PETSC(VecZeroEntries(field_));
  const flow::StagArrayWrite array(layout.face_dm(), field_);
  for (int d = 0; d < 3; ++d) {
    const double value = spec.acceleration[d];
    if (value == 0.0) continue;
    flow::for_each_owned_face(layout, d, [&](const flow::Index3& f) {
      if (flow::is_boundary_face(layout, d, f)) return;  // boundary faces keep their boundary values
      for (int a = 0; a < 3; ++a) {
        const PetscInt i = f[static_cast<std::size_t>(a)];
        const double x = a == d ? layout.face_position(a, i) : layout.centre(a, i);  // where the d-face sits
        if (x < spec.low[a] || x > spec.high[a]) return;
      }
      array.get()[f[2]][f[1]][f[0]][layout.face_slot(d)] = value;
      ++faces_;
    });
  }
  CLUMPFLOW_PETSC(MPI_Allreduce(MPI_IN_PLACE, &faces_, 1, MPI_LONG, MPI_SUM, PetscObjectComm(reinterpret_cast<PetscObject>(field_))));
}

WakePerturbation::~WakePerturbation() { VecDestroy(&field_); }

void WakePerturbation::add_to_rhs(Vec rhs, double dt, double time) {
  if (time >= start_ && time < end_) CLUMPFLOW_PETSC(VecAXPY(rhs, dt, field_));  // + dt f
}

}  // namespace clumpflow::ibm
