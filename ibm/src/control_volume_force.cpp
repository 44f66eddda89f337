// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/ibm/control_volume_force.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "clumpflow/core/petsc_check.hpp"
#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/flow/stag_arrays.hpp"

namespace clumpflow::ibm {
namespace {

using Index = flow::Index3;

}  // namespace

ControlVolumeForce::ControlVolumeForce(const flow::StaggeredLayout& layout, const Eigen::Vector3d& low, const Eigen::Vector3d& high,
                                       double kinematic_viscosity)
    : layout_(layout), viscosity_(kinematic_viscosity), h_(layout.axis(0).uniform_spacing) {
  for (int a = 0; a < 3; ++a) {
    const auto& axis = layout_.axis(a);
    const auto& f = axis.faces;
    const auto ua = static_cast<std::size_t>(a);
    const auto below = std::upper_bound(f.begin(), f.end(), low[a] + 1e-12) - f.begin() - 1;  // last face <= low
    const auto above = std::lower_bound(f.begin(), f.end(), high[a] - 1e-12) - f.begin();     // first face >= high
    faces_[ua] = {static_cast<PetscInt>(below), static_cast<PetscInt>(above)};
    const auto first = static_cast<PetscInt>(axis.uniform_first), last = static_cast<PetscInt>(axis.uniform_first + axis.uniform_count);
    if (below < 0 || faces_[ua][0] < first + 2 || faces_[ua][1] > last - 2 || faces_[ua][1] <= faces_[ua][0]) {
      throw std::invalid_argument("control volume must lie in the uniform grid box with two cells to spare");
    }
  }
}

Eigen::Vector3d ControlVolumeForce::volume_momentum(const PetscScalar* const* const* const* u) const {
  const auto& owned = layout_.owned();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (PetscInt k = std::max(owned.begin[2], faces_[2][0]); k < std::min(owned.begin[2] + owned.count[2], faces_[2][1]); ++k)
    for (PetscInt j = std::max(owned.begin[1], faces_[1][0]); j < std::min(owned.begin[1] + owned.count[1], faces_[1][1]); ++j)
      for (PetscInt i = std::max(owned.begin[0], faces_[0][0]); i < std::min(owned.begin[0] + owned.count[0], faces_[0][1]); ++i) {
        // cell-centred velocity: mean of the two faces normal to each axis
        sum.x() += 0.5 * (u[k][j][i][layout_.face_slot(0)] + u[k][j][i + 1][layout_.face_slot(0)]);
        sum.y() += 0.5 * (u[k][j][i][layout_.face_slot(1)] + u[k][j + 1][i][layout_.face_slot(1)]);
        sum.z() += 0.5 * (u[k][j][i][layout_.face_slot(2)] + u[k + 1][j][i][layout_.face_slot(2)]);
      }
  return sum * h_ * h_ * h_;
}

Eigen::Vector3d ControlVolumeForce::force(Vec velocity, Vec pressure, double dt) {
  const flow::StagArrayRead velocity_array(layout_.face_dm(), velocity);
  const flow::StagArrayRead pressure_array(layout_.cell_dm(), pressure);
  const auto u = velocity_array.get();
  const auto p = pressure_array.get();
  auto U = [&](int d, const Index& at) { return u[at[2]][at[1]][at[0]][layout_.face_slot(d)]; };
  auto P = [&](const Index& at) { return p[at[2]][at[1]][at[0]][layout_.cell_slot()]; };
  const auto& owned = layout_.owned();
  auto owns = [&](const Index& cell) {
    for (std::size_t a = 0; a < 3; ++a)
      if (cell[a] < owned.begin[a] || cell[a] >= owned.begin[a] + owned.count[a]) return false;
    return true;
  };
  const double area = h_ * h_;
  Eigen::Vector3d surface = Eigen::Vector3d::Zero();
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    const auto ua = std::size_t(a), ub = std::size_t(b), uc = std::size_t(c);
    for (int side = 0; side < 2; ++side) {
      const double s = side == 0 ? -1.0 : 1.0;  // outward normal s e_a
      for (PetscInt ib = faces_[ub][0]; ib < faces_[ub][1]; ++ib)
        for (PetscInt ic = faces_[uc][0]; ic < faces_[uc][1]; ++ic) {
          Index face{};
          face[ua] = faces_[ua][std::size_t(side)], face[ub] = ib, face[uc] = ic;
          if (!owns(face)) continue;  // the patch belongs to the owner of the cell on its high side
          const Index below = flow::shifted(face, a, -1);
          Eigen::Vector3d velocity_at{};
          velocity_at[a] = U(a, face);
          for (const int m : {b, c}) {  // tangential: mean of the four faces around the patch centre
            velocity_at[m] = 0.25 * (U(m, below) + U(m, flow::shifted(below, m, 1)) + U(m, face) + U(m, flow::shifted(face, m, 1)));
          }
          const double pressure_at = 0.5 * (P(below) + P(face));
          Eigen::Vector3d stress{};  // tau_{m a}
          stress[a] = 2.0 * viscosity_ * (U(a, flow::shifted(face, a, 1)) - U(a, below)) / (2.0 * h_);
          for (const int m : {b, c}) {
            const double centre_here = 0.5 * (U(m, face) + U(m, flow::shifted(face, m, 1)));
            const double centre_below = 0.5 * (U(m, below) + U(m, flow::shifted(below, m, 1)));
            const double dum_da = (centre_here - centre_below) / h_;
            const double dua_dm = (U(a, flow::shifted(face, m, 1)) - U(a, flow::shifted(face, m, -1))) / (2.0 * h_);
            stress[m] = viscosity_ * (dum_da + dua_dm);
          }
          Eigen::Vector3d contribution = -s * velocity_at * velocity_at[a] + s * stress;  // -u (u.n) + tau.n
          contribution[a] -= s * pressure_at;                                              // -p n
          surface += contribution * area;
        }
    }
  }
  const Eigen::Vector3d momentum_local = volume_momentum(u);
  double sums[6] = {surface.x(), surface.y(), surface.z(), momentum_local.x(), momentum_local.y(), momentum_local.z()};
  CLUMPFLOW_PETSC(MPI_Allreduce(MPI_IN_PLACE, sums, 6, MPI_DOUBLE, MPI_SUM, PetscObjectComm(reinterpret_cast<PetscObject>(velocity))));
  const Eigen::Vector3d momentum(sums[3], sums[4], sums[5]);
  Eigen::Vector3d result(sums[0], sums[1], sums[2]);
  if (has_previous_) result -= (momentum - previous_momentum_) / dt;  // -d/dt \int u dV
  previous_momentum_ = momentum;
  has_previous_ = true;
  return result;
}

}  // namespace clumpflow::ibm
