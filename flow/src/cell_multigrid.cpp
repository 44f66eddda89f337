// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/flow/cell_multigrid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "clumpflow/flow/cell_coarsening.hpp"
#include "clumpflow/flow/face_coefficient_levels.hpp"
#include "clumpflow/core/petsc_check.hpp"

namespace clumpflow::flow {

PetscInt CellLevel::owned_begin(int d) const {
  const auto a = static_cast<std::size_t>(d);
  return range_starts[a][static_cast<std::size_t>(my_position[a])];
}

PetscInt CellLevel::owned_end(int d) const {
  const auto a = static_cast<std::size_t>(d);
  return range_starts[a][static_cast<std::size_t>(my_position[a]) + 1];
}

PetscInt CellLevel::owned_cells() const {
  PetscInt count = 1;
  for (int d = 0; d < 3; ++d) count *= owned_end(d) - owned_begin(d);
  return count;
}

PetscInt CellLevel::global_row(const std::array<PetscInt, 3>& cell) const {
  std::array<std::size_t, 3> position{};
  std::array<PetscInt, 3> begin{}, size{};
  for (std::size_t a = 0; a < 3; ++a) {
    const auto& starts = range_starts[a];
    // the last rank column starting at or before the cell (a column of no cells shares its start with the next)
    position[a] = static_cast<std::size_t>(std::upper_bound(starts.begin(), starts.end() - 1, cell[a]) - starts.begin()) - 1;
    begin[a] = starts[position[a]];
    size[a] = starts[position[a] + 1] - begin[a];
  }
  const std::size_t columns_x = range_starts[0].size() - 1, columns_y = range_starts[1].size() - 1;
  const int rank = rank_at[position[0] + columns_x * (position[1] + columns_y * position[2])];
  return row_offset[static_cast<std::size_t>(rank)] + (cell[0] - begin[0]) + size[0] * ((cell[1] - begin[1]) + size[1] * (cell[2] - begin[2]));
}

namespace {

MPI_Comm comm_of(DM dm) { return PetscObjectComm(reinterpret_cast<PetscObject>(dm)); }

/// Per rank, in rank order, the first row: the prefix sums of the ranks' cell counts.
void number_rows(CellLevel& level) {
  const std::size_t columns_x = level.range_starts[0].size() - 1, columns_y = level.range_starts[1].size() - 1;
  level.row_offset.assign(level.rank_at.size(), 0);
  std::vector<PetscInt> owned(level.rank_at.size(), 0);
  for (std::size_t position = 0; position < level.rank_at.size(); ++position) {
    const std::array<std::size_t, 3> p = {position % columns_x, (position / columns_x) % columns_y, position / (columns_x * columns_y)};
    PetscInt count = 1;
    for (std::size_t a = 0; a < 3; ++a) count *= level.range_starts[a][p[a] + 1] - level.range_starts[a][p[a]];
    owned[static_cast<std::size_t>(level.rank_at[position])] = count;
  }
  for (std::size_t rank = 1; rank < owned.size(); ++rank) level.row_offset[rank] = level.row_offset[rank - 1] + owned[rank - 1];
}

bool coarsens(const CellLevel& level, int d) { return level.cells(d) >= 4; }

CellLevel coarser_level(const CellLevel& fine) {
  CellLevel coarse = fine;
  for (std::size_t a = 0; a < 3; ++a) {
    if (!coarsens(fine, static_cast<int>(a))) continue;
    coarse.faces[a] = coarsen_faces(fine.faces[a]);
    for (auto& start : coarse.range_starts[a]) start = (start + 1) / 2;  // the coarse cells whose first child the rank owns
  }
  number_rows(coarse);
  return coarse;
}

/// Weights of fine cell index along one axis: linear between coarse centres, or the identity on an axis not coarsened.
std::vector<LinearWeights> axis_weights(const CellLevel& fine, const CellLevel& coarse, int d, bool periodic) {
  const auto a = static_cast<std::size_t>(d);
  if (coarse.faces[a].size() != fine.faces[a].size()) return prolongation_weights(fine.faces[a], coarse.faces[a], periodic);
  std::vector<LinearWeights> identity(static_cast<std::size_t>(fine.cells(d)));
  for (std::size_t i = 0; i < identity.size(); ++i) identity[i] = LinearWeights{{i, i}, {1.0, 0.0}};
  return identity;
}

Mat interpolation_matrix(MPI_Comm comm, const CellLevel& fine, const CellLevel& coarse, const std::array<bool, 3>& periodic) {
  std::array<std::vector<LinearWeights>, 3> weights;
  for (int d = 0; d < 3; ++d) weights[static_cast<std::size_t>(d)] = axis_weights(fine, coarse, d, periodic[static_cast<std::size_t>(d)]);
  Mat p = nullptr;
  CLUMPFLOW_PETSC(MatCreateAIJ(comm, fine.owned_cells(), coarse.owned_cells(), fine.total_cells(), coarse.total_cells(), 8, nullptr, 8, nullptr, &p));
  for (PetscInt k = fine.owned_begin(2); k < fine.owned_end(2); ++k)
    for (PetscInt j = fine.owned_begin(1); j < fine.owned_end(1); ++j)
      for (PetscInt i = fine.owned_begin(0); i < fine.owned_end(0); ++i) {
        const LinearWeights& wx = weights[0][static_cast<std::size_t>(i)];
        const LinearWeights& wy = weights[1][static_cast<std::size_t>(j)];
        const LinearWeights& wz = weights[2][static_cast<std::size_t>(k)];
        PetscInt columns[8];
        PetscScalar values[8];
        PetscInt count = 0;
        for (std::size_t c = 0; c < 2; ++c)
          for (std::size_t b = 0; b < 2; ++b)
            for (std::size_t a = 0; a < 2; ++a) {
              const double value = wx.weight[a] * wy.weight[b] * wz.weight[c];
              if (value == 0.0) continue;
              const PetscInt column = coarse.global_row({static_cast<PetscInt>(wx.coarse_cell[a]), static_cast<PetscInt>(wy.coarse_cell[b]),
                                                         static_cast<PetscInt>(wz.coarse_cell[c])});
              PetscInt slot = 0;
              while (slot < count && columns[slot] != column) ++slot;
              if (slot == count) columns[count] = column, values[count++] = 0.0;
              values[slot] += value;
            }
        const PetscInt row = fine.global_row({i, j, k});
        CLUMPFLOW_PETSC(MatSetValues(p, 1, &row, count, columns, values, INSERT_VALUES));
      }
  CLUMPFLOW_PETSC(MatAssemblyBegin(p, MAT_FINAL_ASSEMBLY));
  CLUMPFLOW_PETSC(MatAssemblyEnd(p, MAT_FINAL_ASSEMBLY));
  return p;
}

}  // namespace

CellLevel fine_cell_level(const StaggeredLayout& layout) {
  const MPI_Comm comm = comm_of(layout.cell_dm());
  int size = 1, rank = 0;
  MPI_Comm_size(comm, &size);
  MPI_Comm_rank(comm, &rank);
  const OwnedRange& owned = layout.owned();
  std::array<PetscInt, 3> mine = owned.begin;
  std::vector<PetscInt> begins(static_cast<std::size_t>(3 * size));
  MPI_Allgather(mine.data(), 3, MPIU_INT, begins.data(), 3, MPIU_INT, comm);
  CellLevel level;
  std::array<std::vector<PetscInt>, 3> distinct;
  for (std::size_t a = 0; a < 3; ++a) {
    level.faces[a] = layout.axis(static_cast<int>(a)).faces;
    for (int r = 0; r < size; ++r) distinct[a].push_back(begins[static_cast<std::size_t>(3 * r) + a]);
    std::sort(distinct[a].begin(), distinct[a].end());
    distinct[a].erase(std::unique(distinct[a].begin(), distinct[a].end()), distinct[a].end());
    level.range_starts[a] = distinct[a];
    level.range_starts[a].push_back(layout.cells(static_cast<int>(a)));
  }
  level.rank_at.assign(distinct[0].size() * distinct[1].size() * distinct[2].size(), -1);
  if (level.rank_at.size() != static_cast<std::size_t>(size)) throw std::logic_error("cell multigrid: the cell DM's decomposition is not a rank grid");
  for (int r = 0; r < size; ++r) {
    std::array<std::size_t, 3> p{};
    for (std::size_t a = 0; a < 3; ++a)
      p[a] = static_cast<std::size_t>(std::lower_bound(distinct[a].begin(), distinct[a].end(), begins[static_cast<std::size_t>(3 * r) + a]) -
                                      distinct[a].begin());
    level.rank_at[p[0] + distinct[0].size() * (p[1] + distinct[1].size() * p[2])] = r;
    if (r == rank)
      for (std::size_t a = 0; a < 3; ++a) level.my_position[a] = static_cast<int>(p[a]);
  }
  number_rows(level);
  Vec probe = nullptr;
  PetscInt first = 0, last = 0;
  CLUMPFLOW_PETSC(DMGetGlobalVector(layout.cell_dm(), &probe));
  CLUMPFLOW_PETSC(VecGetOwnershipRange(probe, &first, &last));
  CLUMPFLOW_PETSC(DMRestoreGlobalVector(layout.cell_dm(), &probe));
  if (first != level.row_offset[static_cast<std::size_t>(rank)] || last - first != level.owned_cells())
    throw std::logic_error("cell multigrid: the cell DM does not number its cells rank by rank");
  return level;
}

namespace {

/// Adds the rows of this rank's cells of a level to `a` and assembles it.
void set_cell_poisson_values(Mat a, const CellLevel& level, const std::array<bool, 3>& periodic, const PressureBoundaries& boundaries,
                             const LevelFaceField* coefficient) {
  const auto width = [&](std::size_t d, PetscInt c) { return level.faces[d][static_cast<std::size_t>(c) + 1] - level.faces[d][static_cast<std::size_t>(c)]; };
  const auto centre = [&](std::size_t d, PetscInt c) { return 0.5 * (level.faces[d][static_cast<std::size_t>(c) + 1] + level.faces[d][static_cast<std::size_t>(c)]); };
  for (PetscInt k = level.owned_begin(2); k < level.owned_end(2); ++k)
    for (PetscInt j = level.owned_begin(1); j < level.owned_end(1); ++j)
      for (PetscInt i = level.owned_begin(0); i < level.owned_end(0); ++i) {
        const std::array<PetscInt, 3> cell = {i, j, k};
        PetscInt columns[7];
        PetscScalar values[7];
        PetscInt count = 1;
        double diagonal = 0.0;
        for (std::size_t d = 0; d < 3; ++d) {
          const PetscInt n = level.cells(static_cast<int>(d)), c = cell[d];
          const double area = width((d + 1) % 3, cell[(d + 1) % 3]) * width((d + 2) % 3, cell[(d + 2) % 3]);
          const double period = level.faces[d].back() - level.faces[d].front();
          for (int side = 0; side < 2; ++side) {
            const bool at_end = side == 0 ? c == 0 : c + 1 == n;
            std::array<PetscInt, 3> face = cell;
            face[d] += side;  // the low face has the cell's index, the high face the next
            const double epsilon = coefficient != nullptr ? coefficient->at(static_cast<int>(d), face) : 1.0;  // ε_f, 1 without a coefficient
            if (at_end && !periodic[d]) {
              if (boundaries.face[d][static_cast<std::size_t>(side)] == PressureBoundary::dirichlet_zero)
                diagonal += area * epsilon / (0.5 * width(d, c));  // A_f ε_f / (half a cell)
              continue;
            }
            std::array<PetscInt, 3> neighbour = cell;
            neighbour[d] = at_end ? (side == 0 ? n - 1 : 0) : c + (side == 0 ? -1 : 1);
            if (neighbour[d] == c) continue;  // one cell across a periodic axis couples to itself
            const double spacing = std::abs(centre(d, neighbour[d]) - centre(d, c));
            const double conductance = area * epsilon / (at_end ? period - spacing : spacing);  // A_f ε_f / delta_f, across the period at an end
            columns[count] = level.global_row(neighbour);
            values[count++] = -conductance;
            diagonal += conductance;
          }
        }
        columns[0] = level.global_row(cell);
        values[0] = diagonal;
        CLUMPFLOW_PETSC(MatSetValues(a, 1, &columns[0], count, columns, values, ADD_VALUES));
      }
  CLUMPFLOW_PETSC(MatAssemblyBegin(a, MAT_FINAL_ASSEMBLY));
  CLUMPFLOW_PETSC(MatAssemblyEnd(a, MAT_FINAL_ASSEMBLY));
}

}  // namespace

Mat assemble_cell_poisson(MPI_Comm comm, const CellLevel& level, const std::array<bool, 3>& periodic, const PressureBoundaries& boundaries,
                          const LevelFaceField* coefficient) {
  Mat a = nullptr;
  CLUMPFLOW_PETSC(MatCreateAIJ(comm, level.owned_cells(), level.owned_cells(), level.total_cells(), level.total_cells(), 7, nullptr, 6, nullptr, &a));
  set_cell_poisson_values(a, level, periodic, boundaries, coefficient);
  return a;
}

void reassemble_cell_poisson(Mat matrix, const CellLevel& level, const std::array<bool, 3>& periodic, const PressureBoundaries& boundaries,
                             const LevelFaceField& coefficient) {
  CLUMPFLOW_PETSC(MatSetOption(matrix, MAT_NEW_NONZERO_LOCATION_ERR, PETSC_TRUE));  // the sparsity stays
  CLUMPFLOW_PETSC(MatZeroEntries(matrix));
  set_cell_poisson_values(matrix, level, periodic, boundaries, &coefficient);
}

CellMultigrid::CellMultigrid(const StaggeredLayout& layout, const PressureBoundaries& boundaries, PetscInt coarsest_cells)
    : periodic_(layout.periodic_axes()), boundaries_(boundaries) {
  levels_.push_back(fine_cell_level(layout));
  const std::array<bool, 3>& periodic = layout.periodic_axes();
  while (levels_.back().total_cells() > coarsest_cells && (coarsens(levels_.back(), 0) || coarsens(levels_.back(), 1) || coarsens(levels_.back(), 2))) {
    CellLevel coarse = coarser_level(levels_.back());
    interpolations_.push_back(interpolation_matrix(comm_of(layout.cell_dm()), levels_.back(), coarse, periodic));
    operators_.push_back(assemble_cell_poisson(comm_of(layout.cell_dm()), coarse, periodic, boundaries));
    levels_.push_back(std::move(coarse));
  }
}

void CellMultigrid::set_face_coefficient(const FaceCoefficientLevels& coefficients) {
  if (coefficients.levels() != levels_.size()) throw std::logic_error("cell multigrid: the face coefficient is not on its levels");
  for (std::size_t l = 1; l < levels_.size(); ++l)
    reassemble_cell_poisson(operators_[l - 1], levels_[l], periodic_, boundaries_, coefficients.level(l));
}

CellMultigrid::~CellMultigrid() {
  for (Mat& p : interpolations_) MatDestroy(&p);
  for (Mat& a : operators_) MatDestroy(&a);
}

void CellMultigrid::configure(PC pc, bool singular) const {
  const auto count = static_cast<PetscInt>(levels_.size());
  CLUMPFLOW_PETSC(PCSetType(pc, PCMG));
  CLUMPFLOW_PETSC(PCMGSetLevels(pc, count, nullptr));
  // PCMG numbers its levels from the coarsest (0); its level m interpolates from m - 1
  for (PetscInt m = 1; m < count; ++m) CLUMPFLOW_PETSC(PCMGSetInterpolation(pc, m, interpolations_[static_cast<std::size_t>(count - 1 - m)]));
  CLUMPFLOW_PETSC(PCMGSetGalerkin(pc, PC_MG_GALERKIN_NONE));
  CLUMPFLOW_PETSC(PCMGSetCycleType(pc, PC_MG_CYCLE_W));
  for (PetscInt m = 0; m < count - 1; ++m) {
    KSP level = nullptr;
    CLUMPFLOW_PETSC(PCMGGetSmoother(pc, m, &level));
    Mat a = operators_[static_cast<std::size_t>(count - 2 - m)];
    CLUMPFLOW_PETSC(KSPSetOperators(level, a, a));
  }
  for (PetscInt m = 1; m < count; ++m) {
    KSP smoother = nullptr;
    PC smoother_pc = nullptr;
    CLUMPFLOW_PETSC(PCMGGetSmoother(pc, m, &smoother));
    CLUMPFLOW_PETSC(KSPSetType(smoother, KSPCHEBYSHEV));
    CLUMPFLOW_PETSC(KSPChebyshevEstEigSet(smoother, PETSC_DECIDE, PETSC_DECIDE, PETSC_DECIDE, PETSC_DECIDE));
    CLUMPFLOW_PETSC(KSPGetPC(smoother, &smoother_pc));
    CLUMPFLOW_PETSC(PCSetType(smoother_pc, PCSOR));  // symmetric Gauss-Seidel sweeps on each rank's cells
  }
  KSP coarse = nullptr;
  PC coarse_pc = nullptr;
  CLUMPFLOW_PETSC(PCMGGetCoarseSolve(pc, &coarse));
  CLUMPFLOW_PETSC(KSPSetType(coarse, KSPPREONLY));
  CLUMPFLOW_PETSC(KSPGetPC(coarse, &coarse_pc));
  CLUMPFLOW_PETSC(PCSetType(coarse_pc, singular ? PCSVD : PCREDUNDANT));
}

}  // namespace clumpflow::flow
