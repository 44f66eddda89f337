// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Geometric multigrid for the cell-centred pressure Poisson equation (pressure_poisson.hpp): a hierarchy
/// of ever coarser cell grids (every axis with at least 4 cells coarsened by two, cell_coarsening.hpp, until at most
/// `coarsest_cells` remain or no axis can be), the linear interpolation P between them, and PETSc's PCMG set on
/// them: restriction P^T, on each coarse level the same finite-volume operator rediscretised (7 points, so all
/// levels together hold about 1.15 times the fine matrix's entries, against 3.5 for GAMG's aggregates and 2.6 for
/// Galerkin P^T A P on the stretched sphere grids), W-cycles with Chebyshev-accelerated symmetric Gauss-Seidel
/// smoothing, a direct solve on the coarsest level. A coarse level has no DM: its cells are numbered per rank,
/// x fastest, as the fine cell DM numbers its own, and a coarse cell belongs to the rank that owns its first child.
#include <petscksp.h>

#include <array>
#include <vector>

#include "clumpflow/flow/pressure_boundaries.hpp"
#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::flow {

/// The cells of one level and how they are split among the ranks (a tensor product of per-axis ranges).
struct CellLevel {
  std::array<std::vector<double>, 3> faces;           ///< face coordinates per axis
  std::array<std::vector<PetscInt>, 3> range_starts;  ///< per axis, the first cell of each rank column, then the count
  std::vector<int> rank_at;                           ///< rank of rank-grid position (cx, cy, cz), x fastest
  std::vector<PetscInt> row_offset;                   ///< per rank, its first global row
  std::array<int, 3> my_position{};                   ///< this rank's position in the rank grid

  [[nodiscard]] PetscInt cells(int d) const { return static_cast<PetscInt>(faces[static_cast<std::size_t>(d)].size()) - 1; }
  [[nodiscard]] PetscInt total_cells() const { return cells(0) * cells(1) * cells(2); }
  [[nodiscard]] PetscInt owned_begin(int d) const;
  [[nodiscard]] PetscInt owned_end(int d) const;
  [[nodiscard]] PetscInt owned_cells() const;
  /// Global row of cell (i, j, k).
  [[nodiscard]] PetscInt global_row(const std::array<PetscInt, 3>& cell) const;
};

/// The layout's cell grid and its decomposition, read from every rank's owned box (throws std::logic_error if the
/// cell DM did not number its cells rank by rank, x fastest).
[[nodiscard]] CellLevel fine_cell_level(const StaggeredLayout& layout);

class LevelFaceField;
class FaceCoefficientLevels;

/// The finite-volume Poisson matrix sum_f A_f (p_c - p_nb) / delta_f of a level (pressure_poisson.hpp: the fine
/// matrix itself, and each coarse level's rediscretised operator), A_f / (half a cell) at a Dirichlet face; with a
/// face coefficient sum_f A_f ε_f (p_c - p_nb) / delta_f (face_coefficient_levels.hpp), none meaning ε = 1.
[[nodiscard]] Mat assemble_cell_poisson(MPI_Comm comm, const CellLevel& level, const std::array<bool, 3>& periodic,
                                        const PressureBoundaries& boundaries, const LevelFaceField* coefficient = nullptr);

/// Sets the values of a matrix of assemble_cell_poisson anew for another face coefficient (same sparsity).
void reassemble_cell_poisson(Mat matrix, const CellLevel& level, const std::array<bool, 3>& periodic, const PressureBoundaries& boundaries,
                             const LevelFaceField& coefficient);

class CellMultigrid {
 public:
  CellMultigrid(const StaggeredLayout& layout, const PressureBoundaries& boundaries, PetscInt coarsest_cells = 200);
  ~CellMultigrid();
  CellMultigrid(const CellMultigrid&) = delete;
  CellMultigrid& operator=(const CellMultigrid&) = delete;

  /// Number of levels, the fine grid included.
  [[nodiscard]] std::size_t levels() const { return levels_.size(); }
  /// Level 0 is the fine grid of the layout.
  [[nodiscard]] const CellLevel& level(std::size_t index) const { return levels_[index]; }
  /// The interpolation from level index + 1 to level index (rows: level index).
  [[nodiscard]] Mat interpolation(std::size_t index) const { return interpolations_[index]; }
  /// The rediscretised operator of coarse level index >= 1.
  [[nodiscard]] Mat coarse_operator(std::size_t index) const { return operators_[index - 1]; }

  /// Makes `pc` a PCMG on this hierarchy (every choice then overridable by the solver's -<prefix>pc_mg_* and
  /// -<prefix>mg_levels_* options); the coarsest level is solved directly, by an SVD pseudo-inverse when
  /// the operator is `singular` (all Neumann: the constant null space), by LU otherwise.
  void configure(PC pc, bool singular) const;

  /// Re-assembles every coarse operator with the coefficient restricted to its level (`coefficients` built on these
  /// levels), keeping the matrices PCMG holds; PCMG sets its smoothers and coarse solve up anew at the next solve.
  void set_face_coefficient(const FaceCoefficientLevels& coefficients);

 private:
  std::array<bool, 3> periodic_{};
  PressureBoundaries boundaries_;
  std::vector<CellLevel> levels_;
  std::vector<Mat> interpolations_;
  std::vector<Mat> operators_;  ///< the rediscretised operator of levels 1, 2, ... (the fine one is the caller's)
};

}  // namespace clumpflow::flow
