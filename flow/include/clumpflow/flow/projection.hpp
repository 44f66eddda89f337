// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The exact discrete projection of the fractional-step method (Chorin 1968; on the MAC grid
/// Perot 1993): solve D G phi = D u, then u <- u - G phi, so D u = 0 to the Poisson solver's
/// tolerance. Normal velocities on the domain boundary are left as given (the caller makes their net
/// flux vanish, or the Poisson problem is incompatible), hence Neumann pressure there; where p = 0 on a face
/// (a pressure outlet) the projection corrects the normal velocity too and takes the flux imbalance.
/// With a face fraction ε (volume-averaged flow, continuity d ε/dt + div(ε u) = 0; Anderson & Jackson 1967, model
/// A): solve D ε G phi = D(ε u) + s (s a cell source, e.g. (ε^(n+1) - ε^n)/dt), then u <- u - G phi, so that
/// D(ε u) = -s to the Poisson tolerance. In model B's form (the momentum has -∇p, not -ε∇p; Zhou et al. 2010 set I)
/// the correction is u <- u - G phi / ε, so the operator is the constant-coefficient D G: solve D G phi = D(ε u) + s.
/// With a correction scale w = 1/(1 + dt a) per face (set_correction_scale: a momentum source implicit in u, the
/// particles' drag; momentum_source.hpp) the correction is u <- u - w G phi (/ ε) and the operator D (ε) w G: the
/// velocity change the new pressure causes meets the implicit term, so a pressure gradient that balances a drag of
/// rate a is reached in one step, not relaxed at 1/(1 + dt a) per step (docs/unresolved.md, "Projection").
#include <petscdmstag.h>

#include "clumpflow/flow/mac_operators.hpp"
#include "clumpflow/flow/pressure_poisson.hpp"

namespace clumpflow::flow {

/// How a face fraction ε enters the projection (volume-averaged momentum, docs/unresolved.md).
enum class PressureForm {
  fraction_weighted,  ///< model A, -ε∇p in the momentum: D ε G phi = D(ε u*) + s, u = u* - G phi
  plain,              ///< model B, -∇p in the momentum:  D G phi = D(ε u*) + s,  u = u* - G phi / ε
};

class Projection {
 public:
  /// prefix: the Poisson solver's PETSc options prefix (pressure_poisson.hpp); boundaries: p = 0 at pressure outlets.
  explicit Projection(const StaggeredLayout& layout, double relative_tolerance = 1e-8, const std::string& prefix = kDefaultPressurePrefix,
                      const PressureBoundaries& boundaries = {});
  ~Projection();
  Projection(const Projection&) = delete;
  Projection& operator=(const Projection&) = delete;

  /// Makes `faces` discretely divergence-free (D(ε u) = -source with a face fraction; no source: nullptr);
  /// `phi` receives the potential (for the pressure update).
  PoissonSolveStats project(Vec faces, Vec phi, Vec cell_source = nullptr);

  /// Sets the face fraction ε (a face-DM vector, copied; the Poisson operator becomes D ε G,
  /// PressurePoisson::set_face_coefficient). ε weights the boundary fluxes too, so it must be finite and > 0 on
  /// every face, boundary faces included (std::invalid_argument otherwise). With PressureForm::plain the Poisson
  /// operator keeps its constant coefficient and the correction divides by ε; the form cannot change once set
  /// (std::invalid_argument). Collective.
  void set_face_fraction(Vec face_fraction, PressureForm form = PressureForm::fraction_weighted);

  /// Sets the correction scale w (a face-DM vector, copied; finite and in (0, 1] on every face) or, with nullptr,
  /// removes it (w = 1). Takes effect from the next project(), which then assembles D ε w G (or D w G). Collective.
  void set_correction_scale(Vec scale);

  [[nodiscard]] const MacOperators& operators() const { return operators_; }
  [[nodiscard]] PressurePoisson& poisson() { return poisson_; }

 private:
  const StaggeredLayout& layout_;
  MacOperators operators_;
  PressurePoisson poisson_;
  Vec divergence_ = nullptr;
  Vec gradient_ = nullptr;
  Vec fraction_ = nullptr;  ///< ε on the faces (null: constant coefficient 1)
  Vec weighted_ = nullptr;  ///< ε u
  Vec scale_ = nullptr;     ///< w on the faces (null: 1)
  Vec coefficient_ = nullptr;  ///< the Poisson operator's face coefficient ε w, w or ε
  bool scaled_ = false;     ///< a scale is set
  bool operator_stale_ = false;  ///< ε or w changed since the operator was assembled
  PressureForm form_ = PressureForm::fraction_weighted;
  void update_operator();
};

}  // namespace clumpflow::flow
