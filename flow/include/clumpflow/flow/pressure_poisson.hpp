// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The pressure Poisson equation of the projection step, on the cell centres of the
/// staggered (MAC) grid: div(grad p) = f, in the finite-volume form
///   sum over the six faces of A_f (p_nb - p_c) / delta_f = V_c f_c
/// (A_f face area, delta_f centre-to-centre distance, or half a cell at a Dirichlet face), which
/// is the product D G of the MAC divergence and gradient and is symmetric after the sign change.
/// Solved by a PETSc KSP with an options prefix P: CG preconditioned by geometric multigrid on the cell hierarchy
/// (cell_multigrid.hpp; GAMG with -Pmultigrid algebraic), relative tolerance 1e-8 (the time stepper uses 1e-6,
/// docs/flow.md sec. solver choices) on the unpreconditioned residual; every choice overridable (-Pksp_type,
/// -Ppc_type hypre, -Pmg_levels_pc_type jacobi, ...).
/// All-Neumann problems carry the constant null space (the constant part of the right-hand side b = -V f is removed).
/// Variable coefficient (set_face_coefficient): div(ε grad p) = f, sum_f A_f ε_f (p_nb - p_c) / delta_f = V_c f_c with
/// ε given on the faces (the fluid fraction of volume-averaged flow), the multigrid's coarse operators rediscretised
/// with ε restricted to their faces (face_coefficient_levels.hpp). Without it the operator is the one above, unchanged.
#include <petscksp.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "clumpflow/flow/cell_multigrid.hpp"
#include "clumpflow/flow/face_coefficient_levels.hpp"
#include "clumpflow/flow/pressure_boundaries.hpp"
#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::flow {

/// The preconditioner: PCMG on the cell grid hierarchy (cell_multigrid.hpp) or GAMG (aggregation threshold 0.02).
enum class PressureMultigrid { geometric, algebraic };

/// The choice of the option -<prefix>multigrid geometric|algebraic (geometric when it is not given); another
/// value throws InputError naming the option, the value and the two it takes.
[[nodiscard]] PressureMultigrid multigrid_choice(const std::string& prefix);

/// The options prefix of a Poisson solver that is not given one.
inline const std::string kDefaultPressurePrefix = "flow_pressure_";

struct PoissonSolveStats {
  PetscInt iterations = 0;
  PetscReal residual_norm = 0.0;
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
};

class PressurePoisson {
 public:
  /// relative_tolerance: on the unpreconditioned residual relative to |b| (a -<prefix>ksp_rtol option overrides it).
  PressurePoisson(const StaggeredLayout& layout, const PressureBoundaries& boundaries, double relative_tolerance = 1e-8,
                  const std::string& prefix = kDefaultPressurePrefix);
  ~PressurePoisson();
  PressurePoisson(const PressurePoisson&) = delete;
  PressurePoisson& operator=(const PressurePoisson&) = delete;

  /// The cell DM of the layout (vectors for f and p come from it).
  [[nodiscard]] DM dm() const { return layout_.cell_dm(); }

  /// The assembled matrix M = -(V div grad) (symmetric positive semi-definite).
  [[nodiscard]] Mat matrix() const { return matrix_; }

  /// Solves div(grad p) = f for p (div(ε grad p) = f with a face coefficient); `rhs` holds f at the cell centres
  /// (it is not modified).
  PoissonSolveStats solve(Vec rhs, Vec solution);

  /// Start each solve from the values already in `solution` (the previous step's potential) instead of zero.
  void use_solution_as_initial_guess(bool enabled);

  /// Makes the operator div(ε grad): sum_f A_f ε_f (p_c - p_nb) / delta_f, A_f ε_f / (half a cell) at a Dirichlet
  /// face. `face_coefficient`: a global vector of layout.face_dm() holding ε_f in each face's normal-velocity slot (a
  /// face field like the velocity); it is read, not kept. Collective. Re-assembles the values of the fine matrix and,
  /// with the geometric multigrid, of every coarse operator (ε restricted as area-weighted means of the fine faces,
  /// face_coefficient_levels.hpp), keeping the KSP, PCMG, matrices and sparsity: the preconditioner is set up anew
  /// (smoothers, Chebyshev bounds, coarse solve; GAMG in full) at the next solve. Meant for every time step (64^3, one
  /// rank: 0.05 s, and 0.06 s more in the next solve's set-up, docs/flow.md); the first call also builds the
  /// restriction. Throws std::invalid_argument on every rank, leaving the
  /// operator as it was, if ε is not finite and > 0 on an interior face or a Dirichlet boundary face (values on
  /// Neumann boundary faces are not read).
  void set_face_coefficient(Vec face_coefficient);

 private:
  void assemble();

  const StaggeredLayout& layout_;
  PressureBoundaries boundaries_;
  CellLevel fine_level_;  ///< the fine cells in the cell DM's numbering
  Mat matrix_ = nullptr;
  KSP ksp_ = nullptr;
  Vec scaled_rhs_ = nullptr;
  std::unique_ptr<CellMultigrid> hierarchy_;  ///< the levels of the geometric multigrid, when it is chosen
  std::unique_ptr<FaceCoefficientLevels> coefficients_;  ///< ε on every level, from the first set_face_coefficient
};

}  // namespace clumpflow::flow
