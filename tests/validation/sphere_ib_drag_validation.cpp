// Resolved drag of a sphere (D = 1) at Re = 20 in a uniform stream, h = D/16, domain [-5, 10] x [-5, 5]^2
// stretched by 1.1 outside [-0.75, 0.75]^3 (the PetIBM set-up of the issue), run to a steady c_D.
// Reference: Clift-Grace-Weber's standard curve gives 2.735 at Re = 20 (drag_formulas.md sec. 1.4); the
// data of Roos & Willmarth near Re = 21 scatter by ~5 %. Direct forcing without marker retraction is known to
// over-predict drag by several percent at this resolution (Breugem 2012), so the first check is 10 %.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "clumpflow/geometry/surface_markers.hpp"
#include "clumpflow/ibm/face_loops.hpp"
#include "clumpflow/ibm/fractional_step.hpp"
#include "clumpflow/ibm/stag_arrays.hpp"

using namespace clumpflow;

TEST(SphereDrag, SteadyDragAtReynolds20) {
  const double h = 1.0 / 16, re = 20.0, speed = 1.0, nu = speed * 1.0 / re;
  const auto x = ibm::make_stretched_axis({-5.0, 10.0, -0.75, 0.75, h, 1.1}, "x");
  const auto y = ibm::make_stretched_axis({-5.0, 5.0, -0.75, 0.75, h, 1.1}, "y");
  const ibm::StaggeredLayout layout(PETSC_COMM_WORLD, {x, y, y});
  const double dt = 0.4 * h / speed;
  ibm::FractionalStep solver(layout, nu, dt, ibm::FlowBoundaries::stream(speed));
  geometry::Clump sphere;
  sphere.spheres = {{Eigen::Vector3d::Zero(), 0.5}};
  const auto retraction = 0.3 * h;
  ibm::DirectForcing body(layout, geometry::exposed_surface_markers(sphere, h, retraction), 2, Eigen::Vector3d::Zero());
  solver.set_body(&body);
  {
    const ibm::StagArrayWrite u(layout.face_dm(), solver.velocity());
    ibm::for_each_owned_face(layout, 0, [&](const ibm::Index3& f) { u.get()[f[2]][f[1]][f[0]][layout.face_slot(0)] = speed; });
  }
  const double dynamic = 0.5 * speed * speed * std::numbers::pi / 4.0;
  double cd = 0.0, previous = 0.0;
  PetscMPIInt rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  for (int n = 1; n <= 2000; ++n) {
    const auto stats = solver.step();
    cd = stats.forcing.body_force.x() / dynamic;
    if (n % 100 == 0) {
      if (rank == 0) std::printf("step %d t %.2f c_D %.5f lift %.2e %.2e slip %.2e p-its %d\n", n, solver.time(), cd, stats.forcing.body_force.y() / dynamic,
                                 stats.forcing.body_force.z() / dynamic, stats.forcing.max_marker_slip, int(stats.pressure_iterations));
      if (std::abs(cd - previous) < 1e-4 * std::abs(cd)) break;
      previous = cd;
    }
  }
  if (rank == 0) std::printf("c_D = %.5f at Re = %.0f, D/h = 16, against 2.735 (Clift-Grace-Weber)\n", cd, re);
  EXPECT_NEAR(cd, 2.735, 0.10 * 2.735);
}
