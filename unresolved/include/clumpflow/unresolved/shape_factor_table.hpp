// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The Hoelzer-Sommerfeld shape factors of one clump over all flow directions, for the coupling's per-clump
/// drag (docs/unresolved.md, "Drag per sphere"). The direction-dependent areas A_perp(e) (projected normal to e) and
/// A_par(e) (mean over roll of the areas projected on planes containing e) are evaluated exactly (geometry/projection.hpp)
/// at the nodes of a cube map laid out as geometry::DirectionTable's (six faces of (n+1)^2 gnomonic nodes, bilinear
/// on the face of the largest component) and interpolated; both are even in e, so only the faces +x, +y, +z are
/// stored and -e is looked up as e. Then (docs/conventions.md §6)
///   phi = pi d_V^2 / S,  phi_perp(e) = (pi d_V^2/4) / A_perp(e),  phi_par(e) = (pi d_V^2/4) / (S/2 - A_par(e)).
#include <Eigen/Core>
#include <vector>

#include "clumpflow/drag/shape_factors.hpp"
#include "clumpflow/geometry/clump.hpp"

namespace clumpflow::unresolved {

struct ProjectedAreas {
  double crosswise = 0.0;     ///< A_perp(e), m^2
  double longitudinal = 0.0;  ///< A_par(e), m^2
};

class ShapeFactorTable {
 public:
  /// Evaluates A_perp and A_par at the 3 (n+1)^2 nodes of the faces +x, +y, +z (body frame of `clump`).
  /// Throws std::invalid_argument for cells_per_face < 1 or d_V, S not finite > 0.
  ShapeFactorTable(const geometry::Clump& clump, int cells_per_face, double volume_equivalent_diameter, double union_area);

  /// Interpolated areas for `direction` (body frame, finite and non-zero, need not be normalised).
  [[nodiscard]] ProjectedAreas areas(const Eigen::Vector3d& direction) const;
  /// phi (direction-free) with phi_perp and phi_par from the interpolated areas.
  [[nodiscard]] drag::ShapeFactors shape_factors(const Eigen::Vector3d& direction) const;

  [[nodiscard]] int cells_per_face() const { return cells_; }
  [[nodiscard]] double sphericity() const { return sphericity_; }

 private:
  int cells_ = 0;
  double reference_area_ = 0.0;  ///< pi d_V^2 / 4
  double half_surface_ = 0.0;    ///< S / 2
  double sphericity_ = 0.0;
  std::vector<ProjectedAreas> nodes_;  ///< [face 0..2 = +x, +y, +z][j][i]
};

}  // namespace clumpflow::unresolved
