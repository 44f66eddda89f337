// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The complete dynamic state of an Engine between two steps: what a checkpoint must hold for a
/// bit-for-bit restart. Everything else (materials, settings, templates, walls) comes from the scene.
///
/// Held: every particle array in index order (ids, templates, x, q, v, L, ω, F, τ: F and τ are those of the
/// last force pass, which used the half-step velocities, so they cannot be recomputed from the state), the
/// sphere–sphere and sphere–wall contact histories (tangential springs, EPSD2 rolling torques), time, step
/// count, next particle id and the elastic energy of the last pass.
/// Not held: fluid forces (Engine::set_fluid_force; their arrays are zero in an export, a restore leaves the engine
/// uncoupled), the Verlet list and the wall candidate lists. They are rebuilt on restore; the results do not
/// depend on when they were built, because pairs are summed in sorted order (neighbour_list.hpp), wall
/// candidates in sphere order and a mesh candidate's triangles in triangle order, and both lists contain every
/// touching contact while valid. The sphere-pair histories live beside the pair list (Engine), plane/cylinder/
/// cone wall histories beside the wall candidate lists and mesh-wall histories in an open-addressing store; all
/// are exported as (key, history) entries sorted by key and restored into those homes. Bit for bit only with EngineSettings::spatial_sorting off (the default): that
/// reorders particle indices at each rebuild, and rebuilds fall at other times after a restart.
#include <cstdint>
#include <vector>

#include "clumpflow/dem/contact_history.hpp"
#include "clumpflow/dem/particles.hpp"

namespace clumpflow::dem {

struct EngineState {
  double time = 0.0;            ///< s
  std::uint64_t step_count = 0;
  ParticleId next_id = 1;       ///< id the next added particle gets
  double elastic_energy = 0.0;  ///< J, of the last force pass
  Particles particles;          ///< every array, index order
  std::vector<ContactHistoryStore::Entry> sphere_contacts;  ///< sorted by key
  std::vector<ContactHistoryStore::Entry> wall_contacts;    ///< sorted by key
};

}  // namespace clumpflow::dem
