// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/flow/projection.hpp"

#include "clumpflow/core/petsc_check.hpp"

namespace clumpflow::flow {

Projection::Projection(const StaggeredLayout& layout, double relative_tolerance, const std::string& prefix,
                       const PressureBoundaries& boundaries)
    : layout_(layout), operators_(layout, boundaries), poisson_(layout, boundaries, relative_tolerance, prefix) {
  CLUMPFLOW_PETSC(DMCreateGlobalVector(layout_.cell_dm(), &divergence_));
  CLUMPFLOW_PETSC(DMCreateGlobalVector(layout_.face_dm(), &gradient_));
}

Projection::~Projection() {
  VecDestroy(&divergence_);
  VecDestroy(&gradient_);
}

PoissonSolveStats Projection::project(Vec faces, Vec phi) {
  operators_.divergence(faces, divergence_);             // D u*
  const PoissonSolveStats stats = poisson_.solve(divergence_, phi);  // D G phi = D u*
  operators_.gradient(phi, gradient_);                   // G phi
  CLUMPFLOW_PETSC(VecAXPY(faces, -1.0, gradient_));      // u = u* - G phi
  return stats;
}

}  // namespace clumpflow::flow
