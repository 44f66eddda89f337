// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The DEM engine: rigid multi-sphere clumps, walls, Hertz–Mindlin contacts, and one time step
/// written as the algorithm (docs/dem.md sec. 4):
///
///   kick     v += (h/2) F/m,  L += (h/2) τ                          velocity Verlet (Swope et al., JCP 76, 1982, 637)
///   drift    x += h v,  q <- NO_SQUISH free rotation over h         (Miller et al., JCP 116, 2002, 8649)
///   spheres  x_s = x + R(q) s_body                                  rigid clump, no contacts inside a clump
///   neighbours  rebuild the Verlet list if a sphere moved > skin/2
///   forces   gravity + Hertz–Mindlin sphere–sphere and sphere–wall   (contact_model.hpp)
///   kick     v += (h/2) F/m,  L += (h/2) τ
///
/// A fluid force linear in the particle's velocity (set_fluid_force, fluid_force.hpp) is added inside each kick
/// by backward Euler over h/2 (docs/dem.md sec. 4, "Fluid coupling"): unconditionally stable in B h/m.
/// Contact forces use the half-step velocities (as LIGGGHTS). Serial; the data layout (SoA, stable ids,
/// extract/insert by id, histories keyed by ids) is the one an MPI decomposition needs (docs/dem.md sec. 7).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "clumpflow/dem/clump_template.hpp"
#include "clumpflow/dem/contact_history.hpp"
#include "clumpflow/dem/contact_model.hpp"
#include "clumpflow/dem/engine_state.hpp"
#include "clumpflow/dem/fluid_force.hpp"
#include "clumpflow/dem/material.hpp"
#include "clumpflow/dem/mesh_wall.hpp"
#include "clumpflow/dem/neighbour_list.hpp"
#include "clumpflow/dem/particles.hpp"
#include "clumpflow/dem/time_step.hpp"
#include "clumpflow/dem/walls.hpp"

namespace clumpflow::dem {

namespace detail {
struct PairBlock;
struct PairBlockSettings;
}  // namespace detail

/// A NaN or infinity appeared in the state: says which particle and step (architecture: numerical guards).
class NonFiniteStateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct EngineSettings {
  double time_step = 0.0;                                   ///< h, s, > 0
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();        ///< m/s²
  /// Verlet skin, m; <= 0 picks 0.5 × the smallest sphere radius when the first particle is added.
  double neighbour_skin = 0.0;
  ContactSettings contact;
  /// Reorder the particles by space at every neighbour rebuild, for memory locality in the contact loops.
  /// Changes particle indices during a run (ids stay), so it is off by default; same physics either way
  /// (forces are summed in another order: round-off differences only).
  bool spatial_sorting = false;
};

/// What is needed to add a particle. The orientation is that of the template's principal frame
/// (use ClumpTemplate::principal_orientation to start from the clump-file frame).
struct ParticleInit {
  std::size_t template_index = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< centre of mass, m
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          ///< m/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< rad/s, world frame
};

struct EnergyReport {
  double translational = 0.0;  ///< Σ ½ m v²
  double rotational = 0.0;     ///< Σ ½ L·ω
  double gravitational = 0.0;  ///< −Σ m g·x
  double elastic = 0.0;        ///< Σ (8/15) E* sqrt(R*) δ^(5/2) over contacts (normal springs only), last force pass
  [[nodiscard]] double total() const { return translational + rotational + gravitational + elastic; }
};

class Engine {
 public:
  /// Throws InputError for a non-positive time step or an empty material table.
  Engine(MaterialTable materials, EngineSettings settings);

  /// Returns the template index. Throws InputError if its material index is unknown.
  std::size_t add_template(ClumpTemplate clump_template);
  /// Returns the wall id (its index; stable). Throws InputError for an invalid wall.
  std::size_t add_wall(Wall wall);
  /// Adds a particle with a new id. Throws InputError for an unknown template or non-finite state.
  ParticleId add_particle(const ParticleInit& init);
  /// Adds a particle with its own id (migration hook). Throws InputError if the id is taken or invalid.
  void insert_particle(const ParticleState& state);
  /// Removes a particle and returns its state (migration hook). Throws std::out_of_range for an unknown id.
  ParticleState extract_particle(ParticleId id);

  /// Brings the sphere arrays, the neighbour list and the forces of the current state up to date after
  /// particles or walls were added or removed (springs are not advanced). step() calls it when needed;
  /// call it to read spheres() or forces before the first step. Does nothing when already up to date.
  void prepare();
  /// One time step (see the file comment).
  void step();
  /// `steps` time steps, bit for bit step() repeated, with one pass over the particles between steps instead of two.
  void run(std::uint64_t steps);

  [[nodiscard]] const Particles& particles() const { return particles_; }
  /// Sphere arrays: valid after prepare() or a step (not updated by add/extract until then).
  [[nodiscard]] const Spheres& spheres() const { return spheres_; }
  [[nodiscard]] const ClumpTemplate& clump_template(std::size_t index) const { return templates_.at(index); }
  [[nodiscard]] const std::vector<ClumpTemplate>& templates() const { return templates_; }
  [[nodiscard]] const std::vector<Wall>& walls() const { return walls_; }
  [[nodiscard]] const MaterialTable& materials() const { return materials_; }
  [[nodiscard]] const EngineSettings& settings() const { return settings_; }
  [[nodiscard]] const NeighbourList& neighbour_list() const;
  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] std::uint64_t step_count() const { return step_count_; }
  /// Index of a particle id, or nullopt.
  [[nodiscard]] std::optional<std::size_t> index_of(ParticleId id) const { return particles_.index_of(id); }

  /// Overwrite a particle's velocity or angular velocity (world); std::out_of_range for an unknown id.
  /// Not validated: a non-finite value is caught by the next step's NaN check.
  void set_velocity(ParticleId id, const Eigen::Vector3d& velocity);
  void set_angular_velocity(ParticleId id, const Eigen::Vector3d& angular_velocity_world);
  /// External force and torque (world, torque about the centre of mass) on a particle — the hook of a fluid
  /// coupling (drag, lift, pressure gradient): added to gravity and the contacts at every force evaluation from
  /// the next step on, until set again or cleared. Not part of export_state(): the caller sets them again after a
  /// restore. Throws std::out_of_range for an unknown id, InputError for a non-finite value.
  void set_external_force(ParticleId id, const Eigen::Vector3d& force, const Eigen::Vector3d& torque);
  /// Sets every external force and torque back to zero (and stops adding them).
  void clear_external_forces();
  /// The fluid-coupling force of a particle, linear in its own v and ω (fluid_force.hpp), from the next kick on
  /// until set again or cleared: each half kick applies it by backward Euler (docs/dem.md sec. 4), so the
  /// drag is re-evaluated with the velocity at the end of every half kick and stays stable for any m/B ≪ h.
  /// particles().force/torque do not include it (they hold the last force evaluation, which both half kicks of
  /// a step use); particles().applied_fluid_force/torque hold its value in the last half kick. Not part of
  /// export_state() (restore_state() clears it; the caller sets it again, as external forces), nor of a
  /// ParticleState (a particle extracted and inserted again is uncoupled). Throws std::out_of_range for an
  /// unknown id, InputError for a non-finite value, B < 0, a J not symmetric or a drag that is not dissipative
  /// (J − (|C|² I − C Cᵀ)/B not positive semi-definite, or C ≠ 0 with B = 0; each to 1e-10 relative).
  void set_fluid_force(ParticleId id, const LinearFluidForce& fluid_force);
  /// Uncouples every particle (zero fluid forces); a scene without one pays nothing in the kicks.
  void clear_fluid_forces();

  /// Energies at the current time (after a full step velocities and positions are synchronous).
  [[nodiscard]] EnergyReport energy() const;
  [[nodiscard]] Eigen::Vector3d linear_momentum() const;
  /// Σ (x × m v + L) about the origin.
  [[nodiscard]] Eigen::Vector3d angular_momentum() const;
  /// Touching sphere–sphere and sphere–wall contacts of the last force pass.
  [[nodiscard]] std::size_t sphere_contact_count() const { return sphere_contact_count_; }
  [[nodiscard]] std::size_t wall_contact_count() const;
  /// History of the touching sphere pair `key` (smaller sphere id first) of the last force pass, or nullptr.
  [[nodiscard]] const ContactHistory* find_sphere_contact(const ContactKey& key) const;
  /// History of the touching wall contact `key` (wall_contact_key, mesh_contact_key) of the last force pass, or
  /// nullptr; valid until the next step.
  [[nodiscard]] const ContactHistory* find_wall_contact(const ContactKey& key) const;
  /// The wall contacts of the last force pass, looked up by key (wall_contacts().find(key)).
  struct WallContacts {
    const Engine* engine = nullptr;
    [[nodiscard]] const ContactHistory* find(const ContactKey& key) const;
    [[nodiscard]] std::size_t size() const { return engine->wall_contact_count(); }
  };
  [[nodiscard]] WallContacts wall_contacts() const { return WallContacts{this}; }

  /// Time-step report against the templates and walls present, at impact velocity v (m/s).
  [[nodiscard]] TimeStepReport time_step_report(double impact_velocity) const;

  /// The whole dynamic state, for a checkpoint (engine_state.hpp). Taken between steps.
  [[nodiscard]] EngineState export_state() const;
  /// Replaces the dynamic state by one exported from an engine with the same materials, settings, templates
  /// and walls; the next step() continues bit for bit. Throws InputError for an inconsistent state.
  void restore_state(const EngineState& state);

 private:
  // Stages of step(), in order.
  bool kick(double half_step);
  bool kick_twice(double half_step);
  bool fluid_kick(double half_step, int kicks);  // kick (1) or kick_twice (2) with fluid forces (engine_fluid.cpp)
  void fluid_half_kick(std::size_t p, double half_step);
  void advance_to_forces();
  bool drift(double step);
  void update_spheres();
  void update_neighbours();
  void compute_forces(bool update_history);
  void check_finite(std::uint64_t step, bool after_drift, bool screened_finite) const;
  void sort_particles_spatially();
  void rebuild_template_pairs();

  void rebuild_sphere_arrays();
  void build_neighbours();
  void compute_pair_forces(bool update_history);
  void evaluate_pair_block(detail::PairBlock& block, const std::uint32_t* lane_pair, std::size_t count,
                           const detail::PairBlockSettings& block_settings);
  void add_sphere_contact(std::size_t pair, std::uint32_t a, std::uint32_t b, bool update_history);
  void build_wall_candidates(std::size_t wall);
  void update_wall_candidates();
  void resize_wall_lists();
  void add_wall_contact(std::size_t candidate, std::size_t wall, bool update_history);
  void add_mesh_contacts(std::uint32_t sphere, std::size_t wall, std::span<const std::uint32_t> triangles,
                         bool update_history);
  void apply_wall_contact(std::uint32_t sphere, std::size_t wall, const Eigen::Vector3d& normal, double overlap,
                          ContactHistory& history, bool update_history);

  MaterialTable materials_;
  EngineSettings settings_;
  std::vector<ClumpTemplate> templates_;
  std::vector<Wall> walls_;
  Particles particles_;
  Spheres spheres_;
  std::optional<NeighbourList> neighbours_;
  // Per wall: spheres within r + skin at the last candidate build, and (mesh walls) for candidate k its
  // triangles within r + skin: wall_triangles_[w][wall_triangle_start_[w][k] .. wall_triangle_start_[w][k + 1]).
  std::vector<std::vector<std::uint32_t>> wall_candidates_;
  std::vector<std::vector<std::uint32_t>> wall_triangle_start_;
  std::vector<std::vector<std::uint32_t>> wall_triangles_;
  std::vector<double> wall_candidates_time_;  // s, when each wall's candidates were built
  // Plane, cylinder and cone walls: per candidate its sphere id, history and whether it touched in the last pass
  // (one contact per candidate; carried to a rebuilt list by key). Mesh walls keep theirs in wall_history_.
  std::vector<std::vector<SphereId>> wall_candidate_ids_;
  std::vector<std::vector<ContactHistory>> wall_candidate_history_;
  std::vector<std::vector<std::uint8_t>> wall_candidate_touching_;
  std::vector<WallPose> wall_poses_;          // at the time of the current force pass
  double force_time_ = 0.0;                   // s, the time the current force pass evaluates
  MeshContactScratch mesh_scratch_;
  std::vector<MeshContactRegion> mesh_regions_;
  // Sphere-pair histories live beside the neighbour list (entry k belongs to pair k, first = smaller sphere id;
  // the list is sorted by sphere indices, neighbour_list.hpp) and move to the new list by their id keys when it
  // is rebuilt: no hashing in the force loop. export_state/restore_state read and refill them (engine_state.cpp).
  std::vector<ContactKey> pair_keys_;
  std::vector<NeighbourList::Pair> contact_pairs_;  // the list's pairs, first = smaller sphere id
  std::vector<std::size_t> sphere_template_;        // template of the sphere's clump
  struct TemplatePairConstants {
    double friction = 0.0;              // μ
    double effective_mass = 0.0;        // m* of the two clumps, kg
    double normal_stiffness = 0.0;      // 4/3 E*
    double tangential_stiffness = 0.0;  // 8 G*
    double normal_damping = 0.0;        // −2√(5/6) β √(2 E* m*)
    double tangential_damping = 0.0;    // −2√(5/6) β √(8 G* m*), 0 without tangential damping
  };
  std::vector<TemplatePairConstants> template_pairs_;  // templates² entries
  std::vector<TemplatePairConstants> template_walls_;  // templates × walls entries (m* = clump mass)
  bool template_pairs_uniform_ = true;                 // all entries equal (one template, or alike ones)
  double common_sphere_radius_ = 0.0;                  // the radius of every sphere when all have one, else 0
  bool all_centred_spheres_ = false;                   // every template one sphere at its centre of mass
  std::vector<ContactHistory> pair_history_;
  std::vector<std::uint8_t> pair_touching_;
  std::size_t sphere_contact_count_ = 0;
  // Per template: one sphere at the centre of mass (x_s = x), isotropic inertia (exact free rotation).
  std::vector<std::uint8_t> template_is_centred_sphere_;
  std::vector<std::uint8_t> template_is_isotropic_;
  std::vector<double> template_inverse_mass_;     // 1/M, 1/kg
  std::vector<double> template_inverse_inertia_;  // 1/I_1, used when isotropic
  std::vector<std::uint32_t> isotropic_scratch_;  // drift: the isotropic particles of this step
  ContactHistoryStore wall_history_;  // mesh walls (keys carry the triangle)
  ContactHistoryStore carried_pairs_;  // list rebuilds: touching pairs and wall contacts on their way to the new list
  double elastic_energy_ = 0.0;
  double time_ = 0.0;
  std::uint64_t step_count_ = 0;
  ParticleId next_id_ = 1;
  bool prepared_ = false;
  bool external_forces_active_ = false;  // some particle has had an external force or torque set since the last clear
  bool fluid_forces_active_ = false;     // some particle has had a fluid force set since the last clear or restore
};

}  // namespace clumpflow::dem
