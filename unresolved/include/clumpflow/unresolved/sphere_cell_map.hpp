// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Which owned cells of this rank each sphere reaches, and with what weight w_sc (Σ_c w_sc = 1 over all ranks
/// while the sphere lies in the domain): the one footprint of a sphere that the fluid fraction, the interpolation of
/// the fluid to the sphere and the spreading of the exchange back to the fluid all use (docs/unresolved.md,
/// "Coupling"). Methods (VoidageMethod):
///   centre   w = 1 in the cell holding the centre;
///   divided  27 equal parts at the points of the cubic lattice of spacing R/2 around the centre (all inside the
///            sphere), each in the cell holding its point.
/// Cells are half-open [face_m, face_m+1) along each axis, the last one closed. Each rank keeps only the parts in its
/// own cells, so a part counts once over the ranks.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::unresolved {

enum class VoidageMethod { centre, divided };

/// The offsets (in sphere radii) of the divided method's 27 points.
[[nodiscard]] const std::vector<Eigen::Vector3d>& divided_offsets();

/// One part of a sphere in one owned cell.
struct CellShare {
  std::uint32_t cell = 0;  ///< owned-cell index i + n_i (j + n_j k), offsets from the rank's first owned cell
  double weight = 0.0;     ///< w_sc
};

class SphereCellMap {
 public:
  SphereCellMap(const flow::StaggeredLayout& layout, VoidageMethod method);

  /// The footprint of every sphere (centres and radii in the same order). Not collective.
  void build(std::span<const Eigen::Vector3d> centres, std::span<const double> radii);

  [[nodiscard]] std::size_t sphere_count() const { return start_.empty() ? 0 : start_.size() - 1; }
  /// The shares of sphere s in this rank's cells.
  [[nodiscard]] std::span<const CellShare> shares(std::size_t s) const {
    return {shares_.data() + start_[s], shares_.data() + start_[s + 1]};
  }
  /// The weight of sphere s outside the domain (the same on every rank).
  [[nodiscard]] double outside_weight(std::size_t s) const { return outside_[s]; }
  [[nodiscard]] std::size_t owned_cell_count() const { return owned_cells_; }
  [[nodiscard]] VoidageMethod method() const { return method_; }
  [[nodiscard]] const flow::StaggeredLayout& layout() const { return layout_; }

 private:
  const flow::StaggeredLayout& layout_;
  VoidageMethod method_;
  std::size_t owned_cells_ = 0;
  std::vector<std::uint32_t> start_;  // CSR: shares of sphere s in [start_[s], start_[s+1])
  std::vector<CellShare> shares_;
  std::vector<double> outside_;
};

}  // namespace clumpflow::unresolved
