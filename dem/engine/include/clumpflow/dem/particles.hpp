// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Particle and sphere data in structure-of-arrays layout with stable ids.
///
/// A particle is a rigid clump (one template); its state is the centre of mass, the orientation q
/// of its principal frame (body -> world), the velocity and the angular momentum in the world frame.
/// Index order is not stable (removal swaps the last particle in); ids are, and contact history,
/// output and (later) MPI migration refer to ids only.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

namespace clumpflow::dem {

using ParticleId = std::uint64_t;
using SphereId = std::uint64_t;

/// Bits of a SphereId used by the sphere's index inside its clump: sphere id = particle id << 20 | local.
inline constexpr unsigned kSphereIndexBits = 20;
inline constexpr std::uint64_t kMaxSpheresPerClump = std::uint64_t{1} << kSphereIndexBits;
inline constexpr ParticleId kMaxParticleId = (std::uint64_t{1} << (64 - kSphereIndexBits)) - 1;

[[nodiscard]] constexpr SphereId make_sphere_id(ParticleId particle, std::uint32_t local_index) {
  return (particle << kSphereIndexBits) | local_index;
}
[[nodiscard]] constexpr ParticleId particle_of_sphere(SphereId sphere) { return sphere >> kSphereIndexBits; }

/// One particle as a value: what is inserted, extracted and (later) migrated between ranks.
struct ParticleState {
  ParticleId id = 0;
  std::size_t template_index = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();                  ///< m, centre of mass
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();     ///< principal frame -> world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();                  ///< m/s
  Eigen::Vector3d angular_momentum = Eigen::Vector3d::Zero();          ///< kg m²/s, world frame
};

/// Per-particle arrays. All vectors have size() entries; change them through push_back/swap_remove only.
/// `force` and `torque` are those of the last force evaluation (gravity, contacts, external forces): a fluid
/// force set with Engine::set_fluid_force is not in them (it is applied inside the kicks); its value in the
/// last half kick is in applied_fluid_force/applied_fluid_torque, so the whole force is the sum.
struct Particles {
  std::vector<ParticleId> id;
  std::vector<std::size_t> template_index;
  std::vector<Eigen::Vector3d> position;
  std::vector<Eigen::Quaterniond> orientation;
  std::vector<Eigen::Vector3d> velocity;
  std::vector<Eigen::Vector3d> angular_momentum;  ///< world frame
  std::vector<Eigen::Vector3d> angular_velocity;  ///< world frame, derived from (q, L) after each update
  std::vector<Eigen::Vector3d> force;             ///< N, world, from the last force evaluation
  std::vector<Eigen::Vector3d> torque;            ///< N m, world, about the centre of mass
  std::vector<Eigen::Vector3d> external_force;    ///< N, world, set by a caller (a fluid coupling), added every step
  std::vector<Eigen::Vector3d> external_torque;   ///< N m, world, about the centre of mass, likewise
  // The linear fluid force (fluid_force.hpp, Engine::set_fluid_force), field by field; not part of a checkpoint.
  // Every fluid array of a particle with fluid_coupled 0 is zero.
  std::vector<std::uint8_t> fluid_coupled;                ///< 0: none; 1: force, torque, B only; 2: also C or J
  std::vector<Eigen::Vector3d> fluid_force;               ///< N, LinearFluidForce::force
  std::vector<Eigen::Vector3d> fluid_torque;              ///< N m, LinearFluidForce::torque
  std::vector<double> fluid_drag_rate;                    ///< B, kg/s
  std::vector<Eigen::Vector3d> fluid_drag_moment;         ///< C, kg m/s
  std::vector<Eigen::Matrix3d> fluid_rotational_drag;     ///< J, kg m²/s, symmetric
  /// N, world: F = force − B v − ω × C applied in the last half kick (v, ω at its end); zero when uncoupled.
  std::vector<Eigen::Vector3d> applied_fluid_force;
  std::vector<Eigen::Vector3d> applied_fluid_torque;      ///< N m: τ = torque − C × v − J ω, likewise

  [[nodiscard]] std::size_t size() const { return id.size(); }
  /// Appends (forces and torques zero; angular velocity to be set by the caller). Returns the index.
  std::size_t push_back(const ParticleState& state);
  /// Removes index by moving the last particle into it.
  void swap_remove(std::size_t index);
  [[nodiscard]] ParticleState state(std::size_t index) const;
  /// Reorders: the particle at old index order[i] moves to index i (order is a permutation of 0..size-1).
  void permute(const std::vector<std::uint32_t>& order);
  [[nodiscard]] std::optional<std::size_t> index_of(ParticleId particle) const;
  /// Zeroes every fluid-force array (no particle coupled).
  void clear_fluid_forces();

 private:
  std::unordered_map<ParticleId, std::size_t> index_of_id_;
};

/// Per-sphere arrays, regenerated from the particles when particles are added or removed;
/// positions are refreshed every step from (position, orientation) of the owner.
struct Spheres {
  std::vector<SphereId> id;
  std::vector<std::uint32_t> owner;        ///< particle index
  std::vector<std::uint32_t> local_index;  ///< index inside the template
  std::vector<double> radius;              ///< m
  std::vector<Eigen::Vector3d> position;   ///< m, world

  [[nodiscard]] std::size_t size() const { return id.size(); }
  void clear();
};

}  // namespace clumpflow::dem
