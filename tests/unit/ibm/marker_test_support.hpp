// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared set-up for the marker-transfer tests (serial and two-rank): a sphere of diameter 1 in a grid
// that is uniform (h = 1/16) over [-1, 1]^3 and stretched outside.
#include <petscdmstag.h>

#include <random>
#include <utility>

#include "clumpflow/geometry/surface_markers.hpp"
#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/ibm/marker_transfer.hpp"
#include "clumpflow/flow/stag_arrays.hpp"

namespace clumpflow::test {

inline std::array<flow::StretchedAxis, 3> body_box() {
  const auto axis = flow::make_stretched_axis({-3.0, 3.0, -1.0, 1.0, 1.0 / 16, 1.1}, "x");
  return {axis, axis, axis};
}

inline std::vector<geometry::SurfaceMarker> sphere_markers(const flow::StaggeredLayout& layout) {
  geometry::Clump sphere;
  sphere.spheres = {{Eigen::Vector3d(0.01, -0.02, 0.03), 0.5}};
  return geometry::exposed_surface_markers(sphere, layout.axis(0).uniform_spacing, 0.3 * layout.axis(0).uniform_spacing);
}

template <class Value>
void set_face_field(const flow::StaggeredLayout& layout, Vec faces, Value&& value) {
  const flow::StagArrayWrite a(layout.face_dm(), faces);
  for (int d = 0; d < 3; ++d)
    flow::for_each_owned_face(layout, d, [&](const flow::Index3& f) {
      std::array<double, 3> x{};
      for (int b = 0; b < 3; ++b) {
        const auto m = std::size_t(f[std::size_t(b)]);
        x[std::size_t(b)] = b == d ? layout.axis(b).faces[m] : layout.axis(b).centre(m);
      }
      a.get()[f[2]][f[1]][f[0]][layout.face_slot(d)] = value(d, x);
    });
}

struct Pair {
  double grid = 0.0, markers = 0.0;
};

/// Total spread force (x component) and the adjointness pair, summed over all ranks of `comm`.
inline std::pair<Pair, Pair> spread_checks(const flow::StaggeredLayout& layout, const ibm::MarkerTransfer& transfer, MPI_Comm comm) {
  const double h = transfer.spacing();
  const auto& markers = transfer.local_markers();
  std::vector<Eigen::Vector3d> forces(markers.size());
  std::mt19937 random(4);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Pair total, adjoint;
  for (std::size_t l = 0; l < markers.size(); ++l) {
    forces[l] = Eigen::Vector3d(unit(random), unit(random), unit(random));
    total.markers += forces[l].x() * markers[l].area * h;
  }
  Vec spread = nullptr, u = nullptr;
  DMCreateGlobalVector(layout.face_dm(), &spread);
  DMCreateGlobalVector(layout.face_dm(), &u);
  VecZeroEntries(spread);
  transfer.spread(forces, spread);
  {  // sum of the x-face entries only
    const flow::StagArrayRead a(layout.face_dm(), spread);
    flow::for_each_owned_face(layout, 0, [&](const flow::Index3& f) { total.grid += a.get()[f[2]][f[1]][f[0]][layout.face_slot(0)] * h * h * h; });
  }
  set_face_field(layout, u, [](int d, const std::array<double, 3>& x) { return std::sin(2 * x[0] + d) * std::cos(x[1] - x[2]); });
  PetscScalar dot = 0.0;
  VecDot(spread, u, &dot);
  adjoint.grid = dot * h * h * h;
  std::vector<Eigen::Vector3d> interpolated;
  transfer.interpolate(u, interpolated);
  for (std::size_t l = 0; l < markers.size(); ++l) adjoint.markers += forces[l].dot(interpolated[l]) * markers[l].area * h;
  double local[2] = {total.markers, adjoint.markers};
  MPI_Allreduce(MPI_IN_PLACE, local, 2, MPI_DOUBLE, MPI_SUM, comm);
  MPI_Allreduce(MPI_IN_PLACE, &total.grid, 1, MPI_DOUBLE, MPI_SUM, comm);
  total.markers = local[0];
  adjoint.markers = local[1];
  VecDestroy(&spread);
  VecDestroy(&u);
  return {total, adjoint};
}

}  // namespace clumpflow::test
