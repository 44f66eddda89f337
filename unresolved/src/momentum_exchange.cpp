// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/unresolved/momentum_exchange.hpp"

#include "clumpflow/core/petsc_check.hpp"
#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/flow/stag_arrays.hpp"

namespace clumpflow::unresolved {

MomentumExchange::MomentumExchange(const flow::StaggeredLayout& layout, const FaceCellTransfer& transfer, double fluid_density,
                                   bool implicit)
    : layout_(layout), transfer_(transfer), density_(fluid_density), implicit_(implicit) {
  for (Vec* v : {&rate_faces_, &momentum_faces_, &raw_rate_, &raw_momentum_, &start_velocity_}) {
    CLUMPFLOW_PETSC(DMCreateGlobalVector(layout_.face_dm(), v));
  }
}

MomentumExchange::~MomentumExchange() {
  for (Vec* v : {&rate_faces_, &momentum_faces_, &raw_rate_, &raw_momentum_, &start_velocity_}) VecDestroy(v);
}

void MomentumExchange::set(std::span<const double> rate, std::span<const Eigen::Vector3d> momentum, Vec face_fraction, Vec velocity) {
  transfer_.to_faces(rate, momentum, raw_rate_, raw_momentum_);  // K_f, M_f
  CLUMPFLOW_PETSC(VecCopy(velocity, start_velocity_));
  {
    const flow::StagArrayRead eps(layout_.face_dm(), face_fraction);
    const flow::StagArrayRead k(layout_.face_dm(), raw_rate_);
    const flow::StagArrayRead m(layout_.face_dm(), raw_momentum_);
    const flow::StagArrayWrite a(layout_.face_dm(), rate_faces_);
    const flow::StagArrayWrite b(layout_.face_dm(), momentum_faces_);
    largest_rate_ = 0.0;
    for (int d = 0; d < 3; ++d) {
      const PetscInt slot = layout_.face_slot(d);
      flow::for_each_owned_face(layout_, d, [&](const flow::Index3& f) {
        double to_acceleration = 0.0;  // 1 / (ρ ε_f ΔV_f); boundary faces carry no exchange
        if (!flow::is_boundary_face(layout_, d, f)) {
          const double volume = layout_.face_area(d, f) * layout_.centre_spacing(d, f[static_cast<std::size_t>(d)]);
          to_acceleration = 1.0 / (density_ * eps.get()[f[2]][f[1]][f[0]][slot] * volume);
        }
        const double rate_value = k.get()[f[2]][f[1]][f[0]][slot] * to_acceleration;
        a.get()[f[2]][f[1]][f[0]][slot] = rate_value;
        b.get()[f[2]][f[1]][f[0]][slot] = m.get()[f[2]][f[1]][f[0]][slot] * to_acceleration;
        largest_rate_ = std::max(largest_rate_, rate_value);
      });
    }
  }
  CLUMPFLOW_PETSC(MPI_Allreduce(MPI_IN_PLACE, &largest_rate_, 1, MPI_DOUBLE, MPI_MAX, PetscObjectComm(reinterpret_cast<PetscObject>(velocity))));
}

void MomentumExchange::correct_prediction(Vec velocity, double dt, double /*time*/) {
  PetscInt begin = 0, end = 0;
  CLUMPFLOW_PETSC(VecGetOwnershipRange(velocity, &begin, &end));
  PetscScalar* u = nullptr;
  const PetscScalar *a = nullptr, *b = nullptr, *u0 = nullptr;
  CLUMPFLOW_PETSC(VecGetArray(velocity, &u));
  CLUMPFLOW_PETSC(VecGetArrayRead(rate_faces_, &a));
  CLUMPFLOW_PETSC(VecGetArrayRead(momentum_faces_, &b));
  CLUMPFLOW_PETSC(VecGetArrayRead(start_velocity_, &u0));
  for (PetscInt n = 0; n < end - begin; ++n) {
    if (implicit_) {
      u[n] = (u[n] + dt * b[n]) / (1.0 + dt * a[n]);  // backward Euler: u = u* + dt a (v̄ − u)
    } else {
      u[n] += dt * (b[n] - a[n] * u0[n]);  // forward Euler with u^n
    }
  }
  CLUMPFLOW_PETSC(VecRestoreArrayRead(start_velocity_, &u0));
  CLUMPFLOW_PETSC(VecRestoreArrayRead(momentum_faces_, &b));
  CLUMPFLOW_PETSC(VecRestoreArrayRead(rate_faces_, &a));
  CLUMPFLOW_PETSC(VecRestoreArray(velocity, &u));
}

void MomentumExchange::force_on_fluid(Vec velocity, Vec force) const {
  CLUMPFLOW_PETSC(VecPointwiseMult(force, raw_rate_, velocity));      // K_f u_f
  CLUMPFLOW_PETSC(VecAYPX(force, -1.0, raw_momentum_));               // M_f − K_f u_f
}

}  // namespace clumpflow::unresolved
