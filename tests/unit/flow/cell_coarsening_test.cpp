// SPDX-License-Identifier: BSD-3-Clause
// One coarsening step of a cell-centred axis for the pressure multigrid: the coarse faces, and linear interpolation
// weights checked against hand-computed values and against linear fields, which linear interpolation must reproduce.
#include "clumpflow/flow/cell_coarsening.hpp"

#include <gtest/gtest.h>

#include "poisson_test_problems.hpp"

using namespace clumpflow;

namespace {
std::vector<double> uniform_faces(int cells) {
  std::vector<double> faces;
  for (int f = 0; f <= cells; ++f) faces.push_back(f / static_cast<double>(cells));
  return faces;
}
double centre(const std::vector<double>& faces, std::size_t cell) { return 0.5 * (faces[cell] + faces[cell + 1]); }
}  // namespace

TEST(CellCoarsening, CoarseFacesAreEveryOtherFineFaceAndTheLast) {
  EXPECT_EQ(flow::coarsen_faces({0, 1, 2, 3, 4}), (std::vector<double>{0, 2, 4}));
  EXPECT_EQ(flow::coarsen_faces({0, 1, 2, 3, 4, 5}), (std::vector<double>{0, 2, 4, 5}));  // odd: the last coarse cell has one child
}

// Uniform cells: a fine centre lies h/2 from its parent's centre and 3h/2 from the next one, so 3/4 and 1/4.
TEST(CellCoarsening, UniformAxisWeighsParentThreeQuartersAndNeighbourOneQuarter) {
  const auto fine = uniform_faces(8);
  const auto w = flow::prolongation_weights(fine, flow::coarsen_faces(fine), false);
  ASSERT_EQ(w.size(), 8u);
  EXPECT_EQ(w[2].coarse_cell, (std::array<std::size_t, 2>{1, 0}));
  EXPECT_DOUBLE_EQ(w[2].weight[0], 0.75);
  EXPECT_DOUBLE_EQ(w[2].weight[1], 0.25);
  EXPECT_EQ(w[3].coarse_cell, (std::array<std::size_t, 2>{1, 2}));
  EXPECT_DOUBLE_EQ(w[3].weight[1], 0.25);
  // below the first and above the last coarse centre: constant (keeps an all-Neumann null space)
  EXPECT_DOUBLE_EQ(w[0].weight[0], 1.0);
  EXPECT_DOUBLE_EQ(w[7].weight[0], 1.0);
  EXPECT_EQ(w[7].coarse_cell[0], 3u);
}

TEST(CellCoarsening, PeriodicAxisInterpolatesAcrossTheEnds) {
  const auto fine = uniform_faces(8);
  const auto w = flow::prolongation_weights(fine, flow::coarsen_faces(fine), true);
  EXPECT_EQ(w[0].coarse_cell, (std::array<std::size_t, 2>{0, 3}));
  EXPECT_DOUBLE_EQ(w[0].weight[0], 0.75);
  EXPECT_DOUBLE_EQ(w[0].weight[1], 0.25);
  EXPECT_EQ(w[7].coarse_cell, (std::array<std::size_t, 2>{3, 0}));
  EXPECT_DOUBLE_EQ(w[7].weight[1], 0.25);
}

// On a stretched axis with an odd cell count, a linear field given at the coarse centres comes back exactly at every
// fine centre between the outermost coarse centres, and the weights always sum to one.
TEST(CellCoarsening, LinearFieldsAreInterpolatedExactlyOnAStretchedAxis) {
  const auto axis = test::unit_axis(1.0 / 20, 0.3, 0.7, 1.1);
  auto fine = axis.faces;
  if (axis.cell_count() % 2 == 0) fine.pop_back(), fine.back() = 1.0;  // make the count odd
  const auto coarse = flow::coarsen_faces(fine);
  const auto w = flow::prolongation_weights(fine, coarse, false);
  const auto field = [](double x) { return 2.0 - 3.0 * x; };
  const double first = centre(coarse, 0), last = centre(coarse, coarse.size() - 2);
  std::size_t inside = 0;
  for (std::size_t i = 0; i + 1 < fine.size(); ++i) {
    EXPECT_NEAR(w[i].weight[0] + w[i].weight[1], 1.0, 1e-14);
    const double value = w[i].weight[0] * field(centre(coarse, w[i].coarse_cell[0])) + w[i].weight[1] * field(centre(coarse, w[i].coarse_cell[1]));
    const double x = centre(fine, i);
    if (x < first || x > last) continue;
    EXPECT_NEAR(value, field(x), 1e-13) << "fine cell " << i;
    ++inside;
  }
  EXPECT_GE(inside, fine.size() - 3);
}
