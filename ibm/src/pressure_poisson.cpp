#include "clumpflow/ibm/pressure_poisson.hpp"

#include "clumpflow/ibm/petsc_check.hpp"

namespace clumpflow::ibm {

bool PressureBoundaries::all_neumann() const {
  for (const auto& axis : face)
    for (const auto side : axis)
      if (side != PressureBoundary::neumann) return false;
  return true;
}

PressurePoisson::PressurePoisson(MPI_Comm comm, const std::array<StretchedAxis, 3>& axes, const PressureBoundaries& boundaries)
    : axes_(axes), boundaries_(boundaries) {
  const auto n = [&](int d) { return static_cast<PetscInt>(axes_[d].cell_count()); };
  CLUMPFLOW_PETSC(DMDACreate3d(comm, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DMDA_STENCIL_STAR, n(0), n(1), n(2),
                               PETSC_DECIDE, PETSC_DECIDE, PETSC_DECIDE, 1, 1, nullptr, nullptr, nullptr, &dm_));
  CLUMPFLOW_PETSC(DMSetUp(dm_));
  CLUMPFLOW_PETSC(DMCreateMatrix(dm_, &matrix_));
  assemble();
  CLUMPFLOW_PETSC(KSPCreate(comm, &ksp_));
  CLUMPFLOW_PETSC(KSPSetOptionsPrefix(ksp_, "ibm_pressure_"));
  CLUMPFLOW_PETSC(KSPSetOperators(ksp_, matrix_, matrix_));
  CLUMPFLOW_PETSC(KSPSetType(ksp_, KSPCG));
  PC pc = nullptr;
  CLUMPFLOW_PETSC(KSPGetPC(ksp_, &pc));
  CLUMPFLOW_PETSC(PCSetType(pc, PCGAMG));
  CLUMPFLOW_PETSC(KSPSetTolerances(ksp_, 1e-8, PETSC_DEFAULT, PETSC_DEFAULT, 1000));  // relative tolerance
  CLUMPFLOW_PETSC(KSPSetFromOptions(ksp_));
  CLUMPFLOW_PETSC(DMCreateGlobalVector(dm_, &scaled_rhs_));
}

PressurePoisson::~PressurePoisson() {
  KSPDestroy(&ksp_);
  MatDestroy(&matrix_);
  VecDestroy(&scaled_rhs_);
  DMDestroy(&dm_);
}

void PressurePoisson::assemble() {
  PetscInt x0, y0, z0, nx, ny, nz;
  CLUMPFLOW_PETSC(DMDAGetCorners(dm_, &x0, &y0, &z0, &nx, &ny, &nz));
  const std::array<PetscInt, 3> size = {static_cast<PetscInt>(axes_[0].cell_count()), static_cast<PetscInt>(axes_[1].cell_count()),
                                        static_cast<PetscInt>(axes_[2].cell_count())};
  for (PetscInt k = z0; k < z0 + nz; ++k)
    for (PetscInt j = y0; j < y0 + ny; ++j)
      for (PetscInt i = x0; i < x0 + nx; ++i) {
        const std::array<PetscInt, 3> cell = {i, j, k};
        MatStencil row{};
        row.i = i, row.j = j, row.k = k;
        MatStencil columns[7];
        PetscScalar values[7];
        int count = 1;
        double diagonal = 0.0;
        for (int d = 0; d < 3; ++d) {
          const auto& axis = axes_[d];
          const auto c = static_cast<std::size_t>(cell[d]);
          // area of the faces normal to axis d: product of the other two widths
          const double area = axes_[(d + 1) % 3].width(static_cast<std::size_t>(cell[(d + 1) % 3])) *
                              axes_[(d + 2) % 3].width(static_cast<std::size_t>(cell[(d + 2) % 3]));
          for (int side = 0; side < 2; ++side) {
            const bool at_boundary = side == 0 ? cell[d] == 0 : cell[d] == size[d] - 1;
            if (at_boundary) {
              // Neumann: no flux; Dirichlet p = 0 on the face, half a cell away
              if (boundaries_.face[d][side] == PressureBoundary::dirichlet_zero) diagonal += area / (0.5 * axis.width(c));
              continue;
            }
            const std::size_t neighbour = side == 0 ? c - 1 : c + 1;
            const double coefficient = area / std::abs(axis.centre(neighbour) - axis.centre(c));  // A_f / delta_f
            MatStencil column = row;
            (d == 0 ? column.i : d == 1 ? column.j : column.k) += side == 0 ? -1 : 1;
            columns[count] = column;
            values[count] = -coefficient;
            ++count;
            diagonal += coefficient;
          }
        }
        columns[0] = row;
        values[0] = diagonal;
        CLUMPFLOW_PETSC(MatSetValuesStencil(matrix_, 1, &row, count, columns, values, INSERT_VALUES));
      }
  CLUMPFLOW_PETSC(MatAssemblyBegin(matrix_, MAT_FINAL_ASSEMBLY));
  CLUMPFLOW_PETSC(MatAssemblyEnd(matrix_, MAT_FINAL_ASSEMBLY));
  if (boundaries_.all_neumann()) {
    MatNullSpace constants = nullptr;
    CLUMPFLOW_PETSC(MatNullSpaceCreate(PetscObjectComm(reinterpret_cast<PetscObject>(dm_)), PETSC_TRUE, 0, nullptr, &constants));
    CLUMPFLOW_PETSC(MatSetNullSpace(matrix_, constants));
    CLUMPFLOW_PETSC(MatNullSpaceDestroy(&constants));
  }
}

PoissonSolveStats PressurePoisson::solve(Vec rhs, Vec solution) {
  // b = -V f, so that the SPD matrix M = -(V div grad) gives M p = b
  PetscInt x0, y0, z0, nx, ny, nz;
  CLUMPFLOW_PETSC(DMDAGetCorners(dm_, &x0, &y0, &z0, &nx, &ny, &nz));
  const PetscScalar*** f = nullptr;
  PetscScalar*** b = nullptr;
  CLUMPFLOW_PETSC(DMDAVecGetArrayRead(dm_, rhs, &f));
  CLUMPFLOW_PETSC(DMDAVecGetArray(dm_, scaled_rhs_, &b));
  for (PetscInt k = z0; k < z0 + nz; ++k)
    for (PetscInt j = y0; j < y0 + ny; ++j)
      for (PetscInt i = x0; i < x0 + nx; ++i) {
        const double volume = axes_[0].width(static_cast<std::size_t>(i)) * axes_[1].width(static_cast<std::size_t>(j)) *
                              axes_[2].width(static_cast<std::size_t>(k));
        b[k][j][i] = -volume * f[k][j][i];
      }
  CLUMPFLOW_PETSC(DMDAVecRestoreArray(dm_, scaled_rhs_, &b));
  CLUMPFLOW_PETSC(DMDAVecRestoreArrayRead(dm_, rhs, &f));
  if (boundaries_.all_neumann()) {
    MatNullSpace constants = nullptr;
    CLUMPFLOW_PETSC(MatGetNullSpace(matrix_, &constants));
    CLUMPFLOW_PETSC(MatNullSpaceRemove(constants, scaled_rhs_));  // compatibility: sum of b must vanish
  }
  CLUMPFLOW_PETSC(KSPSolve(ksp_, scaled_rhs_, solution));
  PoissonSolveStats stats;
  CLUMPFLOW_PETSC(KSPGetIterationNumber(ksp_, &stats.iterations));
  CLUMPFLOW_PETSC(KSPGetResidualNorm(ksp_, &stats.residual_norm));
  CLUMPFLOW_PETSC(KSPGetConvergedReason(ksp_, &stats.reason));
  return stats;
}

}  // namespace clumpflow::ibm
