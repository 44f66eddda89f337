// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Interpolation of the face velocity to Lagrangian markers and spreading of marker forces back to
/// the faces, with the 3-point kernel of delta_kernel.hpp in each direction (Uhlmann 2005):
///   U(X_l) = sum_f u_f phi_h(x_f - X_l)                     (phi_h = product of phi((x - X)/h) per axis)
///   f_f   += sum_l F_l phi_h(x_f - X_l) dV_l / h^3           (dV_l = marker area times h)
/// Markers must lie in the uniform part of the grid, at least two cells from its edge (checked). Each rank
/// handles the markers inside its owned cells; their kernel support is inside its ghosted region (DMStag
/// stencil width 2), and spread contributions to ghost faces are added to their owners.
#include <Eigen/Core>
#include <petscdmstag.h>

#include <vector>

#include "clumpflow/geometry/surface_markers.hpp"
#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::ibm {

class MarkerTransfer {
 public:
  /// Keeps the markers of `all_markers` that lie in this rank's owned cells. Throws std::invalid_argument
  /// if a marker is outside the uniform region (two cells of margin).
  MarkerTransfer(const flow::StaggeredLayout& layout, const std::vector<geometry::SurfaceMarker>& all_markers);

  [[nodiscard]] const std::vector<geometry::SurfaceMarker>& local_markers() const { return markers_; }
  /// Index in `all_markers` of each local marker.
  [[nodiscard]] const std::vector<std::size_t>& global_indices() const { return global_indices_; }
  [[nodiscard]] double spacing() const { return h_; }

  /// Velocity at each local marker.
  void interpolate(Vec faces, std::vector<Eigen::Vector3d>& velocities) const;

  /// faces += spread of the force densities (per unit volume of the markers' shells) at the local markers.
  void spread(const std::vector<Eigen::Vector3d>& force_densities, Vec faces) const;

 private:
  /// Calls body(face index, weight) for every face normal to d in the kernel support of `position`.
  template <class Body>
  void for_each_support_face(int d, const Eigen::Vector3d& position, Body&& body) const;

  const flow::StaggeredLayout& layout_;
  double h_ = 0.0;
  std::vector<geometry::SurfaceMarker> markers_;
  std::vector<std::size_t> global_indices_;
};

}  // namespace clumpflow::ibm
