// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/unresolved/shape_factor_table.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "clumpflow/geometry/projection.hpp"
#include "clumpflow/geometry/surface.hpp"

namespace clumpflow::unresolved {
namespace {
// Face k (0, 1, 2 = +x, +y, +z): the face coordinates are the two other axes in cyclic order (as geometry::DirectionTable).
int first_axis(int major) { return (major + 1) % 3; }
int second_axis(int major) { return (major + 2) % 3; }
}  // namespace

ShapeFactorTable::ShapeFactorTable(const geometry::Clump& clump, int cells_per_face, double volume_equivalent_diameter,
                                   double union_area)
    : cells_(cells_per_face) {
  if (cells_per_face < 1) throw std::invalid_argument("shape factor table needs at least one cell per face");
  if (!(std::isfinite(volume_equivalent_diameter) && volume_equivalent_diameter > 0.0 && std::isfinite(union_area) && union_area > 0.0))
    throw std::invalid_argument("shape factor table needs d_V and S finite and > 0");
  reference_area_ = std::numbers::pi * volume_equivalent_diameter * volume_equivalent_diameter / 4.0;
  half_surface_ = union_area / 2.0;
  sphericity_ = geometry::sphericity(volume_equivalent_diameter, union_area);  // phi = pi d_V^2 / S (Wadell)
  const std::size_t side = static_cast<std::size_t>(cells_) + 1;
  nodes_.resize(3 * side * side);
  for (int face = 0; face < 3; ++face) {
    for (std::size_t j = 0; j < side; ++j) {
      for (std::size_t i = 0; i < side; ++i) {
        Eigen::Vector3d e = Eigen::Vector3d::Zero();
        e[face] = 1.0;
        e[first_axis(face)] = -1.0 + 2.0 * static_cast<double>(i) / cells_;
        e[second_axis(face)] = -1.0 + 2.0 * static_cast<double>(j) / cells_;
        e.normalize();
        nodes_[(static_cast<std::size_t>(face) * side + j) * side + i] = {geometry::projected_area(clump, e),
                                                                          geometry::mean_longitudinal_projected_area(clump, e)};
      }
    }
  }
}

ProjectedAreas ShapeFactorTable::areas(const Eigen::Vector3d& direction) const {
  const Eigen::Vector3d magnitude = direction.cwiseAbs();
  int major = 0;
  const double scale = magnitude.maxCoeff(&major);
  if (!(scale > 0.0) || !std::isfinite(scale)) throw std::invalid_argument("shape factor lookup needs a finite non-zero direction");
  const double sign = direction[major] < 0.0 ? -1.0 : 1.0;  // A(-e) = A(e): look up on the positive face
  const double n = cells_;
  // gnomonic face coordinates in [-1, 1] mapped to node index space [0, n]
  const double x = std::clamp((sign * direction[first_axis(major)] / scale + 1.0) * 0.5 * n, 0.0, n);
  const double y = std::clamp((sign * direction[second_axis(major)] / scale + 1.0) * 0.5 * n, 0.0, n);
  const std::size_t i0 = std::min(static_cast<std::size_t>(x), static_cast<std::size_t>(cells_ - 1));
  const std::size_t j0 = std::min(static_cast<std::size_t>(y), static_cast<std::size_t>(cells_ - 1));
  const double fx = x - static_cast<double>(i0), fy = y - static_cast<double>(j0);
  const std::size_t side = static_cast<std::size_t>(cells_) + 1;
  const ProjectedAreas* n00 = &nodes_[(static_cast<std::size_t>(major) * side + j0) * side + i0];
  const ProjectedAreas* n10 = n00 + 1;
  const ProjectedAreas* n01 = n00 + side;
  const ProjectedAreas* n11 = n01 + 1;
  const double w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;  // bilinear
  return {w00 * n00->crosswise + w10 * n10->crosswise + w01 * n01->crosswise + w11 * n11->crosswise,
          w00 * n00->longitudinal + w10 * n10->longitudinal + w01 * n01->longitudinal + w11 * n11->longitudinal};
}

drag::ShapeFactors ShapeFactorTable::shape_factors(const Eigen::Vector3d& direction) const {
  const ProjectedAreas a = areas(direction);
  // Hoelzer & Sommerfeld 2008 (docs/conventions.md §6): phi_perp = (pi d_V^2/4)/A_perp, phi_par = (pi d_V^2/4)/(S/2 - A_par)
  return {sphericity_, reference_area_ / a.crosswise, reference_area_ / (half_surface_ - a.longitudinal)};
}

}  // namespace clumpflow::unresolved
