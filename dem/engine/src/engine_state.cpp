// SPDX-License-Identifier: BSD-3-Clause
// Engine::export_state / restore_state: checkpoints and bit-for-bit restarts (engine_state.hpp).
#include <algorithm>
#include <variant>
#include <fmt/format.h>

#include "clumpflow/core/input_error.hpp"
#include "clumpflow/dem/engine.hpp"

namespace clumpflow::dem {

EngineState Engine::export_state() const {
  EngineState state;
  state.time = time_;
  state.step_count = step_count_;
  state.next_id = next_id_;
  state.elastic_energy = elastic_energy_;
  state.particles = particles_;
  state.particles.clear_fluid_forces();  // not part of the state: the coupling sets it again after a restore
  // Touching sphere pairs of the last pass, from their place beside the pair list, sorted by key.
  state.sphere_contacts.reserve(sphere_contact_count_);
  for (std::size_t k = 0; k < pair_keys_.size(); ++k)
    if (pair_touching_[k]) state.sphere_contacts.emplace_back(pair_keys_[k], pair_history_[k]);
  std::sort(state.sphere_contacts.begin(), state.sphere_contacts.end(),
            [](const auto& a, const auto& b) { return contact_key_less(a.first, b.first); });
  // Wall contacts: the mesh walls' store and the touching plane/cylinder/cone candidates, sorted by key.
  state.wall_contacts = wall_history_.sorted_entries();
  for (std::size_t w = 0; w < wall_candidate_ids_.size(); ++w)
    for (std::size_t k = 0; k < wall_candidate_ids_[w].size(); ++k)
      if (wall_candidate_touching_[w][k])
        state.wall_contacts.emplace_back(wall_contact_key(wall_candidate_ids_[w][k], w), wall_candidate_history_[w][k]);
  std::sort(state.wall_contacts.begin(), state.wall_contacts.end(),
            [](const auto& a, const auto& b) { return contact_key_less(a.first, b.first); });
  return state;
}

void Engine::restore_state(const EngineState& state) {
  const std::string source = "engine state";
  const Particles& p = state.particles;
  const std::size_t n = p.size();
  if (p.template_index.size() != n || p.position.size() != n || p.orientation.size() != n || p.velocity.size() != n ||
      p.angular_momentum.size() != n || p.angular_velocity.size() != n || p.force.size() != n || p.torque.size() != n)
    throw_input_error(source, "particles", fmt::format("{} ids", n), "arrays of one length");
  for (std::size_t i = 0; i < n; ++i) {
    if (p.template_index[i] >= templates_.size())
      throw_input_error(source, fmt::format("particle id {}", p.id[i]), fmt::format("template {}", p.template_index[i]),
                        fmt::format("a template index below {}", templates_.size()));
    if (p.id[i] == 0 || p.id[i] >= state.next_id || p.index_of(p.id[i]) != i)
      throw_input_error(source, fmt::format("particle {}", i), fmt::format("id {}", p.id[i]),
                        fmt::format("a unique id in [1, {})", state.next_id));
  }
  if (!(state.time >= 0.0)) throw_input_error(source, "time", fmt::format("{}", state.time), "a time >= 0 (s)");
  particles_ = p;
  particles_.clear_fluid_forces();  // a restored engine is uncoupled until set_fluid_force (engine.hpp)
  fluid_forces_active_ = false;
  time_ = state.time;
  step_count_ = state.step_count;
  next_id_ = state.next_id;
  elastic_energy_ = state.elastic_energy;
  // The sphere-pair histories become the old pair list that build_neighbours carries to the new list by key;
  // the wall histories go into the store's last pass.
  for (std::size_t k = 1; k < state.sphere_contacts.size(); ++k)
    if (!contact_key_less(state.sphere_contacts[k - 1].first, state.sphere_contacts[k].first))
      throw_input_error(source, "sphere contacts", fmt::format("entry {}", k), "keys sorted and unique");
  pair_keys_.clear();
  pair_history_.clear();
  for (const auto& [key, history] : state.sphere_contacts) {
    pair_keys_.push_back(key);
    pair_history_.push_back(history);
  }
  pair_touching_.assign(pair_keys_.size(), 1);
  sphere_contact_count_ = pair_keys_.size();
  // Wall contacts: a mesh wall's into the store's last pass; the others become touching entries of the old
  // candidate lists, which build_neighbours carries by key, as the pairs.
  std::vector<ContactHistoryStore::Entry> mesh_contacts;
  resize_wall_lists();
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    wall_candidate_ids_[w].clear();
    wall_candidate_history_[w].clear();
    wall_candidate_touching_[w].clear();
  }
  for (const auto& [key, history] : state.wall_contacts) {
    const std::uint64_t w = key.second & (kMaxWalls - 1);
    if (w >= walls_.size())
      throw_input_error(source, "wall contacts", fmt::format("wall {}", w), fmt::format("a wall id below {}", walls_.size()));
    if (std::holds_alternative<MeshWall>(walls_[w].shape)) {
      mesh_contacts.emplace_back(key, history);
      continue;
    }
    wall_candidate_ids_[w].push_back(key.first);
    wall_candidate_history_[w].push_back(history);
    wall_candidate_touching_[w].push_back(1);
  }
  wall_history_.restore(mesh_contacts);
  // Sphere arrays and lists from the restored state; the forces are the restored ones (no force pass here).
  rebuild_sphere_arrays();
  update_spheres();
  build_neighbours();
  prepared_ = true;
}

}  // namespace clumpflow::dem
