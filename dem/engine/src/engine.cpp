// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/dem/engine.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

#include "clumpflow/core/input_error.hpp"
#include "clumpflow/dem/rigid_body.hpp"
#include "hertz_mindlin_inline.hpp"
#include "isotropic_rotation.hpp"
#include "vector_helpers.hpp"

namespace clumpflow::dem {
namespace {

using detail::vector_text;

}  // namespace

Engine::Engine(MaterialTable materials, EngineSettings settings)
    : materials_(std::move(materials)), settings_(std::move(settings)) {
  if (!std::isfinite(settings_.time_step) || settings_.time_step <= 0.0)
    throw_input_error("dem settings", "time_step", fmt::format("{}", settings_.time_step), "a time step > 0 (s)");
  if (!settings_.gravity.allFinite())
    throw_input_error("dem settings", "gravity", vector_text(settings_.gravity), "a finite vector (m/s^2)");
  if (std::isnan(settings_.neighbour_skin))
    throw_input_error("dem settings", "neighbour_skin", "nan", "a skin > 0 (m), or <= 0 for automatic");
  if (materials_.size() == 0) throw_input_error("dem settings", "materials", "none", "at least one material");
}

std::size_t Engine::add_template(ClumpTemplate clump_template) {
  const std::string source = fmt::format("clump template '{}'", clump_template.name);
  if (clump_template.material >= materials_.size())
    throw_input_error(source, "material", fmt::format("{}", clump_template.material),
                      fmt::format("a material index below {}", materials_.size()));
  if (clump_template.sphere_count() == 0 || clump_template.sphere_offsets.size() != clump_template.sphere_count())
    throw_input_error(source, "spheres", fmt::format("{}", clump_template.sphere_count()), "at least one sphere");
  if (!(clump_template.mass > 0.0) || !std::isfinite(clump_template.mass) ||
      !(clump_template.principal_inertia.array() > 0.0).all() || !clump_template.principal_inertia.allFinite())
    throw_input_error(source, "mass", fmt::format("{} kg, inertia {}", clump_template.mass,
                                                  vector_text(clump_template.principal_inertia)),
                      "a positive finite mass and principal moments");
  const Eigen::Vector3d& inertia = clump_template.principal_inertia;
  template_is_isotropic_.push_back(inertia.x() == inertia.y() && inertia.y() == inertia.z());
  template_inverse_mass_.push_back(1.0 / clump_template.mass);
  template_inverse_inertia_.push_back(1.0 / inertia.x());
  template_is_centred_sphere_.push_back(clump_template.sphere_count() == 1 && clump_template.sphere_offsets[0].isZero(0.0));
  templates_.push_back(std::move(clump_template));
  rebuild_template_pairs();
  return templates_.size() - 1;
}

std::size_t Engine::add_wall(Wall wall) {
  validate_wall(wall);
  if (walls_.size() + 1 >= kMaxWalls)
    throw_input_error(fmt::format("wall '{}'", wall.name), "count", fmt::format("{}", walls_.size() + 1),
                      fmt::format("fewer than {} walls", kMaxWalls));
  if (wall.material >= materials_.size())
    throw_input_error(fmt::format("wall '{}'", wall.name), "material", fmt::format("{}", wall.material),
                      fmt::format("a material index below {}", materials_.size()));
  walls_.push_back(std::move(wall));
  rebuild_template_pairs();
  prepared_ = false;
  return walls_.size() - 1;
}

ParticleId Engine::add_particle(const ParticleInit& init) {
  if (init.template_index >= templates_.size())
    throw_input_error("particle", "template", fmt::format("{}", init.template_index),
                      fmt::format("a template index below {}", templates_.size()));
  if (!init.position.allFinite() || !init.velocity.allFinite() || !init.angular_velocity.allFinite() ||
      !init.orientation.coeffs().allFinite() || init.orientation.norm() == 0.0)
    throw_input_error("particle", "state", vector_text(init.position), "a finite position, orientation and velocities");
  ParticleState state;
  state.id = next_id_;
  state.template_index = init.template_index;
  state.position = init.position;
  state.orientation = init.orientation.normalized();
  state.velocity = init.velocity;
  state.angular_momentum = dem::angular_momentum_world(state.orientation, init.angular_velocity,
                                                       templates_[init.template_index].principal_inertia);
  insert_particle(state);
  return state.id;
}

void Engine::insert_particle(const ParticleState& state) {
  if (state.id == 0 || state.id > kMaxParticleId || particles_.index_of(state.id))
    throw_input_error("particle", "id", fmt::format("{}", state.id),
                      fmt::format("an unused id in [1, {}]", kMaxParticleId));
  if (state.template_index >= templates_.size())
    throw_input_error("particle", "template", fmt::format("{}", state.template_index),
                      fmt::format("a template index below {}", templates_.size()));
  const std::size_t index = particles_.push_back(state);
  particles_.orientation[index].normalize();
  particles_.angular_velocity[index] = angular_velocity_world(
      particles_.orientation[index], state.angular_momentum, templates_[state.template_index].principal_inertia);
  next_id_ = std::max(next_id_, state.id + 1);
  prepared_ = false;
}

ParticleState Engine::extract_particle(ParticleId id) {
  const auto index = particles_.index_of(id);
  if (!index) throw std::out_of_range(fmt::format("extract_particle: no particle with id {}", id));
  ParticleState state = particles_.state(*index);
  particles_.swap_remove(*index);
  prepared_ = false;
  return state;
}

void Engine::set_velocity(ParticleId id, const Eigen::Vector3d& velocity) {
  const auto index = particles_.index_of(id);
  if (!index) throw std::out_of_range(fmt::format("set_velocity: no particle with id {}", id));
  particles_.velocity[*index] = velocity;
}

void Engine::set_angular_velocity(ParticleId id, const Eigen::Vector3d& angular_velocity_world_frame) {
  const auto index = particles_.index_of(id);
  if (!index) throw std::out_of_range(fmt::format("set_angular_velocity: no particle with id {}", id));
  const Eigen::Vector3d& inertia = templates_[particles_.template_index[*index]].principal_inertia;
  particles_.angular_momentum[*index] =
      dem::angular_momentum_world(particles_.orientation[*index], angular_velocity_world_frame, inertia);
  particles_.angular_velocity[*index] = angular_velocity_world_frame;
}

void Engine::set_external_force(ParticleId id, const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
  const auto index = particles_.index_of(id);
  if (!index) throw std::out_of_range(fmt::format("set_external_force: no particle with id {}", id));
  if (!force.allFinite() || !torque.allFinite())
    throw_input_error(fmt::format("particle {}", id), "external force", vector_text(force) + ", torque " + vector_text(torque),
                      "a finite force (N) and torque (N m)");
  particles_.external_force[*index] = force;
  particles_.external_torque[*index] = torque;
  external_forces_active_ = true;
}

void Engine::clear_external_forces() {
  std::fill(particles_.external_force.begin(), particles_.external_force.end(), Eigen::Vector3d::Zero());
  std::fill(particles_.external_torque.begin(), particles_.external_torque.end(), Eigen::Vector3d::Zero());
  external_forces_active_ = false;
}

// Per template pair (and per template and wall, with m* = M): m* and the factors of the Hertz–Mindlin law that
// do not depend on the contact (contact_model.hpp): k_n = 4/3 E* √(R*δ), k_t = 8 G* √(R*δ),
// γ_n = −2√(5/6) β √(S_n m*) = [−2√(5/6) β √(2 E* m*)] (R*δ)^(1/4), γ_t = [−2√(5/6) β √(8 G* m*)] (R*δ)^(1/4).
void Engine::rebuild_template_pairs() {
  const auto factors = [&](std::size_t material_a, std::size_t material_b, double mass) {
    const PairCoefficients& pair = materials_.pair(material_a, material_b);
    TemplatePairConstants c;
    c.friction = pair.friction;
    c.normal_stiffness = 4.0 / 3.0 * pair.effective_youngs_modulus;
    c.tangential_stiffness = 8.0 * pair.effective_shear_modulus;
    c.normal_damping = -2.0 * detail::kSqrtFiveSixths * pair.damping_beta * std::sqrt(2.0 * pair.effective_youngs_modulus * mass);
    c.tangential_damping = settings_.contact.tangential_damping
                               ? -2.0 * detail::kSqrtFiveSixths * pair.damping_beta * std::sqrt(8.0 * pair.effective_shear_modulus * mass)
                               : 0.0;
    c.effective_mass = mass;
    return c;
  };
  const std::size_t n = templates_.size();
  template_pairs_.assign(n * n, TemplatePairConstants{});
  template_walls_.assign(n * walls_.size(), TemplatePairConstants{});
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = 0; b < n; ++b)
      template_pairs_[a * n + b] = factors(templates_[a].material, templates_[b].material,
                                           templates_[a].mass * templates_[b].mass / (templates_[a].mass + templates_[b].mass));
    for (std::size_t w = 0; w < walls_.size(); ++w)
      template_walls_[a * walls_.size() + w] = factors(templates_[a].material, walls_[w].material, templates_[a].mass);
  }
  if (n == 0) return;
  const auto same = [](const TemplatePairConstants& x, const TemplatePairConstants& y) {
    return x.friction == y.friction && x.effective_mass == y.effective_mass && x.normal_stiffness == y.normal_stiffness &&
           x.tangential_stiffness == y.tangential_stiffness && x.normal_damping == y.normal_damping &&
           x.tangential_damping == y.tangential_damping;
  };
  template_pairs_uniform_ = std::all_of(template_pairs_.begin(), template_pairs_.end(),
                                        [&](const TemplatePairConstants& c) { return same(c, template_pairs_[0]); });
  // One sphere radius in every template: the pair kernel takes r and R* once instead of per contact.
  const double radius = templates_.front().sphere_radii.front();
  const bool one_radius = std::all_of(templates_.begin(), templates_.end(), [&](const ClumpTemplate& t) {
    return std::all_of(t.sphere_radii.begin(), t.sphere_radii.end(), [&](double r) { return r == radius; });
  });
  common_sphere_radius_ = one_radius ? radius : 0.0;
  all_centred_spheres_ = std::all_of(template_is_centred_sphere_.begin(), template_is_centred_sphere_.end(),
                                     [](std::uint8_t centred) { return centred != 0; });
}

const ContactHistory* Engine::find_sphere_contact(const ContactKey& key) const {
  for (std::size_t k = 0; k < pair_keys_.size(); ++k)
    if (pair_touching_[k] && pair_keys_[k] == key) return &pair_history_[k];
  return nullptr;
}

const NeighbourList& Engine::neighbour_list() const {
  if (!neighbours_) throw std::logic_error("Engine::neighbour_list: no list before the first step");
  return *neighbours_;
}

// ---------------------------------------------------------------------------------------------------
// The time step (engine.hpp file comment; docs/dem.md sec. 4).

void Engine::step() {
  prepare();
  kick(0.5 * settings_.time_step);  // its screen is not needed: this state was screened at the end of the last step
  advance_to_forces();
  const bool kick_finite = kick(0.5 * settings_.time_step);
  check_finite(step_count_, false, kick_finite);
}

// Steps in a row: the closing half kick of one step and the opening one of the next use the same force, so they
// are one pass over the particles (v += (h/2)F/m twice, in the order of two separate kicks: bit for bit the result
// of step() repeated). The last step closes with its own half kick, so the state between calls is synchronous.
void Engine::run(std::uint64_t steps) {
  if (steps == 0) return;
  prepare();
  const double half = 0.5 * settings_.time_step;
  kick(half);
  for (std::uint64_t s = 0; s < steps; ++s) {
    advance_to_forces();
    const bool kick_finite = s + 1 < steps ? kick_twice(half) : kick(half);
    check_finite(step_count_, false, kick_finite);
  }
}

// The middle of a step, after its opening half kick: drift, spheres, neighbours, forces at t + h; the clock advances.
void Engine::advance_to_forces() {
  const double h = settings_.time_step;
  const bool drift_finite = drift(h);
  check_finite(step_count_ + 1, true, drift_finite);  // before a non-finite position reaches the neighbour search
  update_spheres();
  force_time_ = time_ + h;
  update_neighbours();
  compute_forces(true);
  time_ += h;
  ++step_count_;
}

// Velocity Verlet half kick (Swope et al. 1982) and NO_SQUISH torque kick (Miller et al. 2002,
// in space-frame form): v += (h/2) F/m, L += (h/2) τ.
// Returns the NaN screen of what it read and wrote (v, L, F, τ; see check_finite): false if one is not finite.
bool Engine::kick(double half_step) {
  if (fluid_forces_active_) return fluid_kick(half_step, 1);  // engine_fluid.cpp; one flag test when uncoupled
  Eigen::Vector3d screen = Eigen::Vector3d::Zero();
  for (std::size_t p = 0; p < particles_.size(); ++p) {
    const std::size_t k = particles_.template_index[p];
    const ClumpTemplate& t = templates_[k];
    particles_.velocity[p] += (half_step * template_inverse_mass_[k]) * particles_.force[p];
    particles_.angular_momentum[p] += half_step * particles_.torque[p];
    if (template_is_isotropic_[k]) {
      particles_.angular_velocity[p] = template_inverse_inertia_[k] * particles_.angular_momentum[p];  // ω = L/I
    } else {
      particles_.angular_velocity[p] =
          angular_velocity_world(particles_.orientation[p], particles_.angular_momentum[p], t.principal_inertia);
    }
    const Eigen::Vector3d& v = particles_.velocity[p];
    const Eigen::Vector3d& l = particles_.angular_momentum[p];
    const Eigen::Vector3d& f = particles_.force[p];
    const Eigen::Vector3d& tau = particles_.torque[p];
    screen += ((v - v) + (l - l)) + ((f - f) + (tau - tau));
  }
  return screen.x() + screen.y() + screen.z() == 0.0;
}

// Two half kicks with the same F and τ (the end of a step and the start of the next, run()): the sums in the order
// of two kick() calls. The angular velocity of the intermediate state is not needed: an isotropic body's ω = L/I
// is set from the final L; an anisotropic body's is recomputed by drift() from L and the new orientation.
bool Engine::kick_twice(double half_step) {
  if (fluid_forces_active_) return fluid_kick(half_step, 2);
  Eigen::Vector3d screen = Eigen::Vector3d::Zero();
  for (std::size_t p = 0; p < particles_.size(); ++p) {
    const std::size_t k = particles_.template_index[p];
    const Eigen::Vector3d& f = particles_.force[p];
    const Eigen::Vector3d& tau = particles_.torque[p];
    const Eigen::Vector3d dv = (half_step * template_inverse_mass_[k]) * f;
    const Eigen::Vector3d dl = half_step * tau;
    Eigen::Vector3d& v = particles_.velocity[p];
    Eigen::Vector3d& l = particles_.angular_momentum[p];
    v += dv;
    v += dv;
    l += dl;
    l += dl;
    if (template_is_isotropic_[k]) particles_.angular_velocity[p] = template_inverse_inertia_[k] * l;  // ω = L/I
    screen += ((v - v) + (l - l)) + ((f - f) + (tau - tau));
  }
  return screen.x() + screen.y() + screen.z() == 0.0;
}

// x += h v; q advanced by the NO_SQUISH free rotation (rigid_body.hpp).
// An isotropic body (a sphere) turns about its fixed L at the constant rate ω = L/I: the exact free rotation,
// which NO_SQUISH approximates to O(h³) per step; its ω does not change with the orientation. Those bodies are
// turned several at a time (isotropic_rotation.hpp).
// Returns the NaN screen of the new positions (check_finite).
bool Engine::drift(double step) {
  isotropic_scratch_.clear();
  Eigen::Vector3d screen = Eigen::Vector3d::Zero();
  for (std::size_t p = 0; p < particles_.size(); ++p) {
    const std::size_t k = particles_.template_index[p];
    const Eigen::Vector3d& x = particles_.position[p] += step * particles_.velocity[p];
    screen += x - x;
    if (template_is_isotropic_[k]) {
      isotropic_scratch_.push_back(static_cast<std::uint32_t>(p));
      continue;
    }
    const ClumpTemplate& t = templates_[k];
    no_squish_free_rotation(particles_.orientation[p], particles_.angular_momentum[p], t.principal_inertia, step);
    particles_.angular_velocity[p] =
        angular_velocity_world(particles_.orientation[p], particles_.angular_momentum[p], t.principal_inertia);
  }
  detail::turn_isotropic(particles_.orientation, particles_.angular_velocity, isotropic_scratch_, step);
  return screen.x() + screen.y() + screen.z() == 0.0;
}

// x_s = x + R(q) s_body for every sphere (spheres are stored particle by particle, in template order).
void Engine::update_spheres() {
  std::size_t s = 0;
  for (std::size_t p = 0; p < particles_.size(); ++p) {
    const std::size_t k = particles_.template_index[p];
    if (template_is_centred_sphere_[k]) {
      spheres_.position[s++] = particles_.position[p];
      continue;
    }
    const ClumpTemplate& t = templates_[k];
    const Eigen::Matrix3d rotation = particles_.orientation[p].toRotationMatrix();
    for (const Eigen::Vector3d& offset : t.sphere_offsets) spheres_.position[s++] = particles_.position[p] + rotation * offset;
  }
}

void Engine::update_neighbours() {
  if (neighbours_->needs_rebuild(spheres_.position)) build_neighbours();
  else update_wall_candidates();  // moving walls that went further than skin/2
}

void Engine::compute_forces(bool update_history) {
  for (std::size_t p = 0; p < particles_.size(); ++p) {
    particles_.force[p] = templates_[particles_.template_index[p]].mass * settings_.gravity;
    particles_.torque[p].setZero();
  }
  if (external_forces_active_) {  // a scene without a coupling does not pay for the pass
    for (std::size_t p = 0; p < particles_.size(); ++p) {
      particles_.force[p] += particles_.external_force[p];
      particles_.torque[p] += particles_.external_torque[p];
    }
  }
  elastic_energy_ = 0.0;
  sphere_contact_count_ = 0;
  compute_pair_forces(update_history);
  wall_poses_.resize(walls_.size());
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    wall_poses_[w] = wall_pose(walls_[w].motion, force_time_);
    if (std::holds_alternative<MeshWall>(walls_[w].shape)) {
      const std::vector<std::uint32_t>& start = wall_triangle_start_[w];
      for (std::size_t k = 0; k < wall_candidates_[w].size(); ++k)
        add_mesh_contacts(wall_candidates_[w][k], w,
                          std::span<const std::uint32_t>(wall_triangles_[w]).subspan(start[k], start[k + 1] - start[k]),
                          update_history);
    } else {
      for (std::size_t k = 0; k < wall_candidates_[w].size(); ++k) add_wall_contact(k, w, update_history);
    }
  }
  wall_history_.end_pass();
}

// Fast screen first: x − x is exactly 0 for a finite x and NaN for ±inf or NaN, so a sum of them over the raw
// state is 0 exactly when everything is finite; only then is the culprit searched for. After the drift the
// positions (summed by drift() as it writes them) and orientations (sixteen independent partial sums, for
// throughput) are screened, before the neighbour search sees them; at the end of the step the velocities,
// angular momenta, forces and torques, summed by the last kick as it reads and writes them.
namespace {
template <class Vectors>
bool any_non_finite(const Vectors& vectors, std::size_t doubles_per_entry) {
  const std::size_t n = vectors.size() * doubles_per_entry;
  const auto* data = reinterpret_cast<const double*>(vectors.data());
  constexpr std::size_t lanes = 16;
  double partial[lanes] = {};
  std::size_t k = 0;
  for (; k + lanes <= n; k += lanes)
    for (std::size_t lane = 0; lane < lanes; ++lane) partial[lane] += data[k + lane] - data[k + lane];
  for (; k < n; ++k) partial[0] += data[k] - data[k];
  double sum = 0.0;
  for (const double p : partial) sum += p;
  return !(sum == 0.0);
}
}  // namespace

void Engine::check_finite(std::uint64_t step, bool after_drift, bool screened_finite) const {
  static_assert(sizeof(Eigen::Quaterniond) == 4 * sizeof(double));
  const bool suspect = !screened_finite || (after_drift && any_non_finite(particles_.orientation, 4));
  if (!suspect) return;
  for (std::size_t p = 0; p < particles_.size(); ++p) {
    const char* what = nullptr;
    if (!particles_.position[p].allFinite()) what = "position";
    else if (!particles_.velocity[p].allFinite()) what = "velocity";
    else if (!particles_.force[p].allFinite()) what = "force";
    else if (!particles_.torque[p].allFinite()) what = "torque";
    else if (!particles_.angular_momentum[p].allFinite() || !particles_.orientation[p].coeffs().allFinite())
      what = "rotation state";
    if (what != nullptr)
      throw NonFiniteStateError(fmt::format("DEM step {} (t = {} s): particle id {} has a non-finite {} "
                                            "(position {})",
                                            step, static_cast<double>(step) * settings_.time_step, particles_.id[p], what,
                                            vector_text(particles_.position[p])));
  }
}

// ---------------------------------------------------------------------------------------------------
// Set-up after particles or walls changed.

void Engine::prepare() {
  if (prepared_) return;
  rebuild_sphere_arrays();
  update_spheres();
  force_time_ = time_;
  build_neighbours();
  compute_forces(false);  // forces of the current state; springs are not advanced (no time passes)
  prepared_ = true;
}

void Engine::rebuild_sphere_arrays() {
  spheres_.clear();
  for (std::size_t p = 0; p < particles_.size(); ++p) {
    const ClumpTemplate& t = templates_[particles_.template_index[p]];
    for (std::size_t k = 0; k < t.sphere_count(); ++k) {
      spheres_.id.push_back(make_sphere_id(particles_.id[p], static_cast<std::uint32_t>(k)));
      spheres_.owner.push_back(static_cast<std::uint32_t>(p));
      spheres_.local_index.push_back(static_cast<std::uint32_t>(k));
      spheres_.radius.push_back(t.sphere_radii[k]);
    }
  }
  spheres_.position.assign(spheres_.id.size(), Eigen::Vector3d::Zero());
  sphere_template_.resize(spheres_.size());
  for (std::size_t k = 0; k < spheres_.size(); ++k) sphere_template_[k] = particles_.template_index[spheres_.owner[k]];
}

void Engine::build_neighbours() {
  if (!neighbours_) {
    double skin = settings_.neighbour_skin;
    if (skin <= 0.0) {
      double smallest = std::numeric_limits<double>::infinity();
      for (const ClumpTemplate& t : templates_) smallest = std::min(smallest, t.smallest_sphere_radius);
      skin = std::isfinite(smallest) ? 0.5 * smallest : 1.0;
    }
    neighbours_.emplace(skin);
  }
  if (settings_.spatial_sorting) {
    sort_particles_spatially();
    rebuild_sphere_arrays();
    update_spheres();
  }
  // Carry the touching pairs' histories to the new list by their sphere-id keys (indices may have changed), through
  // an open-addressing table that keeps its memory from one rebuild to the next.
  for (std::size_t k = 0; k < pair_keys_.size(); ++k)
    if (pair_touching_[k]) carried_pairs_.touch(pair_keys_[k]) = pair_history_[k];
  carried_pairs_.end_pass();
  const bool any_carried = carried_pairs_.size() > 0;
  neighbours_->build(spheres_.position, spheres_.radius, spheres_.owner);
  const std::vector<NeighbourList::Pair>& pairs = neighbours_->pairs();
  pair_keys_.resize(pairs.size());
  contact_pairs_.resize(pairs.size());
  pair_history_.assign(pairs.size(), ContactHistory{});
  pair_touching_.assign(pairs.size(), 0);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const SphereId a = spheres_.id[pairs[k].first];
    const SphereId b = spheres_.id[pairs[k].second];
    pair_keys_[k] = a < b ? ContactKey{a, b} : ContactKey{b, a};
    contact_pairs_[k] = a < b ? pairs[k] : NeighbourList::Pair{pairs[k].second, pairs[k].first};
    if (!any_carried) continue;
    if (const ContactHistory* carried = carried_pairs_.find(pair_keys_[k])) {
      pair_history_[k] = *carried;
      pair_touching_[k] = 1;
    }
  }
  carried_pairs_.end_pass();  // empty again, memory kept
  resize_wall_lists();
  for (std::size_t w = 0; w < walls_.size(); ++w) build_wall_candidates(w);
}

// Particles in the order of the cells (edge 2 × the largest bounding radius, z-major) their centres are in:
// contacting clumps then sit close in memory (cell sorting for locality; Allen & Tildesley 2017, sec. 5.3).
void Engine::sort_particles_spatially() {
  const std::size_t n = particles_.size();
  if (n < 2) return;
  double reach = 0.0;
  for (const ClumpTemplate& t : templates_) reach = std::max(reach, t.bounding_radius);
  Eigen::Vector3d low = particles_.position[0], high = particles_.position[0];
  for (const Eigen::Vector3d& x : particles_.position) {
    low = low.cwiseMin(x);
    high = high.cwiseMax(x);
  }
  double edge = std::max(2.0 * reach, 1e-12);
  const auto count = [&](int k) { return static_cast<std::size_t>(std::floor((high[k] - low[k]) / edge)) + 1; };
  while (static_cast<double>(count(0)) * static_cast<double>(count(1)) * static_cast<double>(count(2)) > 2.0 * static_cast<double>(n) + 27.0)
    edge *= 1.26;
  const std::size_t nx = count(0), ny = count(1), nz = count(2);
  std::vector<std::uint32_t> cell(n), start(nx * ny * nz + 1, 0), order(n);
  for (std::size_t p = 0; p < n; ++p) {
    const Eigen::Vector3d c = (particles_.position[p] - low) / edge;
    const auto ix = std::min(static_cast<std::size_t>(c.x()), nx - 1), iy = std::min(static_cast<std::size_t>(c.y()), ny - 1),
               iz = std::min(static_cast<std::size_t>(c.z()), nz - 1);
    cell[p] = static_cast<std::uint32_t>((iz * ny + iy) * nx + ix);
    ++start[cell[p] + 1];
  }
  for (std::size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
  for (std::size_t p = 0; p < n; ++p) order[start[cell[p]]++] = static_cast<std::uint32_t>(p);
  particles_.permute(order);
}

// ---------------------------------------------------------------------------------------------------
// Diagnostics.

EnergyReport Engine::energy() const {
  EnergyReport report;
  for (std::size_t p = 0; p < particles_.size(); ++p) {
    const ClumpTemplate& t = templates_[particles_.template_index[p]];
    report.translational += 0.5 * t.mass * particles_.velocity[p].squaredNorm();
    report.rotational +=
        rotational_kinetic_energy(particles_.orientation[p], particles_.angular_momentum[p], t.principal_inertia);
    report.gravitational -= t.mass * settings_.gravity.dot(particles_.position[p]);
  }
  report.elastic = elastic_energy_;
  return report;
}

Eigen::Vector3d Engine::linear_momentum() const {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (std::size_t p = 0; p < particles_.size(); ++p)
    total += templates_[particles_.template_index[p]].mass * particles_.velocity[p];
  return total;
}

Eigen::Vector3d Engine::angular_momentum() const {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (std::size_t p = 0; p < particles_.size(); ++p) {
    const double mass = templates_[particles_.template_index[p]].mass;
    total += particles_.position[p].cross(mass * particles_.velocity[p]) + particles_.angular_momentum[p];
  }
  return total;
}

TimeStepReport Engine::time_step_report(double impact_velocity) const {
  return dem::time_step_report(settings_.time_step, impact_velocity, materials_, templates_, walls_);
}

}  // namespace clumpflow::dem
