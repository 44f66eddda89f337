// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/flow/projection.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "clumpflow/core/petsc_check.hpp"

namespace clumpflow::flow {

Projection::Projection(const StaggeredLayout& layout, double relative_tolerance, const std::string& prefix,
                       const PressureBoundaries& boundaries)
    : layout_(layout), operators_(layout, boundaries), poisson_(layout, boundaries, relative_tolerance, prefix) {
  CLUMPFLOW_PETSC(DMCreateGlobalVector(layout_.cell_dm(), &divergence_));
  CLUMPFLOW_PETSC(DMCreateGlobalVector(layout_.face_dm(), &gradient_));
}

Projection::~Projection() {
  for (Vec* v : {&divergence_, &gradient_, &fraction_, &weighted_}) VecDestroy(v);
}

void Projection::set_face_fraction(Vec face_fraction, PressureForm form) {
  // D(ε u) reads ε on every face, the boundary faces too (their flux ε u_n): finite and > 0 everywhere
  PetscReal smallest = 0.0, largest = 0.0;
  CLUMPFLOW_PETSC(VecMin(face_fraction, nullptr, &smallest));
  CLUMPFLOW_PETSC(VecMax(face_fraction, nullptr, &largest));
  if (!(smallest > 0.0) || !std::isfinite(largest)) {
    throw std::invalid_argument(fmt::format("face fraction: got values in [{}, {}], expected finite values > 0 on every face", smallest, largest));
  }
  if (fraction_ && form != form_) throw std::invalid_argument("face fraction: the pressure form cannot change once set");
  if (form == PressureForm::fraction_weighted) poisson_.set_face_coefficient(face_fraction);  // refuses a bad fraction first
  form_ = form;
  if (!fraction_) {
    CLUMPFLOW_PETSC(VecDuplicate(face_fraction, &fraction_));
    CLUMPFLOW_PETSC(VecDuplicate(face_fraction, &weighted_));
  }
  CLUMPFLOW_PETSC(VecCopy(face_fraction, fraction_));
}

PoissonSolveStats Projection::project(Vec faces, Vec phi, Vec cell_source) {
  if (fraction_) {
    CLUMPFLOW_PETSC(VecPointwiseMult(weighted_, fraction_, faces));  // ε u*
    operators_.divergence(weighted_, divergence_);                    // D(ε u*)
  } else {
    operators_.divergence(faces, divergence_);  // D u*
  }
  if (cell_source) CLUMPFLOW_PETSC(VecAXPY(divergence_, 1.0, cell_source));  // + s
  const PoissonSolveStats stats = poisson_.solve(divergence_, phi);  // D ε G phi (or D G phi) = D(ε u*) + s
  operators_.gradient(phi, gradient_);                   // G phi
  if (fraction_ && form_ == PressureForm::plain) CLUMPFLOW_PETSC(VecPointwiseDivide(gradient_, gradient_, fraction_));  // G phi / ε
  CLUMPFLOW_PETSC(VecAXPY(faces, -1.0, gradient_));      // u = u* - G phi (/ ε)
  return stats;
}

}  // namespace clumpflow::flow
