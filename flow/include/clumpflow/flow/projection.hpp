// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The exact discrete projection of the fractional-step method (Chorin 1968; on the MAC grid
/// Perot 1993): solve D G phi = D u, then u <- u - G phi, so D u = 0 to the Poisson solver's
/// tolerance. Normal velocities on the domain boundary are left as given (the caller makes their net
/// flux vanish, or the Poisson problem is incompatible), hence Neumann pressure there; where p = 0 on a face
/// (a pressure outlet) the projection corrects the normal velocity too and takes the flux imbalance.
#include <petscdmstag.h>

#include "clumpflow/flow/mac_operators.hpp"
#include "clumpflow/flow/pressure_poisson.hpp"

namespace clumpflow::flow {

class Projection {
 public:
  /// prefix: the Poisson solver's PETSc options prefix (pressure_poisson.hpp); boundaries: p = 0 at pressure outlets.
  explicit Projection(const StaggeredLayout& layout, double relative_tolerance = 1e-8, const std::string& prefix = kDefaultPressurePrefix,
                      const PressureBoundaries& boundaries = {});
  ~Projection();
  Projection(const Projection&) = delete;
  Projection& operator=(const Projection&) = delete;

  /// Makes `faces` discretely divergence-free; `phi` receives the potential (for the pressure update).
  PoissonSolveStats project(Vec faces, Vec phi);

  [[nodiscard]] const MacOperators& operators() const { return operators_; }
  [[nodiscard]] PressurePoisson& poisson() { return poisson_; }

 private:
  const StaggeredLayout& layout_;
  MacOperators operators_;
  PressurePoisson poisson_;
  Vec divergence_ = nullptr;
  Vec gradient_ = nullptr;
};

}  // namespace clumpflow::flow
