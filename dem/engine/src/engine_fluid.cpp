// SPDX-License-Identifier: BSD-3-Clause
// The linear fluid-coupling force (fluid_force.hpp): Engine::set_fluid_force, clear_fluid_forces and the half kicks
// that apply it by backward Euler (docs/dem.md sec. 4, "Fluid coupling").
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>
#include <string>

#include "clumpflow/core/input_error.hpp"
#include "clumpflow/dem/engine.hpp"
#include "clumpflow/dem/rigid_body.hpp"
#include "vector_helpers.hpp"

namespace clumpflow::dem {
namespace {

constexpr double kRelativeTolerance = 1e-10;  // symmetry and dissipation of J, relative to its size (round-off)

/// P_C = |C|² I − C Cᵀ, so that C × (C × ω) = −P_C ω.
Eigen::Matrix3d cross_square(const Eigen::Vector3d& c) {
  return c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose();
}

std::string matrix_text(const Eigen::Matrix3d& m) {
  return fmt::format("({}, {}, {})", detail::vector_text(m.row(0).transpose()), detail::vector_text(m.row(1).transpose()),
                     detail::vector_text(m.row(2).transpose()));
}

}  // namespace

void Engine::set_fluid_force(ParticleId id, const LinearFluidForce& f) {
  const auto index = particles_.index_of(id);
  if (!index) throw std::out_of_range(fmt::format("set_fluid_force: no particle with id {}", id));
  const std::string source = fmt::format("particle {}", id);
  if (!f.force.allFinite() || !f.torque.allFinite() || !std::isfinite(f.drag_rate) || !f.drag_moment.allFinite() ||
      !f.rotational_drag.allFinite())
    throw_input_error(source, "fluid force",
                      fmt::format("force {}, torque {}, B {}, C {}, J {}", detail::vector_text(f.force),
                                  detail::vector_text(f.torque), f.drag_rate, detail::vector_text(f.drag_moment),
                                  matrix_text(f.rotational_drag)),
                      "finite values");
  if (!(f.drag_rate >= 0.0))
    throw_input_error(source, "fluid drag rate B", fmt::format("{}", f.drag_rate), "B >= 0 (kg/s)");
  const Eigen::Matrix3d& j = f.rotational_drag;
  const double size = j.cwiseAbs().maxCoeff();
  if ((j - j.transpose()).cwiseAbs().maxCoeff() > kRelativeTolerance * size)
    throw_input_error(source, "fluid rotational drag J", matrix_text(j), "a symmetric matrix (kg m^2/s)");
  const Eigen::Matrix3d symmetric = 0.5 * (j + j.transpose());
  // Dissipation: the 6×6 drag matrix [[B I, [C]×ᵀ], [[C]×, J]] ⪰ 0 ⟺ its Schur complement J − P_C/B ⪰ 0 (J about
  // the centre of drag C/B), or C = 0 and J ⪰ 0 when B = 0.
  if (f.drag_rate == 0.0 && !f.drag_moment.isZero(0.0))
    throw_input_error(source, "fluid drag moment C", detail::vector_text(f.drag_moment), "C = 0 when B = 0");
  const bool has_rate = f.drag_rate > 0.0;
  const Eigen::Matrix3d about_centre =
      has_rate ? Eigen::Matrix3d(symmetric - cross_square(f.drag_moment) / f.drag_rate) : symmetric;
  const double scale = size + (has_rate ? f.drag_moment.squaredNorm() / f.drag_rate : 0.0);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(about_centre, Eigen::EigenvaluesOnly);
  if (!about_centre.allFinite() || eigen.eigenvalues().minCoeff() < -kRelativeTolerance * scale)
    throw_input_error(source, "fluid rotational drag J", matrix_text(j),
                      fmt::format("a dissipative drag: J - (|C|^2 I - C C^T)/B positive semi-definite (C {}, B {})",
                                  detail::vector_text(f.drag_moment), f.drag_rate));
  const std::size_t p = *index;
  particles_.fluid_force[p] = f.force;
  particles_.fluid_torque[p] = f.torque;
  particles_.fluid_drag_rate[p] = f.drag_rate;
  particles_.fluid_drag_moment[p] = f.drag_moment;
  particles_.fluid_rotational_drag[p] = symmetric;
  const bool rotational = !f.drag_moment.isZero(0.0) || !symmetric.isZero(0.0);
  const bool any = rotational || f.drag_rate != 0.0 || !f.force.isZero(0.0) || !f.torque.isZero(0.0);
  particles_.fluid_coupled[p] = rotational ? 2 : any ? 1 : 0;
  particles_.applied_fluid_force[p].setZero();
  particles_.applied_fluid_torque[p].setZero();
  fluid_forces_active_ = true;
}

void Engine::clear_fluid_forces() {
  particles_.clear_fluid_forces();
  fluid_forces_active_ = false;
}

// kick() (kicks = 1) or kick_twice() (kicks = 2) when some particle may be coupled: a coupled particle takes its
// implicit half kicks one after the other (the same operations as two kick() calls, so run() = step() repeated bit
// for bit); an uncoupled one exactly what kick()/kick_twice() do. Returns the NaN screen (check_finite).
bool Engine::fluid_kick(double half_step, int kicks) {
  Eigen::Vector3d screen = Eigen::Vector3d::Zero();
  for (std::size_t p = 0; p < particles_.size(); ++p) {
    const std::size_t k = particles_.template_index[p];
    Eigen::Vector3d& v = particles_.velocity[p];
    Eigen::Vector3d& l = particles_.angular_momentum[p];
    if (particles_.fluid_coupled[p] != 0) {
      for (int n = 0; n < kicks; ++n) fluid_half_kick(p, half_step);
    } else {
      const Eigen::Vector3d dv = (half_step * template_inverse_mass_[k]) * particles_.force[p];  // v += (h/2) F/m
      const Eigen::Vector3d dl = half_step * particles_.torque[p];                               // L += (h/2) τ
      for (int n = 0; n < kicks; ++n) {
        v += dv;
        l += dl;
      }
      if (template_is_isotropic_[k]) particles_.angular_velocity[p] = template_inverse_inertia_[k] * l;  // ω = L/I
      else if (kicks == 1)
        particles_.angular_velocity[p] = angular_velocity_world(particles_.orientation[p], l, templates_[k].principal_inertia);
    }
    const Eigen::Vector3d& f = particles_.force[p];
    const Eigen::Vector3d& tau = particles_.torque[p];
    screen += ((v - v) + (l - l)) + ((f - f) + (tau - tau));
  }
  return screen.x() + screen.y() + screen.z() == 0.0;
}

// One half kick of length k = h/2, backward Euler in the whole linear drag (docs/dem.md sec. 4, "Fluid coupling"):
//   m v' = m v + k (F_r + f − B v' + C × ω'),   L' = L + k (τ_r + t − C × v' − J ω'),   ω' = R I_b⁻¹ Rᵀ L'.
// With a = k/m, v' = (v + a (F_r + f + C × ω'))/(1 + aB) = v̄ + c C × ω' (v̄ the C = 0 value, c = a/(1 + aB)), and
// C × (C × ω') = −P_C ω' leaves for ω' the symmetric positive definite 3×3 system
//   (R I_b Rᵀ + k J_c) ω' = L + k (τ_r + t − C × v̄),   J_c = J − c P_C ⪰ J − P_C/B ⪰ 0,
// i.e. (I + k J_c R I_b⁻¹ Rᵀ) L' = the same right-hand side; for an isotropic body (I + (k/I) J_c) L' = ….
void Engine::fluid_half_kick(std::size_t p, double k) {
  const std::size_t t = particles_.template_index[p];
  const ClumpTemplate& clump = templates_[t];
  const bool isotropic = template_is_isotropic_[t] != 0;
  const double a = k * template_inverse_mass_[t];
  const double rate = particles_.fluid_drag_rate[p];
  const double denominator = 1.0 + a * rate;
  const Eigen::Vector3d& moment = particles_.fluid_drag_moment[p];
  const Eigen::Matrix3d& drag = particles_.fluid_rotational_drag[p];
  const Eigen::Vector3d push = particles_.force[p] + particles_.fluid_force[p];   // F_r + f
  const Eigen::Vector3d turn = particles_.torque[p] + particles_.fluid_torque[p];  // τ_r + t
  const Eigen::Quaterniond& q = particles_.orientation[p];
  Eigen::Vector3d& v = particles_.velocity[p];
  Eigen::Vector3d& l = particles_.angular_momentum[p];
  Eigen::Vector3d& w = particles_.angular_velocity[p];
  if (particles_.fluid_coupled[p] == 1) {  // C = 0, J = 0: v' = (v + a (F_r + f))/(1 + aB), L' = L + k (τ_r + t)
    v = (v + a * push) / denominator;
    l += k * turn;
    w = isotropic ? Eigen::Vector3d(template_inverse_inertia_[t] * l) : angular_velocity_world(q, l, clump.principal_inertia);
  } else {
    const Eigen::Vector3d v_bar = (v + a * push) / denominator;
    const Eigen::Vector3d rhs = l + k * (turn - moment.cross(v_bar));
    const Eigen::Matrix3d coupled = drag - (a / denominator) * cross_square(moment);  // J_c
    if (isotropic) {
      l = (Eigen::Matrix3d::Identity() + (k * template_inverse_inertia_[t]) * coupled).ldlt().solve(rhs);
      w = template_inverse_inertia_[t] * l;  // ω = L/I
    } else {
      const Eigen::Matrix3d r = q.toRotationMatrix();
      const Eigen::Matrix3d inertia = r * clump.principal_inertia.asDiagonal() * r.transpose();  // R I_b Rᵀ
      l = inertia * (inertia + k * coupled).ldlt().solve(rhs);
      w = angular_velocity_world(q, l, clump.principal_inertia);
    }
    v = (v + a * (push + moment.cross(w))) / denominator;
  }
  particles_.applied_fluid_force[p] = particles_.fluid_force[p] - rate * v + moment.cross(w);      // f − B v − ω × C
  particles_.applied_fluid_torque[p] = particles_.fluid_torque[p] - moment.cross(v) - drag * w;   // t − C × v − J ω
}

}  // namespace clumpflow::dem
