// SPDX-License-Identifier: BSD-3-Clause
// Run under mpiexec -n 2: the fluid fraction on two ranks equals, cell by cell, the one each rank computes alone on
// the whole grid (every rank is given every sphere and deposits the parts in its own cells, so no part is lost or
// counted twice across the rank boundary); spheres are spread over the whole box so both ranks hold some.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/flow/stag_arrays.hpp"
#include "clumpflow/unresolved/fluid_fraction.hpp"

using namespace clumpflow;

namespace {

std::array<flow::StretchedAxis, 3> box() {
  return {flow::make_stretched_axis({0.0, 0.04, 0.01, 0.03, 0.0025, 1.2}, "x"), flow::make_stretched_axis({0.0, 0.02, 0.0, 0.02, 0.0025, 1.0}, "y"),
          flow::make_stretched_axis({0.0, 0.03, 0.0, 0.03, 0.0025, 1.0}, "z")};
}

}  // namespace

TEST(FluidFractionRanks, TwoRanksGiveTheOneRankFieldCellByCell) {
  PetscMPIInt size = 0;
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  ASSERT_GE(size, 2) << "run this executable with mpiexec -n 2";
  std::mt19937 random(11);  // the same spheres on every rank
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<unresolved::DisplacingSphere> spheres;
  for (int n = 0; n < 400; ++n) {
    spheres.push_back({Eigen::Vector3d(0.04 * unit(random), 0.02 * unit(random), 0.03 * unit(random)), 0.0005 + 0.001 * unit(random), 2e-9 * unit(random)});
  }
  for (const auto method : {unresolved::VoidageMethod::centre, unresolved::VoidageMethod::divided}) {
    const flow::StaggeredLayout parallel(PETSC_COMM_WORLD, box(), {false, false, false});
    const flow::StaggeredLayout serial(PETSC_COMM_SELF, box(), {false, false, false});
    Vec split = nullptr, whole = nullptr;
    DMCreateGlobalVector(parallel.cell_dm(), &split);
    DMCreateGlobalVector(serial.cell_dm(), &whole);
    const auto report = unresolved::FluidFraction(parallel, method, 0.01).compute(spheres, split);
    const auto alone = unresolved::FluidFraction(serial, method, 0.01).compute(spheres, whole);
    EXPECT_NEAR(report.displaced_volume + report.outside_volume, alone.displaced_volume + alone.outside_volume, 1e-15);
    double worst = 0.0;
    {
      const flow::StagArrayRead a(parallel.cell_dm(), split), b(serial.cell_dm(), whole);
      flow::for_each_owned_cell(parallel, [&](const flow::Index3& c) {
        worst = std::max(worst, std::abs(a.get()[c[2]][c[1]][c[0]][parallel.cell_slot()] - b.get()[c[2]][c[1]][c[0]][serial.cell_slot()]));
      });
    }
    double global = 0.0;
    MPI_Allreduce(&worst, &global, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
    EXPECT_EQ(global, 0.0);  // the same parts summed in the same order in each cell
    VecDestroy(&split);
    VecDestroy(&whole);
  }
}
