// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief One coarsening step of a cell-centred grid axis, for the geometric multigrid of the pressure Poisson
/// equation (cell_multigrid.hpp): coarse cell I merges fine cells 2I and 2I + 1 (the last coarse cell keeps one
/// fine cell when the count is odd), and a fine cell's value is interpolated linearly between the two coarse
/// centres around its own — second-order prolongation, so that with its transpose as restriction the orders add
/// to 3 > 2, the condition for a V-cycle that does not degrade with levels on a second-order operator
/// (Hemker 1990; Wesseling, "An Introduction to Multigrid Methods", 1992, sec. 5.3). Beyond the outermost coarse
/// centre of a bounded axis the value is taken constant (which keeps constants exact, so an all-Neumann
/// problem's null space carries to the coarse levels); on a periodic axis the neighbour wraps.
#include <array>
#include <cstddef>
#include <vector>

namespace clumpflow::flow {

/// The faces of the coarse axis: every other fine face and the last one (n_c = ceil(n / 2) cells).
[[nodiscard]] std::vector<double> coarsen_faces(const std::vector<double>& fine_faces);

/// The parent of fine cell `fine` in the coarse axis of coarsen_faces.
[[nodiscard]] constexpr std::size_t parent_cell(std::size_t fine) { return fine / 2; }

/// A fine cell's value as weight[0] * coarse[coarse_cell[0]] + weight[1] * coarse[coarse_cell[1]].
struct LinearWeights {
  std::array<std::size_t, 2> coarse_cell{};
  std::array<double, 2> weight{};
};

/// Per fine cell, the linear interpolation weights from the coarse centres (weights sum to 1; where only one coarse
/// cell is used, both entries name it with weights 1 and 0).
[[nodiscard]] std::vector<LinearWeights> prolongation_weights(const std::vector<double>& fine_faces,
                                                              const std::vector<double>& coarse_faces, bool periodic);

}  // namespace clumpflow::flow
