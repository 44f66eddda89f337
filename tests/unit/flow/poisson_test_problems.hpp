// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Manufactured solutions for the pressure Poisson tests: exact p and f = div grad p on [0, 1]^3.

#include <array>
#include <cmath>
#include <numbers>

#include "clumpflow/flow/pressure_poisson.hpp"
#include "clumpflow/flow/stag_arrays.hpp"
#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::test {

/// p = cos(pi x) cos(pi y) cos(pi z): zero normal derivative on every face (all-Neumann problem).
inline double cosine_solution(double x, double y, double z) {
  const double pi = std::numbers::pi;
  return std::cos(pi * x) * std::cos(pi * y) * std::cos(pi * z);
}
/// p = sin(pi x) sin(pi y) sin(pi z): zero on every face (all-Dirichlet problem).
inline double sine_solution(double x, double y, double z) {
  const double pi = std::numbers::pi;
  return std::sin(pi * x) * std::sin(pi * y) * std::sin(pi * z);
}

/// p = 0 on all six faces.
inline flow::PressureBoundaries all_dirichlet() {
  flow::PressureBoundaries bc;
  for (auto& axis : bc.face) axis = {flow::PressureBoundary::dirichlet_zero, flow::PressureBoundary::dirichlet_zero};
  return bc;
}

/// The observed order of convergence between two grids, h halved: log2(e_coarse / e_fine).
inline double order(double coarse_error, double fine_error) { return std::log2(coarse_error / fine_error); }

inline flow::StretchedAxis unit_axis(double spacing, double box_begin = 0.0, double box_end = 1.0, double ratio = 1.0) {
  return flow::make_stretched_axis({0.0, 1.0, box_begin, box_end, spacing, ratio}, "test");
}

struct PoissonError {
  double max_error = 0.0;
  PetscInt iterations = 0;
};

/// Solves with f = -3 pi^2 p (both solutions are eigenfunctions of the Laplacian) and returns the max-norm
/// error at the cell centres (after removing the mean difference for the all-Neumann case).
template <class Solution>
PoissonError solve_manufactured(MPI_Comm comm, const std::array<flow::StretchedAxis, 3>& axes, const flow::PressureBoundaries& bc,
                                Solution&& exact) {
  const flow::StaggeredLayout layout(comm, axes);
  flow::PressurePoisson poisson(layout, bc);
  Vec f = nullptr, p = nullptr, e = nullptr;
  DMCreateGlobalVector(layout.cell_dm(), &f);
  DMCreateGlobalVector(layout.cell_dm(), &p);
  DMCreateGlobalVector(layout.cell_dm(), &e);
  const auto& owned = layout.owned();
  const PetscInt slot = layout.cell_slot();
  const double pi2 = std::numbers::pi * std::numbers::pi;
  auto exact_at = [&](PetscInt i, PetscInt j, PetscInt k) {
    return exact(axes[0].centre(std::size_t(i)), axes[1].centre(std::size_t(j)), axes[2].centre(std::size_t(k)));
  };
  auto for_each_cell = [&](auto&& body) {
    for (PetscInt k = owned.begin[2]; k < owned.begin[2] + owned.count[2]; ++k)
      for (PetscInt j = owned.begin[1]; j < owned.begin[1] + owned.count[1]; ++j)
        for (PetscInt i = owned.begin[0]; i < owned.begin[0] + owned.count[0]; ++i) body(i, j, k);
  };
  {
    const flow::StagArrayWrite fa(layout.cell_dm(), f);
    for_each_cell([&](PetscInt i, PetscInt j, PetscInt k) { fa.get()[k][j][i][slot] = -3.0 * pi2 * exact_at(i, j, k); });
  }
  const auto stats = poisson.solve(f, p);
  {
    const flow::StagArrayRead pa(layout.cell_dm(), p);
    const flow::StagArrayWrite ea(layout.cell_dm(), e);
    for_each_cell([&](PetscInt i, PetscInt j, PetscInt k) { ea.get()[k][j][i][slot] = pa.get()[k][j][i][slot] - exact_at(i, j, k); });
  }
  if (bc.all_neumann()) {
    PetscScalar sum = 0.0;
    PetscInt size = 0;
    VecSum(e, &sum);
    VecGetSize(e, &size);
    VecShift(e, -sum / static_cast<double>(size));
  }
  PoissonError result;
  VecNorm(e, NORM_INFINITY, &result.max_error);
  result.iterations = stats.iterations;
  VecDestroy(&e);
  VecDestroy(&f);
  VecDestroy(&p);
  return result;
}

}  // namespace clumpflow::test
