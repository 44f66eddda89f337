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
  for (Vec* v : {&divergence_, &gradient_, &fraction_, &weighted_, &scale_, &coefficient_}) VecDestroy(v);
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
  if (scaled_) {
    operator_stale_ = true;  // D ε w G (or D w G) is assembled by the next project()
  } else if (form == PressureForm::fraction_weighted) {
    poisson_.set_face_coefficient(face_fraction);  // refuses a bad fraction first
  }
  form_ = form;
  if (!fraction_) {
    CLUMPFLOW_PETSC(VecDuplicate(face_fraction, &fraction_));
    CLUMPFLOW_PETSC(VecDuplicate(face_fraction, &weighted_));
  }
  CLUMPFLOW_PETSC(VecCopy(face_fraction, fraction_));
}

void Projection::set_correction_scale(Vec scale) {
  if (!scale) {
    if (scaled_) operator_stale_ = true;
    scaled_ = false;
    return;
  }
  PetscReal smallest = 0.0, largest = 0.0;
  CLUMPFLOW_PETSC(VecMin(scale, nullptr, &smallest));
  CLUMPFLOW_PETSC(VecMax(scale, nullptr, &largest));
  if (!(smallest > 0.0) || !(largest <= 1.0)) {
    throw std::invalid_argument(fmt::format("correction scale: got values in [{}, {}], expected values in (0, 1] on every face", smallest, largest));
  }
  if (!scale_) CLUMPFLOW_PETSC(VecDuplicate(scale, &scale_));
  CLUMPFLOW_PETSC(VecCopy(scale, scale_));
  scaled_ = true;
  operator_stale_ = true;
}

// The Poisson operator's face coefficient: ε w (model A form), w (model B form or no fraction), ε, or none
void Projection::update_operator() {
  if (!operator_stale_) return;
  operator_stale_ = false;
  const bool weighted = fraction_ && form_ == PressureForm::fraction_weighted;
  if (!coefficient_) CLUMPFLOW_PETSC(DMCreateGlobalVector(layout_.face_dm(), &coefficient_));
  if (scaled_) {
    CLUMPFLOW_PETSC(VecCopy(scale_, coefficient_));
    if (weighted) CLUMPFLOW_PETSC(VecPointwiseMult(coefficient_, coefficient_, fraction_));  // ε w
  } else if (weighted) {
    CLUMPFLOW_PETSC(VecCopy(fraction_, coefficient_));  // ε
  } else {
    CLUMPFLOW_PETSC(VecSet(coefficient_, 1.0));  // back to the constant coefficient
  }
  poisson_.set_face_coefficient(coefficient_);
}

PoissonSolveStats Projection::project(Vec faces, Vec phi, Vec cell_source) {
  update_operator();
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
  if (scaled_) CLUMPFLOW_PETSC(VecPointwiseMult(gradient_, gradient_, scale_));  // w G phi (/ ε)
  CLUMPFLOW_PETSC(VecAXPY(faces, -1.0, gradient_));      // u = u* - w G phi (/ ε)
  return stats;
}

}  // namespace clumpflow::flow
