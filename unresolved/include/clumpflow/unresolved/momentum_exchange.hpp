// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The particles' drag on the fluid as a momentum source of the fractional step (flow/momentum_source.hpp),
/// per unit mass on face f of control volume ΔV_f (docs/unresolved.md, "Coupling"):
///   du/dt = a_f (v̄_f − u_f),   a_f = K_f / (ρ ε_f ΔV_f),   a_f v̄_f = M_f / (ρ ε_f ΔV_f)
/// with K_f = Σ σ w β_s and M_f = Σ σ w β_s v_s the particles' drag rates and momenta spread to the face
/// (face_cell_transfer.hpp, sphere_cell_map.hpp). The momentum equation is divided by ε (volume-averaged, both
/// models; Zhou et al., J. Fluid Mech. 661, 2010, 482). Semi-implicit (default): after the viscous solve
///   u* <- (u* + dt a v̄) / (1 + dt a)                (backward Euler in the drag: stable for any dt a)
/// explicit: u* <- u* + dt (a v̄ − a u^n), stable only while dt a < 2. The semi-implicit form reports a
/// (implicit_rate), so the projection corrects by G phi / (1 + dt a) (flow/momentum_source.hpp): the pressure meets
/// the drag within the step instead of relaxing towards it by 1/(1 + dt a) per step.
#include <Eigen/Core>
#include <petscvec.h>

#include <span>

#include "clumpflow/flow/momentum_source.hpp"
#include "clumpflow/flow/staggered_layout.hpp"
#include "clumpflow/unresolved/face_cell_transfer.hpp"

namespace clumpflow::unresolved {

class MomentumExchange : public flow::MomentumSource {
 public:
  MomentumExchange(const flow::StaggeredLayout& layout, const FaceCellTransfer& transfer, double fluid_density, bool implicit);
  ~MomentumExchange() override;
  MomentumExchange(const MomentumExchange&) = delete;
  MomentumExchange& operator=(const MomentumExchange&) = delete;

  /// The exchange of the next step from the owned cells' K_c (kg/s) and M_c (N), the face fraction and the velocity
  /// at the start of the step (read by the explicit form only). Collective.
  void set(std::span<const double> rate, std::span<const Eigen::Vector3d> momentum, Vec face_fraction, Vec velocity);

  void add_to_rhs(Vec /*rhs*/, double /*dt*/, double /*time*/) override {}
  void correct_prediction(Vec velocity, double dt, double time) override;
  /// a_f (1/s) in the semi-implicit form, nullptr in the explicit one.
  [[nodiscard]] Vec implicit_rate() const override { return implicit_ ? rate_faces_ : nullptr; }

  /// The largest dt a over the faces of the last set() (all ranks): > 2 would be unstable explicitly.
  [[nodiscard]] double stiffness(double dt) const { return dt * largest_rate_; }
  /// The force of the particles on the fluid at face f for velocity u: M_f − K_f u_f (N; face DM vector). Collective.
  void force_on_fluid(Vec velocity, Vec force) const;

 private:
  const flow::StaggeredLayout& layout_;
  const FaceCellTransfer& transfer_;
  double density_;
  bool implicit_;
  Vec rate_faces_ = nullptr;      ///< K_f, then a_f
  Vec momentum_faces_ = nullptr;  ///< M_f, then a_f v̄_f
  Vec raw_rate_ = nullptr;        ///< K_f
  Vec raw_momentum_ = nullptr;    ///< M_f
  Vec start_velocity_ = nullptr;  ///< u^n (explicit form)
  double largest_rate_ = 0.0;     ///< max a_f, 1/s
};

}  // namespace clumpflow::unresolved
