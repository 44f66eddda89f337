// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Checks of the pressure multigrid hierarchy shared by the one-rank unit tests and the two-rank mpi tests.
#include <petscmat.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "clumpflow/flow/cell_multigrid.hpp"
#include "clumpflow/flow/stag_arrays.hpp"
#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::test {

/// Owned fine cells whose entry of the cell DM's global vector is not at the hierarchy's row for that cell.
inline PetscInt numbering_mismatches(const flow::StaggeredLayout& layout, const flow::CellMultigrid& hierarchy) {
  const flow::CellLevel& fine = hierarchy.level(0);
  const auto code = [](PetscInt i, PetscInt j, PetscInt k) { return static_cast<double>(i + 1000 * j + 1000000 * k); };
  Vec v = nullptr;
  DMCreateGlobalVector(layout.cell_dm(), &v);
  const auto& owned = layout.owned();
  const PetscInt slot = layout.cell_slot();
  {
    const flow::StagArrayWrite a(layout.cell_dm(), v);
    for (PetscInt k = owned.begin[2]; k < owned.begin[2] + owned.count[2]; ++k)
      for (PetscInt j = owned.begin[1]; j < owned.begin[1] + owned.count[1]; ++j)
        for (PetscInt i = owned.begin[0]; i < owned.begin[0] + owned.count[0]; ++i) a.get()[k][j][i][slot] = code(i, j, k);
  }
  PetscInt first = 0, last = 0, wrong = 0;
  VecGetOwnershipRange(v, &first, &last);
  const PetscScalar* raw = nullptr;
  VecGetArrayRead(v, &raw);
  for (PetscInt k = owned.begin[2]; k < owned.begin[2] + owned.count[2]; ++k)
    for (PetscInt j = owned.begin[1]; j < owned.begin[1] + owned.count[1]; ++j)
      for (PetscInt i = owned.begin[0]; i < owned.begin[0] + owned.count[0]; ++i) {
        const PetscInt row = fine.global_row({i, j, k});
        if (row < first || row >= last || raw[row - first] != code(i, j, k)) ++wrong;
      }
  VecRestoreArrayRead(v, &raw);
  VecDestroy(&v);
  PetscInt total = 0;
  MPI_Allreduce(&wrong, &total, 1, MPIU_INT, MPI_SUM, PetscObjectComm(reinterpret_cast<PetscObject>(layout.cell_dm())));
  return total;
}

/// Largest error of P applied to the linear field 1 + 2x - 3y + 4z given at the centres of level `index` + 1, over the
/// cells of level `index` whose centres lie between the outermost coarse centres on every axis (where linear
/// interpolation must be exact); also returns, through `interior`, how many cells were compared on all ranks.
inline double linear_interpolation_error(MPI_Comm comm, const flow::CellMultigrid& hierarchy, std::size_t index, PetscInt& interior) {
  const flow::CellLevel& fine = hierarchy.level(index);
  const flow::CellLevel& coarse = hierarchy.level(index + 1);
  const auto centre = [](const flow::CellLevel& level, std::size_t d, PetscInt c) {
    return 0.5 * (level.faces[d][static_cast<std::size_t>(c)] + level.faces[d][static_cast<std::size_t>(c) + 1]);
  };
  const auto field = [](double x, double y, double z) { return 1.0 + 2.0 * x - 3.0 * y + 4.0 * z; };
  Vec vc = nullptr, vf = nullptr;
  MatCreateVecs(hierarchy.interpolation(index), &vc, &vf);
  for (PetscInt k = coarse.owned_begin(2); k < coarse.owned_end(2); ++k)
    for (PetscInt j = coarse.owned_begin(1); j < coarse.owned_end(1); ++j)
      for (PetscInt i = coarse.owned_begin(0); i < coarse.owned_end(0); ++i)
        VecSetValue(vc, coarse.global_row({i, j, k}), field(centre(coarse, 0, i), centre(coarse, 1, j), centre(coarse, 2, k)), INSERT_VALUES);
  VecAssemblyBegin(vc);
  VecAssemblyEnd(vc);
  MatMult(hierarchy.interpolation(index), vc, vf);
  PetscInt first = 0, last = 0, compared = 0;
  VecGetOwnershipRange(vf, &first, &last);
  const PetscScalar* raw = nullptr;
  VecGetArrayRead(vf, &raw);
  double worst = 0.0;
  for (PetscInt k = fine.owned_begin(2); k < fine.owned_end(2); ++k)
    for (PetscInt j = fine.owned_begin(1); j < fine.owned_end(1); ++j)
      for (PetscInt i = fine.owned_begin(0); i < fine.owned_end(0); ++i) {
        const std::array<PetscInt, 3> cell = {i, j, k};
        bool inside = true;
        for (std::size_t d = 0; d < 3; ++d) {
          const double x = centre(fine, d, cell[d]);
          inside = inside && x >= centre(coarse, d, 0) && x <= centre(coarse, d, coarse.cells(static_cast<int>(d)) - 1);
        }
        if (!inside) continue;
        ++compared;
        const double exact = field(centre(fine, 0, i), centre(fine, 1, j), centre(fine, 2, k));
        worst = std::max(worst, std::abs(raw[fine.global_row(cell) - first] - exact));
      }
  VecRestoreArrayRead(vf, &raw);
  VecDestroy(&vc);
  VecDestroy(&vf);
  double global_worst = 0.0;
  MPI_Allreduce(&worst, &global_worst, 1, MPI_DOUBLE, MPI_MAX, comm);
  MPI_Allreduce(&compared, &interior, 1, MPIU_INT, MPI_SUM, comm);
  return global_worst;
}

}  // namespace clumpflow::test
