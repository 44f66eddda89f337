// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/dem/particles.hpp"

#include <algorithm>

namespace clumpflow::dem {

std::size_t Particles::push_back(const ParticleState& state) {
  const std::size_t index = size();
  id.push_back(state.id);
  template_index.push_back(state.template_index);
  position.push_back(state.position);
  orientation.push_back(state.orientation);
  velocity.push_back(state.velocity);
  angular_momentum.push_back(state.angular_momentum);
  angular_velocity.push_back(Eigen::Vector3d::Zero());
  force.push_back(Eigen::Vector3d::Zero());
  torque.push_back(Eigen::Vector3d::Zero());
  external_force.push_back(Eigen::Vector3d::Zero());
  external_torque.push_back(Eigen::Vector3d::Zero());
  fluid_coupled.push_back(0);
  fluid_force.push_back(Eigen::Vector3d::Zero());
  fluid_torque.push_back(Eigen::Vector3d::Zero());
  fluid_drag_rate.push_back(0.0);
  fluid_drag_moment.push_back(Eigen::Vector3d::Zero());
  fluid_rotational_drag.push_back(Eigen::Matrix3d::Zero());
  applied_fluid_force.push_back(Eigen::Vector3d::Zero());
  applied_fluid_torque.push_back(Eigen::Vector3d::Zero());
  index_of_id_[state.id] = index;
  return index;
}

namespace {
template <class T>
void apply_order(std::vector<T>& values, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
  scratch.resize(values.size());
  for (std::size_t i = 0; i < order.size(); ++i) scratch[i] = values[order[i]];
  values.swap(scratch);
}
}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order) {
  std::vector<ParticleId> ids;
  apply_order(id, order, ids);
  std::vector<std::size_t> templates;
  apply_order(template_index, order, templates);
  std::vector<Eigen::Vector3d> vectors;
  for (auto* v : {&position, &velocity, &angular_momentum, &angular_velocity, &force, &torque, &external_force,
                  &external_torque}) apply_order(*v, order, vectors);
  std::vector<Eigen::Quaterniond> quaternions;
  apply_order(orientation, order, quaternions);
  // An uncoupled particle's fluid arrays are all zero (particles.hpp), so with none coupled there is nothing to move.
  if (std::any_of(fluid_coupled.begin(), fluid_coupled.end(), [](std::uint8_t c) { return c != 0; })) {
    for (auto* v : {&fluid_force, &fluid_torque, &fluid_drag_moment, &applied_fluid_force, &applied_fluid_torque})
      apply_order(*v, order, vectors);
    std::vector<std::uint8_t> flags;
    apply_order(fluid_coupled, order, flags);
    std::vector<double> rates;
    apply_order(fluid_drag_rate, order, rates);
    std::vector<Eigen::Matrix3d> matrices;
    apply_order(fluid_rotational_drag, order, matrices);
  }
  for (std::size_t i = 0; i < id.size(); ++i) index_of_id_[id[i]] = i;
}

void Particles::swap_remove(std::size_t index) {
  const std::size_t last = size() - 1;
  index_of_id_.erase(id[index]);
  if (index != last) {
    id[index] = id[last];
    template_index[index] = template_index[last];
    position[index] = position[last];
    orientation[index] = orientation[last];
    velocity[index] = velocity[last];
    angular_momentum[index] = angular_momentum[last];
    angular_velocity[index] = angular_velocity[last];
    force[index] = force[last];
    torque[index] = torque[last];
    external_force[index] = external_force[last];
    external_torque[index] = external_torque[last];
    fluid_coupled[index] = fluid_coupled[last];
    fluid_force[index] = fluid_force[last];
    fluid_torque[index] = fluid_torque[last];
    fluid_drag_rate[index] = fluid_drag_rate[last];
    fluid_drag_moment[index] = fluid_drag_moment[last];
    fluid_rotational_drag[index] = fluid_rotational_drag[last];
    applied_fluid_force[index] = applied_fluid_force[last];
    applied_fluid_torque[index] = applied_fluid_torque[last];
    index_of_id_[id[index]] = index;
  }
  id.pop_back();
  template_index.pop_back();
  position.pop_back();
  orientation.pop_back();
  velocity.pop_back();
  angular_momentum.pop_back();
  angular_velocity.pop_back();
  force.pop_back();
  torque.pop_back();
  external_force.pop_back();
  external_torque.pop_back();
  fluid_coupled.pop_back();
  fluid_force.pop_back();
  fluid_torque.pop_back();
  fluid_drag_rate.pop_back();
  fluid_drag_moment.pop_back();
  fluid_rotational_drag.pop_back();
  applied_fluid_force.pop_back();
  applied_fluid_torque.pop_back();
}

ParticleState Particles::state(std::size_t index) const {
  ParticleState s;
  s.id = id[index];
  s.template_index = template_index[index];
  s.position = position[index];
  s.orientation = orientation[index];
  s.velocity = velocity[index];
  s.angular_momentum = angular_momentum[index];
  return s;
}

std::optional<std::size_t> Particles::index_of(ParticleId particle) const {
  const auto it = index_of_id_.find(particle);
  if (it == index_of_id_.end()) return std::nullopt;
  return it->second;
}

void Particles::clear_fluid_forces() {
  const std::size_t n = size();  // assign, not fill: also mends arrays of an EngineState built without them
  fluid_coupled.assign(n, 0);
  for (auto* v : {&fluid_force, &fluid_torque, &fluid_drag_moment, &applied_fluid_force, &applied_fluid_torque})
    v->assign(n, Eigen::Vector3d::Zero());
  fluid_drag_rate.assign(n, 0.0);
  fluid_rotational_drag.assign(n, Eigen::Matrix3d::Zero());
}

void Spheres::clear() {
  id.clear();
  owner.clear();
  local_index.clear();
  radius.clear();
  position.clear();
}

}  // namespace clumpflow::dem
