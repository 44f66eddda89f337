// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Helpers of the fluid-core tests: where a face sits, filling and reading face fields, a constant body force.
#include <petscvec.h>

#include <array>

#include "clumpflow/core/petsc_check.hpp"
#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/flow/momentum_source.hpp"
#include "clumpflow/flow/stag_arrays.hpp"
#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::test {

/// The centre of face f normal to d: its face coordinate along d, cell centres along the others.
inline std::array<double, 3> face_point(const flow::StaggeredLayout& layout, int d, const flow::Index3& f) {
  std::array<double, 3> x{};
  for (int a = 0; a < 3; ++a) {
    const PetscInt m = f[static_cast<std::size_t>(a)];
    x[static_cast<std::size_t>(a)] = a == d ? layout.face_position(a, m) : layout.centre(a, m);
  }
  return x;
}

/// Sets every owned face of `velocity` to value(d, x).
template <class Value>
void set_faces(const flow::StaggeredLayout& layout, Vec velocity, Value&& value) {
  const flow::StagArrayWrite array(layout.face_dm(), velocity);
  for (int d = 0; d < 3; ++d) {
    flow::for_each_owned_face(layout, d, [&](const flow::Index3& f) {
      array.get()[f[2]][f[1]][f[0]][layout.face_slot(d)] = value(d, face_point(layout, d, f));
    });
  }
}

/// Max over the owned faces of |velocity - value(d, x)|, this rank only.
template <class Value>
double largest_face_deviation(const flow::StaggeredLayout& layout, Vec velocity, Value&& value) {
  double worst = 0.0;
  const flow::StagArrayRead array(layout.face_dm(), velocity);
  for (int d = 0; d < 3; ++d) {
    flow::for_each_owned_face(layout, d, [&](const flow::Index3& f) {
      const double v = array.get()[f[2]][f[1]][f[0]][layout.face_slot(d)];
      worst = std::max(worst, std::abs(v - value(d, face_point(layout, d, f))));
    });
  }
  return worst;
}

/// A uniform acceleration g along one axis on every interior face: rhs += dt g.
class UniformAcceleration final : public flow::MomentumSource {
 public:
  UniformAcceleration(const flow::StaggeredLayout& layout, int axis, double acceleration) {
    CLUMPFLOW_PETSC(DMCreateGlobalVector(layout.face_dm(), &field_));
    CLUMPFLOW_PETSC(VecZeroEntries(field_));
    const flow::StagArrayWrite array(layout.face_dm(), field_);
    flow::for_each_owned_face(layout, axis, [&](const flow::Index3& f) {
      if (!flow::is_boundary_face(layout, axis, f)) array.get()[f[2]][f[1]][f[0]][layout.face_slot(axis)] = acceleration;
    });
  }
  ~UniformAcceleration() override { VecDestroy(&field_); }
  UniformAcceleration(const UniformAcceleration&) = delete;
  UniformAcceleration& operator=(const UniformAcceleration&) = delete;
  void add_to_rhs(Vec rhs, double dt, double /*time*/) override { CLUMPFLOW_PETSC(VecAXPY(rhs, dt, field_)); }

 private:
  Vec field_ = nullptr;
};

}  // namespace clumpflow::test
