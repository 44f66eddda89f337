// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Check of the face coefficient's restriction to the multigrid levels, shared by the one-rank unit tests and the
// two-rank mpi tests.
#include <algorithm>
#include <array>
#include <cmath>

#include "clumpflow/flow/cell_multigrid.hpp"
#include "clumpflow/flow/face_coefficient_levels.hpp"
#include "variable_coefficient_problems.hpp"

namespace clumpflow::test {

/// ε = 2 + x - 0.5 y + 0.25 z, positive on [0, 1]^3.
inline double linear_coefficient(const Point& x) { return 2.0 + x[0] - 0.5 * x[1] + 0.25 * x[2]; }

/// Largest difference, on all ranks and every level of the hierarchy, between the restricted ε of the linear field
/// on this rank's box faces and the field at the centre of those faces. The area-weighted mean of a linear field over
/// the fine faces tiling a coarse face is its value at the coarse face's centre (the centroid), so it must vanish to
/// rounding. Boundaries all Dirichlet, so that boundary faces are read and restricted too.
inline double linear_restriction_error(const flow::StaggeredLayout& layout, std::size_t& levels) {
  flow::PressureBoundaries dirichlet;
  for (auto& a : dirichlet.face) a = {flow::PressureBoundary::dirichlet_zero, flow::PressureBoundary::dirichlet_zero};
  const flow::CellMultigrid hierarchy(layout, dirichlet, 50);
  std::vector<flow::CellLevel> cell_levels;
  for (std::size_t l = 0; l < hierarchy.levels(); ++l) cell_levels.push_back(hierarchy.level(l));
  flow::FaceCoefficientLevels coefficients(layout, cell_levels, dirichlet);
  Vec epsilon = nullptr;
  DMCreateGlobalVector(layout.face_dm(), &epsilon);
  fill_face_coefficient(layout, epsilon, linear_coefficient);
  coefficients.update(epsilon);
  VecDestroy(&epsilon);
  double worst = 0.0;
  for (std::size_t l = 0; l < coefficients.levels(); ++l) {
    const flow::CellLevel& level = coefficients.cell_level(l);
    const flow::LevelFaces faces(level, layout.periodic_axes());
    const auto centre = [&](std::size_t a, PetscInt c) {
      return 0.5 * (level.faces[a][static_cast<std::size_t>(c)] + level.faces[a][static_cast<std::size_t>(c) + 1]);
    };
    for (int d = 0; d < 3; ++d) {
      const flow::FaceBlock& block = faces.box_block(d);
      for (PetscInt k = block.begin[2]; k < block.begin[2] + block.extent[2]; ++k)
        for (PetscInt j = block.begin[1]; j < block.begin[1] + block.extent[1]; ++j)
          for (PetscInt i = block.begin[0]; i < block.begin[0] + block.extent[0]; ++i) {
            const flow::FaceIndex face = {i, j, k};
            Point x{};
            for (std::size_t a = 0; a < 3; ++a)
              x[a] = static_cast<int>(a) == d ? level.faces[a][static_cast<std::size_t>(face[a])] : centre(a, face[a]);
            const auto normal = static_cast<std::size_t>(d);
            if (layout.periodic(d) && face[normal] == level.cells(d)) x[normal] = level.faces[normal].front();  // face n is face 0
            worst = std::max(worst, std::abs(coefficients.level(l).at(d, face) - linear_coefficient(x)));
          }
    }
  }
  levels = coefficients.levels();
  double global = 0.0;
  MPI_Allreduce(&worst, &global, 1, MPI_DOUBLE, MPI_MAX, PetscObjectComm(reinterpret_cast<PetscObject>(layout.cell_dm())));
  return global;
}

}  // namespace clumpflow::test
