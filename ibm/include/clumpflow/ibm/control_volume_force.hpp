// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The force on a fixed body from a control-volume momentum balance, the cross-check of the
/// immersed-boundary force (per unit density):
///   F = -d/dt \int_V u dV - \oint_S u (u.n) dA + \oint_S (-p n + tau.n) dA,   tau = nu (grad u + grad u^T)
/// (e.g. Anderson, Fundamentals of Aerodynamics, sec. 2.6; for IB forces: Lai & Peskin, J. Comput. Phys. 160,
/// 2000, 705). The box V is aligned with cell faces in the uniform part of the grid, around the body and
/// clear of the forcing kernels; surface values are the MAC second-order interpolations (mean of two or four
/// neighbours, central differences), so the two forces agree to the discretisation error.
#include <Eigen/Core>
#include <petscvec.h>

#include <array>

#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::ibm {

class ControlVolumeForce {
 public:
  /// Box [low, high] (snapped outward to faces); throws std::invalid_argument unless it lies in the uniform
  /// region with two cells to spare on every side.
  ControlVolumeForce(const flow::StaggeredLayout& layout, const Eigen::Vector3d& low, const Eigen::Vector3d& high, double kinematic_viscosity);

  /// Force on the body from the state after a step of length dt; the first call has no previous momentum and
  /// leaves out the time-derivative term (collective).
  Eigen::Vector3d force(Vec velocity, Vec pressure, double dt);

  [[nodiscard]] const std::array<std::array<PetscInt, 2>, 3>& face_range() const { return faces_; }

 private:
  [[nodiscard]] Eigen::Vector3d volume_momentum(const PetscScalar* const* const* const* u) const;

  const flow::StaggeredLayout& layout_;
  double viscosity_;
  double h_;
  std::array<std::array<PetscInt, 2>, 3> faces_{};  ///< [axis][low, high] face indices of the box
  Eigen::Vector3d previous_momentum_ = Eigen::Vector3d::Zero();
  bool has_previous_ = false;
};

}  // namespace clumpflow::ibm
