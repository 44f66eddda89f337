#pragma once
/// @brief The pressure Poisson equation of the projection step, on the cell centres of the
/// staggered (MAC) grid: div(grad p) = f, in the finite-volume form
///   sum over the six faces of A_f (p_nb - p_c) / delta_f = V_c f_c
/// (A_f face area, delta_f centre-to-centre distance, or half a cell at a Dirichlet face), which
/// is the product D G of the MAC divergence and gradient and is symmetric after the sign change.
/// Solved by a PETSc KSP with prefix "ibm_pressure_": CG preconditioned by GAMG by default, relative
/// tolerance 1e-8; every choice overridable (-ibm_pressure_ksp_type, -ibm_pressure_pc_type hypre, ...).
/// All-Neumann problems carry the constant null space (the mean of f is removed).
#include <petscdmda.h>
#include <petscksp.h>

#include <array>
#include <vector>

#include "clumpflow/ibm/stretched_grid.hpp"

namespace clumpflow::ibm {

enum class PressureBoundary { neumann, dirichlet_zero };

struct PressureBoundaries {
  /// Per axis, the low and high face: [axis][0 = low, 1 = high].
  std::array<std::array<PressureBoundary, 2>, 3> face{{{PressureBoundary::neumann, PressureBoundary::neumann},
                                                       {PressureBoundary::neumann, PressureBoundary::neumann},
                                                       {PressureBoundary::neumann, PressureBoundary::neumann}}};
  [[nodiscard]] bool all_neumann() const;
};

struct PoissonSolveStats {
  PetscInt iterations = 0;
  PetscReal residual_norm = 0.0;
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
};

class PressurePoisson {
 public:
  PressurePoisson(MPI_Comm comm, const std::array<StretchedAxis, 3>& axes, const PressureBoundaries& boundaries);
  ~PressurePoisson();
  PressurePoisson(const PressurePoisson&) = delete;
  PressurePoisson& operator=(const PressurePoisson&) = delete;

  /// Cell-centred layout (DMDA, star stencil, one ghost layer).
  [[nodiscard]] DM dm() const { return dm_; }

  /// Solves div(grad p) = f for p; `rhs` holds f at the cell centres (it is not modified).
  PoissonSolveStats solve(Vec rhs, Vec solution);

 private:
  void assemble();

  std::array<StretchedAxis, 3> axes_;
  PressureBoundaries boundaries_;
  DM dm_ = nullptr;
  Mat matrix_ = nullptr;
  KSP ksp_ = nullptr;
  Vec scaled_rhs_ = nullptr;
};

}  // namespace clumpflow::ibm
