// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A jet through a disc patch in the floor of a box with walls, for the boundary tests on one and two ranks.
#include <array>

#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/flow/flow_boundaries.hpp"
#include "clumpflow/flow/stag_arrays.hpp"
#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::test {

/// A box [-1, 1]^2 x [0, 3], h = 1/8, no-slip walls, a jet through a disc of radius 0.3 in the floor (w = 1, ramped
/// over 0.2), and the top as `top`.
struct JetBox {
  static constexpr double kRadius = 0.3, kRamp = 0.2;
  flow::StaggeredLayout layout;
  flow::FlowBoundaries boundaries;

  JetBox(MPI_Comm comm, flow::FlowBoundary top)
      : layout(comm,
               {flow::make_stretched_axis({-1.0, 1.0, -1.0, 1.0, 0.125, 1.0}, "x"), flow::make_stretched_axis({-1.0, 1.0, -1.0, 1.0, 0.125, 1.0}, "y"),
                flow::make_stretched_axis({0.0, 3.0, 0.0, 3.0, 0.125, 1.0}, "z")},
               {false, false, false}) {
    for (auto& axis : boundaries.face)
      for (auto& side : axis) side.kind = flow::FlowBoundary::no_slip_wall;
    flow::InletPatch disc;
    disc.shape = flow::InletPatch::Shape::disc;
    disc.radius = kRadius;
    disc.velocity = Eigen::Vector3d(0.0, 0.0, 1.0);
    disc.ramp_time = kRamp;
    boundaries.face[2][0].kind = flow::FlowBoundary::velocity_inlet;
    boundaries.face[2][0].patches = {disc};
    boundaries.face[2][1].kind = top;
    boundaries.face[2][1].convection_speed = 1.0;
  }

  /// Flux through the floor (into the box) and through the top (out of it), over this rank's faces.
  [[nodiscard]] std::array<double, 2> fluxes(Vec velocity) const {
    std::array<double, 2> q{};
    const flow::StagArrayRead u(layout.face_dm(), velocity);
    flow::for_each_owned_face(layout, 2, [&](const flow::Index3& f) {
      const double flux = u.get()[f[2]][f[1]][f[0]][layout.face_slot(2)] * layout.face_area(2, f);
      if (f[2] == 0) q[0] += flux;
      if (f[2] == layout.cells(2)) q[1] += flux;
    });
    return q;
  }

  /// The discrete area of the disc: the floor faces whose centres lie inside it, counted here from the grid.
  [[nodiscard]] double disc_area() const {
    double area = 0.0;
    for (PetscInt j = 0; j < layout.cells(1); ++j)
      for (PetscInt i = 0; i < layout.cells(0); ++i) {
        const double x = layout.centre(0, i), y = layout.centre(1, j);
        if (x * x + y * y <= kRadius * kRadius) area += layout.cell_width(0, i) * layout.cell_width(1, j);
      }
    return area;
  }
};

}  // namespace clumpflow::test
