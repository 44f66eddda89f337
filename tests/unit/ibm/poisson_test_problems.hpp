#pragma once
// Manufactured solutions for the pressure Poisson tests: exact p and f = div grad p on [0, 1]^3.
#include <petscdmda.h>

#include <array>
#include <cmath>
#include <numbers>

#include "clumpflow/ibm/pressure_poisson.hpp"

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

inline ibm::StretchedAxis unit_axis(double spacing, double box_begin = 0.0, double box_end = 1.0, double ratio = 1.0) {
  return ibm::make_stretched_axis({0.0, 1.0, box_begin, box_end, spacing, ratio}, "test");
}

struct PoissonError {
  double max_error = 0.0;
  PetscInt iterations = 0;
};

/// Solves with f = -3 pi^2 p (both solutions are eigenfunctions of the Laplacian) and returns the max-norm
/// error at the cell centres (after removing the mean difference for the all-Neumann case).
template <class Solution>
PoissonError solve_manufactured(MPI_Comm comm, const std::array<ibm::StretchedAxis, 3>& axes, const ibm::PressureBoundaries& bc,
                                Solution&& exact) {
  ibm::PressurePoisson poisson(comm, axes, bc);
  Vec f = nullptr, p = nullptr;
  DMCreateGlobalVector(poisson.dm(), &f);
  DMCreateGlobalVector(poisson.dm(), &p);
  PetscInt x0, y0, z0, nx, ny, nz;
  DMDAGetCorners(poisson.dm(), &x0, &y0, &z0, &nx, &ny, &nz);
  const double pi2 = std::numbers::pi * std::numbers::pi;
  PetscScalar*** fa = nullptr;
  DMDAVecGetArray(poisson.dm(), f, &fa);
  for (PetscInt k = z0; k < z0 + nz; ++k)
    for (PetscInt j = y0; j < y0 + ny; ++j)
      for (PetscInt i = x0; i < x0 + nx; ++i)
        fa[k][j][i] = -3.0 * pi2 *
                      exact(axes[0].centre(std::size_t(i)), axes[1].centre(std::size_t(j)), axes[2].centre(std::size_t(k)));
  DMDAVecRestoreArray(poisson.dm(), f, &fa);
  const auto stats = poisson.solve(f, p);
  // error field e = p - exact; remove its mean when p is defined up to a constant
  Vec e = nullptr;
  VecDuplicate(p, &e);
  PetscScalar*** ea = nullptr;
  const PetscScalar*** pa = nullptr;
  DMDAVecGetArray(poisson.dm(), e, &ea);
  DMDAVecGetArrayRead(poisson.dm(), p, &pa);
  for (PetscInt k = z0; k < z0 + nz; ++k)
    for (PetscInt j = y0; j < y0 + ny; ++j)
      for (PetscInt i = x0; i < x0 + nx; ++i)
        ea[k][j][i] = pa[k][j][i] - exact(axes[0].centre(std::size_t(i)), axes[1].centre(std::size_t(j)), axes[2].centre(std::size_t(k)));
  DMDAVecRestoreArrayRead(poisson.dm(), p, &pa);
  DMDAVecRestoreArray(poisson.dm(), e, &ea);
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
