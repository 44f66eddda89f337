// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief A fluid-coupling force linear in the particle's own velocity, frozen over a coupling interval
/// (docs/dem.md sec. 4, "Fluid coupling"); Engine::set_fluid_force applies it implicitly in every half kick.
#include <Eigen/Core>

namespace clumpflow::dem {

/// A fluid-coupling force linear in the particle's own velocity v and angular velocity ω (world frame):
///   F = force − drag_rate v − ω × drag_moment
///   τ = torque − drag_moment × v − rotational_drag ω          (τ about the centre of mass, world frame)
/// From per-sphere drag f_s = β_s (u_s − v − ω × r_s) (r_s the sphere centre from the centre of mass, world):
/// drag_rate = Σβ_s, drag_moment = Σ β_s r_s, rotational_drag = Σ β_s (|r_s|² I − r_s r_sᵀ),
/// force = Σ β_s u_s + other fixed forces, torque = Σ r_s × β_s u_s + other fixed torques (add_sphere_drag).
/// The drag must dissipate: the 6×6 matrix [[B I, [C]×ᵀ], [[C]×, J]] positive semi-definite, i.e. B >= 0 and
/// J − (|C|² I − C Cᵀ)/B ⪰ 0 (J about the centre of drag C/B; C = 0 when B = 0). Per-sphere sums always are.
struct LinearFluidForce {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();            ///< N
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();           ///< N m
  double drag_rate = 0.0;                                     ///< B >= 0, kg/s
  Eigen::Vector3d drag_moment = Eigen::Vector3d::Zero();      ///< C, kg m/s
  Eigen::Matrix3d rotational_drag = Eigen::Matrix3d::Zero();  ///< J, symmetric positive semi-definite, kg m²/s
};

/// Adds the drag f = β (u − v − ω × r) of one sphere at offset r (world, from the centre of mass) in a fluid
/// moving at u to `f`: B += β, C += β r, J += β (|r|² I − r rᵀ), force += β u, torque += r × β u.
inline void add_sphere_drag(LinearFluidForce& f, const Eigen::Vector3d& offset, double beta,
                            const Eigen::Vector3d& fluid_velocity) {
  f.drag_rate += beta;
  f.drag_moment += beta * offset;
  f.rotational_drag += beta * (offset.squaredNorm() * Eigen::Matrix3d::Identity() - offset * offset.transpose());
  f.force += beta * fluid_velocity;
  f.torque += offset.cross(beta * fluid_velocity);
}

}  // namespace clumpflow::dem
