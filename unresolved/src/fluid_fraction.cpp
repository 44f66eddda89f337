// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/unresolved/fluid_fraction.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "clumpflow/core/petsc_check.hpp"
#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/flow/stag_arrays.hpp"

namespace clumpflow::unresolved {
const std::vector<Eigen::Vector3d>& divided_offsets() {
  static const std::vector<Eigen::Vector3d> offsets = [] {
    std::vector<Eigen::Vector3d> points;
    for (int k = -1; k <= 1; ++k)
      for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) points.emplace_back(0.5 * i, 0.5 * j, 0.5 * k);  // |p| <= sqrt(3)/2 < 1
    return points;
  }();
  return offsets;
}

FluidFraction::FluidFraction(const flow::StaggeredLayout& layout, VoidageMethod method, double minimum_fraction)
    : layout_(layout), method_(method), minimum_(minimum_fraction) {
  if (!(minimum_fraction > 0.0 && minimum_fraction < 1.0)) throw std::invalid_argument("the minimum fluid fraction must lie in (0, 1)");
}

FluidFractionReport FluidFraction::compute(const std::vector<DisplacingSphere>& spheres, Vec fraction) const {
  FluidFractionReport report;
  const auto& owned = layout_.owned();
  const std::array<PetscInt, 3> count = owned.count;
  std::vector<double> solid(static_cast<std::size_t>(count[0] * count[1] * count[2]), 0.0);  // Σ w V per owned cell
  int rank = 0;
  CLUMPFLOW_PETSC(MPI_Comm_rank(PetscObjectComm(reinterpret_cast<PetscObject>(fraction)), &rank));
  const std::vector<Eigen::Vector3d> centre_only = {Eigen::Vector3d::Zero()};
  const auto& offsets = method_ == VoidageMethod::divided ? divided_offsets() : centre_only;
  const double share = 1.0 / static_cast<double>(offsets.size());
  for (const DisplacingSphere& sphere : spheres) {
    for (const Eigen::Vector3d& offset : offsets) {
      const Eigen::Vector3d point = sphere.centre + sphere.radius * offset;
      std::array<PetscInt, 3> cell{};
      bool inside = true, mine = true;
      for (int a = 0; a < 3; ++a) {
        const flow::StretchedAxis& axis = layout_.axis(a);
        if (!axis.contains(point[a])) {
          inside = false;
          break;
        }
        cell[static_cast<std::size_t>(a)] = static_cast<PetscInt>(axis.cell_at(point[a])) - owned.begin[static_cast<std::size_t>(a)];
        mine = mine && cell[static_cast<std::size_t>(a)] >= 0 && cell[static_cast<std::size_t>(a)] < count[static_cast<std::size_t>(a)];
      }
      const double part = share * sphere.volume;
      if (!inside) {
        if (rank == 0) report.outside_volume += part;
        continue;
      }
      if (!mine) continue;
      solid[static_cast<std::size_t>(cell[0] + count[0] * (cell[1] + count[1] * cell[2]))] += part;
      report.displaced_volume += part;
    }
  }
  {
    const flow::StagArrayWrite out(layout_.cell_dm(), fraction);
    flow::for_each_owned_cell(layout_, [&](const flow::Index3& c) {
      const PetscInt i = c[0] - owned.begin[0], j = c[1] - owned.begin[1], k = c[2] - owned.begin[2];
      const double epsilon = 1.0 - solid[static_cast<std::size_t>(i + count[0] * (j + count[1] * k))] / layout_.cell_volume(c[0], c[1], c[2]);
      report.smallest_fraction = std::min(report.smallest_fraction, epsilon);
      if (epsilon < minimum_) ++report.floored_cells;
      out.get()[c[2]][c[1]][c[0]][layout_.cell_slot()] = std::max(epsilon, minimum_);
    });
  }
  MPI_Comm comm = PetscObjectComm(reinterpret_cast<PetscObject>(fraction));
  std::array<double, 2> sums = {report.displaced_volume, report.outside_volume};
  CLUMPFLOW_PETSC(MPI_Allreduce(MPI_IN_PLACE, sums.data(), 2, MPI_DOUBLE, MPI_SUM, comm));
  report.displaced_volume = sums[0], report.outside_volume = sums[1];
  CLUMPFLOW_PETSC(MPI_Allreduce(MPI_IN_PLACE, &report.floored_cells, 1, MPI_LONG, MPI_SUM, comm));
  CLUMPFLOW_PETSC(MPI_Allreduce(MPI_IN_PLACE, &report.smallest_fraction, 1, MPI_DOUBLE, MPI_MIN, comm));
  return report;
}

}  // namespace clumpflow::unresolved
