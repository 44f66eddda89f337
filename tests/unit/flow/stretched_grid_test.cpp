// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/flow/stretched_grid.hpp"

#include <gtest/gtest.h>

#include "clumpflow/core/input_error.hpp"

using namespace clumpflow::flow;

TEST(StretchedGrid, UniformWhenTheBoxFillsTheDomain) {
  const auto axis = make_stretched_axis({0.0, 2.0, 0.0, 2.0, 0.25, 1.1}, "x");
  ASSERT_EQ(axis.cell_count(), 8u);
  for (std::size_t c = 0; c < 8; ++c) EXPECT_NEAR(axis.width(c), 0.25, 1e-15);
  EXPECT_TRUE(is_uniform_over(axis, 0.0, 2.0));
}

// The PetIBM sphere set-up of the issue: [-5, 10] in D, h = D/16 near the body, stretching 1.1.
TEST(StretchedGrid, StretchesGeometricallyToTheDomainEnds) {
  const auto axis = make_stretched_axis({-5.0, 10.0, -0.75, 0.75, 1.0 / 16, 1.1}, "x");
  EXPECT_DOUBLE_EQ(axis.faces.front(), -5.0);
  EXPECT_DOUBLE_EQ(axis.faces.back(), 10.0);
  EXPECT_EQ(axis.uniform_count, 24u);
  EXPECT_TRUE(is_uniform_over(axis, -0.75, 0.75));
  EXPECT_LE(axis.stretch_ratio_low, 1.1);
  EXPECT_LE(axis.stretch_ratio_high, 1.1);
  for (std::size_t c = 0; c + 1 < axis.cell_count(); ++c) {
    EXPECT_GT(axis.faces[c + 1], axis.faces[c]);
    const double ratio = axis.width(c + 1) / axis.width(c);
    EXPECT_LE(std::max(ratio, 1.0 / ratio), 1.1 + 1e-12) << "cell " << c;
  }
  // the first stretched cell grows from h by the ratio actually used
  EXPECT_NEAR(axis.width(axis.uniform_first + axis.uniform_count) / axis.uniform_spacing, axis.stretch_ratio_high, 1e-12);
}

TEST(StretchedGrid, RejectsInconsistentSpecs) {
  EXPECT_THROW((void)make_stretched_axis({0.0, 1.0, 0.5, 0.4, 0.1, 1.1}, "x"), clumpflow::InputError);
  EXPECT_THROW((void)make_stretched_axis({0.0, 1.0, 0.2, 0.4, -0.1, 1.1}, "x"), clumpflow::InputError);
  EXPECT_THROW((void)make_stretched_axis({0.0, 1.0, 0.2, 0.4, 0.1, 0.9}, "x"), clumpflow::InputError);
}
