// SPDX-License-Identifier: BSD-3-Clause
// The fluid fraction from clump spheres: the displaced volume is conserved (Σ (1 - ε) V_c = the clumps' volume, which
// the geometry module computes independently by its mass quadrature), one sphere in one cell displaces exactly its
// volume there, the divided method splits a sphere that spans three cells into thirds, and the floor is counted.
#include "clumpflow/unresolved/fluid_fraction.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/flow/stag_arrays.hpp"
#include "clumpflow/geometry/clump_io.hpp"
#include "clumpflow/geometry/mass_properties.hpp"
#include "clumpflow/unresolved/displaced_volume.hpp"

using namespace clumpflow;

namespace {

/// Σ (1 - ε_c) V_c over the cells.
double displaced_in_cells(const flow::StaggeredLayout& layout, Vec fraction) {
  double total = 0.0;
  const flow::StagArrayRead e(layout.cell_dm(), fraction);
  flow::for_each_owned_cell(layout, [&](const flow::Index3& c) {
    total += (1.0 - e.get()[c[2]][c[1]][c[0]][layout.cell_slot()]) * layout.cell_volume(c[0], c[1], c[2]);
  });
  return total;
}

double fraction_at(const flow::StaggeredLayout& layout, Vec fraction, const flow::Index3& c) {
  const flow::StagArrayRead e(layout.cell_dm(), fraction);
  return e.get()[c[2]][c[1]][c[0]][layout.cell_slot()];
}

struct Grid {
  flow::StaggeredLayout layout;
  Vec fraction = nullptr;
  explicit Grid(double ratio)
      : layout(PETSC_COMM_SELF,
               {flow::make_stretched_axis({0.0, 0.04, ratio > 1.0 ? 0.01 : 0.0, ratio > 1.0 ? 0.03 : 0.04, 0.0025, ratio}, "x"),
                flow::make_stretched_axis({0.0, 0.02, 0.0, 0.02, 0.0025, 1.0}, "y"), flow::make_stretched_axis({0.0, 0.03, 0.0, 0.03, 0.0025, 1.0}, "z")},
               {false, false, false}) {
    DMCreateGlobalVector(layout.cell_dm(), &fraction);
  }
  ~Grid() { VecDestroy(&fraction); }
  Grid(const Grid&) = delete;
  Grid& operator=(const Grid&) = delete;
};

}  // namespace

// 30 tori (12 overlapping spheres each, r = 1 mm, outer radius 4 mm; cells 2.5 mm) at the sites of an 8-10 mm lattice
// (apart from each other), shifted and turned at random: the cells hold exactly what the spheres displace (the
// deposit loses and repeats nothing, to round-off), which is the tori's volume, not the spheres' sum (which counts
// the overlaps twice).
TEST(FluidFraction, TheCellsHoldTheClumpsVolumeWithBothMethodsOnUniformAndStretchedGrids) {
  const auto torus = geometry::read_clump_file(std::string(CLUMPFLOW_SOURCE_DIR) + "/studies/clumps/torus_12spheres.txt").clump;
  const std::vector<double> displaced = unresolved::displaced_volumes(torus);
  double volume = 0.0;
  for (const double v : displaced) volume += v;
  double sphere_sum = 0.0;
  for (const auto& s : torus.spheres) sphere_sum += 4.0 / 3.0 * M_PI * s.radius * s.radius * s.radius;
  ASSERT_GT(sphere_sum, 1.05 * volume);  // the overlaps matter
  EXPECT_NEAR(volume, geometry::compute_mass_properties(torus).volume, 1e-12 * volume);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<unresolved::DisplacingSphere> spheres;
  int clumps = 0;
  for (const double x : {0.004, 0.012, 0.02, 0.028, 0.036})
    for (const double y : {0.005, 0.015})
      for (const double z : {0.005, 0.015, 0.025}) {
        const Eigen::Vector3d where = Eigen::Vector3d(x, y, z) + 0.0005 * Eigen::Vector3d(unit(random), unit(random), unit(random));
        const Eigen::Quaterniond turn = Eigen::Quaterniond::UnitRandom();
        for (std::size_t s = 0; s < torus.spheres.size(); ++s) {
          spheres.push_back({where + turn * torus.spheres[s].centre, torus.spheres[s].radius, displaced[s]});
        }
        ++clumps;
      }
  for (const double ratio : {1.0, 1.2}) {
    for (const auto method : {unresolved::VoidageMethod::centre, unresolved::VoidageMethod::divided}) {
      const Grid grid(ratio);
      const auto report = unresolved::FluidFraction(grid.layout, method, 0.01).compute(spheres, grid.fraction);
      EXPECT_EQ(report.floored_cells, 0);
      EXPECT_EQ(report.outside_volume, 0.0);
      EXPECT_NEAR(displaced_in_cells(grid.layout, grid.fraction), clumps * volume, 1e-12 * clumps * volume) << "ratio " << ratio;
      EXPECT_NEAR(report.displaced_volume, clumps * volume, 1e-12 * clumps * volume);
    }
  }
}

// Two equal overlapping spheres (r = 0.5 mm, centres 0.75 mm apart, studies/clumps/dumbbell_2spheres.txt): each
// displaces half the union, 2 V_ball - V_lens with the lens V_lens = pi (2r - d)^2 (d + 4r) / 12 (closed form), to the
// quadratures' tolerance 1e-9.
TEST(DisplacedVolume, TwoOverlappingSpheresShareTheUnionsVolumeEqually) {
  const auto dumbbell = geometry::read_clump_file(std::string(CLUMPFLOW_SOURCE_DIR) + "/studies/clumps/dumbbell_2spheres.txt").clump;
  const double r = 0.0005, d = 0.00075;
  const double lens = M_PI * (2 * r - d) * (2 * r - d) * (d + 4 * r) / 12.0;
  const double half_union = 0.5 * (2.0 * 4.0 / 3.0 * M_PI * r * r * r - lens);
  const auto volumes = unresolved::displaced_volumes(dumbbell);
  ASSERT_EQ(volumes.size(), 2u);
  for (const double v : volumes) EXPECT_NEAR(v, half_union, 1e-8 * half_union);
}

// A sphere of radius 0.5 mm in the middle of a 2.5 mm cell: that cell's ε = 1 - V/V_c exactly, every other cell 1.
// With R = 3 mm the divided method's lattice points at ±1.5 mm fall into the neighbouring cells: each of the three
// x-columns takes 9/27 of the volume.
TEST(FluidFraction, OneSphereDisplacesItsVolumeWhereItsPointsFall) {
  const Grid grid(1.0);
  const flow::Index3 cell{5, 3, 4};
  const Eigen::Vector3d centre(5.5 * 0.0025, 3.5 * 0.0025, 4.5 * 0.0025);
  const double cell_volume = std::pow(0.0025, 3);
  for (const auto method : {unresolved::VoidageMethod::centre, unresolved::VoidageMethod::divided}) {
    const double radius = 0.0005, volume = 4.0 / 3.0 * M_PI * std::pow(radius, 3);
    unresolved::FluidFraction(grid.layout, method, 0.01).compute({{centre, radius, volume}}, grid.fraction);
    EXPECT_DOUBLE_EQ(fraction_at(grid.layout, grid.fraction, cell), 1.0 - volume / cell_volume);
    EXPECT_EQ(fraction_at(grid.layout, grid.fraction, {4, 3, 4}), 1.0);
  }
  // R = 3 mm: lattice points at x - 1.5 mm, x, x + 1.5 mm: cells 4, 5, 6; in y and z they reach cells 2..4 and 3..5
  const double radius = 0.003, volume = 1e-9;
  unresolved::FluidFraction(grid.layout, unresolved::VoidageMethod::divided, 0.01).compute({{centre, radius, volume}}, grid.fraction);
  for (const PetscInt i : {4, 5, 6}) {
    double column = 0.0;  // displaced volume in the cells of x-index i
    for (PetscInt j = 2; j <= 4; ++j)
      for (PetscInt k = 3; k <= 5; ++k) column += (1.0 - fraction_at(grid.layout, grid.fraction, {i, j, k})) * cell_volume;
    EXPECT_NEAR(column, volume / 3.0, 1e-12 * volume) << "x cell " << i;  // read back through 1 - ε: round-off / (1 - ε)
  }
}

// Spheres packed beyond the floor: ε is held at ε_min there and the cells are counted; a sphere outside the box is
// reported, not deposited.
TEST(FluidFraction, TheFloorIsCountedAndVolumeOutsideTheBoxIsReported) {
  const Grid grid(1.0);
  const double cell_volume = std::pow(0.0025, 3);
  const Eigen::Vector3d centre(5.5 * 0.0025, 3.5 * 0.0025, 4.5 * 0.0025);
  const auto report = unresolved::FluidFraction(grid.layout, unresolved::VoidageMethod::centre, 0.3)
                          .compute({{centre, 0.001, 0.8 * cell_volume}, {Eigen::Vector3d(1.0, 0.0, 0.0), 0.001, 1e-9}}, grid.fraction);
  EXPECT_EQ(report.floored_cells, 1);
  EXPECT_NEAR(report.smallest_fraction, 0.2, 1e-12);
  EXPECT_EQ(fraction_at(grid.layout, grid.fraction, {5, 3, 4}), 0.3);
  EXPECT_EQ(report.outside_volume, 1e-9);
  EXPECT_THROW(unresolved::FluidFraction(grid.layout, unresolved::VoidageMethod::centre, 0.0), std::invalid_argument);
}
