#pragma once
/// @brief The union surface: per-sphere exposed area A_fs (surface not inside another sphere),
/// a_fs = A_fs / (4 pi r^2) (shared/model.md), union surface S = sum A_fs and sphericity
/// phi = pi d_V^2 / S (Wadell).
#include <vector>

#include "clumpflow/geometry/clump.hpp"

namespace clumpflow::geometry {

struct SurfaceProperties {
  std::vector<double> exposed_area;      ///< A_fs per sphere, m^2
  std::vector<double> exposed_fraction;  ///< a_fs per sphere
  double union_area = 0.0;               ///< S, m^2
};

/// Exact when no two caps on one sphere overlap; otherwise adaptive ring quadrature to `relative_tolerance`.
[[nodiscard]] SurfaceProperties compute_surface(const Clump& clump, double relative_tolerance = 1e-10);

/// phi = pi d_V^2 / S.
[[nodiscard]] double sphericity(double volume_equivalent_diameter, double union_area);

}  // namespace clumpflow::geometry
