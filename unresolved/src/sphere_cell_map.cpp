// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/unresolved/sphere_cell_map.hpp"

#include <array>
#include <stdexcept>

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

SphereCellMap::SphereCellMap(const flow::StaggeredLayout& layout, VoidageMethod method) : layout_(layout), method_(method) {
  const auto& count = layout_.owned().count;
  owned_cells_ = static_cast<std::size_t>(count[0] * count[1] * count[2]);
  if (owned_cells_ >= (std::size_t{1} << 32)) throw std::invalid_argument("sphere-cell map: more than 2^32 cells on one rank");
}

void SphereCellMap::build(std::span<const Eigen::Vector3d> centres, std::span<const double> radii) {
  if (centres.size() != radii.size()) throw std::invalid_argument("sphere-cell map: as many radii as centres expected");
  const auto& owned = layout_.owned();
  const std::vector<Eigen::Vector3d> centre_only = {Eigen::Vector3d::Zero()};
  const auto& offsets = method_ == VoidageMethod::divided ? divided_offsets() : centre_only;
  const double share = 1.0 / static_cast<double>(offsets.size());
  start_.assign(1, 0);
  shares_.clear();
  outside_.assign(centres.size(), 0.0);
  for (std::size_t s = 0; s < centres.size(); ++s) {
    const std::size_t first = shares_.size();
    for (const Eigen::Vector3d& offset : offsets) {
      const Eigen::Vector3d point = centres[s] + radii[s] * offset;
      std::array<PetscInt, 3> cell{};
      bool inside = true, mine = true;
      for (std::size_t a = 0; a < 3; ++a) {
        const flow::StretchedAxis& axis = layout_.axis(static_cast<int>(a));
        if (!axis.contains(point[static_cast<Eigen::Index>(a)])) {
          inside = false;
          break;
        }
        cell[a] = static_cast<PetscInt>(axis.cell_at(point[static_cast<Eigen::Index>(a)])) - owned.begin[a];
        mine = mine && cell[a] >= 0 && cell[a] < owned.count[a];
      }
      if (!inside) {
        outside_[s] += share;
        continue;
      }
      if (!mine) continue;
      const auto index = static_cast<std::uint32_t>(cell[0] + owned.count[0] * (cell[1] + owned.count[1] * cell[2]));
      bool merged = false;  // several points of one sphere in one cell: one share
      for (std::size_t k = first; k < shares_.size() && !merged; ++k) {
        if (shares_[k].cell == index) {
          shares_[k].weight += share;
          merged = true;
        }
      }
      if (!merged) shares_.push_back({index, share});
    }
    start_.push_back(static_cast<std::uint32_t>(shares_.size()));
  }
}

}  // namespace clumpflow::unresolved
