// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/dem_run/checkpoint.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "clumpflow/core/hdf5_file.hpp"
#include "clumpflow/core/input_error.hpp"

namespace clumpflow::dem_run {
namespace {

constexpr std::string_view kFormat = "clumpflow dem checkpoint 1";

std::vector<double> flatten(const std::vector<Eigen::Vector3d>& vectors) {
  std::vector<double> flat;
  flat.reserve(3 * vectors.size());
  for (const auto& v : vectors) flat.insert(flat.end(), {v.x(), v.y(), v.z()});
  return flat;
}

std::vector<Eigen::Vector3d> vectors_of(const hdf5::File& file, const std::string& dataset, std::size_t count) {
  const auto array = file.read_doubles(dataset);
  if (array.shape != std::vector<std::size_t>{count, 3})
    throw std::runtime_error(fmt::format("{}: dataset '{}' is not {} × 3", file.path().string(), dataset, count));
  std::vector<Eigen::Vector3d> result(count);
  for (std::size_t i = 0; i < count; ++i) result[i] = {array.values[3 * i], array.values[3 * i + 1], array.values[3 * i + 2]};
  return result;
}

void write_contacts(hdf5::File& file, const std::string& group, const std::vector<dem::ContactHistoryStore::Entry>& entries) {
  const std::size_t m = entries.size();
  std::vector<std::uint64_t> first(m), second(m);
  std::vector<Eigen::Vector3d> spring(m), rolling(m);
  for (std::size_t k = 0; k < m; ++k) {
    first[k] = entries[k].first.first;
    second[k] = entries[k].first.second;
    spring[k] = entries[k].second.tangential_displacement;
    rolling[k] = entries[k].second.rolling_torque;
  }
  file.write(group + "/first", std::span<const std::uint64_t>(first));
  file.write(group + "/second", std::span<const std::uint64_t>(second));
  file.write(group + "/tangential_displacement", std::span<const double>(flatten(spring)), {m, 3});
  file.write(group + "/rolling_torque", std::span<const double>(flatten(rolling)), {m, 3});
}

std::vector<dem::ContactHistoryStore::Entry> read_contacts(const hdf5::File& file, const std::string& group) {
  const auto first = file.read_uint64(group + "/first").values;
  const auto second = file.read_uint64(group + "/second").values;
  if (second.size() != first.size()) throw std::runtime_error(fmt::format("{}: '{}' arrays differ in length", file.path().string(), group));
  const auto spring = vectors_of(file, group + "/tangential_displacement", first.size());
  const auto rolling = vectors_of(file, group + "/rolling_torque", first.size());
  std::vector<dem::ContactHistoryStore::Entry> entries(first.size());
  for (std::size_t k = 0; k < first.size(); ++k) {
    entries[k].first = {first[k], second[k]};
    entries[k].second.tangential_displacement = spring[k];
    entries[k].second.rolling_torque = rolling[k];
  }
  return entries;
}

}  // namespace

void write_engine_state(hdf5::File& file, const std::string& group, const dem::EngineState& state) {
  const auto at = [&](const std::string& name) { return group == "/" ? name : group + "/" + name; };
  if (group != "/") file.create_group(group);
  const dem::Particles& p = state.particles;
  const std::size_t n = p.size();
  std::vector<std::int64_t> templates(n);
  std::vector<double> orientations;
  orientations.reserve(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    templates[i] = static_cast<std::int64_t>(p.template_index[i]);
    const Eigen::Quaterniond& q = p.orientation[i];
    orientations.insert(orientations.end(), {q.w(), q.x(), q.y(), q.z()});
  }
  file.set_attribute(group, "time", state.time);
  file.set_attribute(group, "step_count", state.step_count);
  file.set_attribute(group, "next_id", state.next_id);
  file.set_attribute(group, "elastic_energy", state.elastic_energy);
  file.write(at("particles/id"), std::span<const std::uint64_t>(p.id));
  file.write(at("particles/template"), std::span<const std::int64_t>(templates));
  file.write(at("particles/position"), std::span<const double>(flatten(p.position)), {n, 3});
  file.write(at("particles/orientation"), std::span<const double>(orientations), {n, 4});
  file.write(at("particles/velocity"), std::span<const double>(flatten(p.velocity)), {n, 3});
  file.write(at("particles/angular_momentum"), std::span<const double>(flatten(p.angular_momentum)), {n, 3});
  file.write(at("particles/angular_velocity"), std::span<const double>(flatten(p.angular_velocity)), {n, 3});
  file.write(at("particles/force"), std::span<const double>(flatten(p.force)), {n, 3});
  file.write(at("particles/torque"), std::span<const double>(flatten(p.torque)), {n, 3});
  write_contacts(file, at("contacts/spheres"), state.sphere_contacts);
  write_contacts(file, at("contacts/walls"), state.wall_contacts);
}

dem::EngineState read_engine_state(const hdf5::File& file, const std::string& group) {
  const auto at = [&](const std::string& name) { return group == "/" ? name : group + "/" + name; };
  const std::string& path = file.path().string();
  dem::EngineState state;
  state.time = file.double_attribute(group, "time");
  state.step_count = file.uint64_attribute(group, "step_count");
  state.next_id = file.uint64_attribute(group, "next_id");
  state.elastic_energy = file.double_attribute(group, "elastic_energy");
  const auto ids = file.read_uint64(at("particles/id")).values;
  const auto templates = file.read_int64(at("particles/template")).values;
  const std::size_t n = ids.size();
  const auto orientation = file.read_doubles(at("particles/orientation"));
  if (templates.size() != n || orientation.shape != std::vector<std::size_t>{n, 4})
    throw std::runtime_error(fmt::format("{}: particle arrays differ in length", path));
  const auto position = vectors_of(file, at("particles/position"), n);
  const auto velocity = vectors_of(file, at("particles/velocity"), n);
  const auto angular_momentum = vectors_of(file, at("particles/angular_momentum"), n);
  const auto angular_velocity = vectors_of(file, at("particles/angular_velocity"), n);
  const auto force = vectors_of(file, at("particles/force"), n);
  const auto torque = vectors_of(file, at("particles/torque"), n);
  for (std::size_t i = 0; i < n; ++i) {
    if (templates[i] < 0) throw std::runtime_error(fmt::format("{}: negative template index", path));
    dem::ParticleState particle;
    particle.id = ids[i];
    particle.template_index = static_cast<std::size_t>(templates[i]);
    particle.position = position[i];
    const double* q = &orientation.values[4 * i];
    particle.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    particle.velocity = velocity[i];
    particle.angular_momentum = angular_momentum[i];
    const std::size_t index = state.particles.push_back(particle);
    state.particles.angular_velocity[index] = angular_velocity[i];
    state.particles.force[index] = force[i];
    state.particles.torque[index] = torque[i];
  }
  state.sphere_contacts = read_contacts(file, at("contacts/spheres"));
  state.wall_contacts = read_contacts(file, at("contacts/walls"));
  return state;
}

void write_checkpoint(const std::filesystem::path& path, const dem::EngineState& state, const RunRecord& run) {
  const std::size_t k = run.snapshots.size();
  std::vector<std::uint64_t> snapshot_step(k);
  std::vector<double> snapshot_time(k);
  std::vector<std::int64_t> snapshot_spheres(k);
  for (std::size_t s = 0; s < k; ++s) {
    snapshot_step[s] = run.snapshots[s].step;
    snapshot_time[s] = run.snapshots[s].time;
    snapshot_spheres[s] = static_cast<std::int64_t>(run.snapshots[s].sphere_count);
  }
  const dem::EnergyReport& e = run.initial_energy;
  const std::vector<double> initial_energy = {e.translational, e.rotational, e.gravitational, e.elastic};

  hdf5::write_atomically(path, [&](hdf5::File& file) {
    file.set_attribute("/", "format", kFormat);
    write_engine_state(file, "/", state);
    file.set_attribute("/", "wall_seconds", run.wall_seconds);
    file.set_attribute("/", "scene_fingerprint", std::string_view(run.scene_fingerprint));
    file.write("run/snapshot_step", std::span<const std::uint64_t>(snapshot_step));
    file.write("run/snapshot_time", std::span<const double>(snapshot_time));
    file.write("run/snapshot_sphere_count", std::span<const std::int64_t>(snapshot_spheres));
    file.write("run/initial_energy", std::span<const double>(initial_energy));
    write_rate_insertion_counters(file, "run/rate_insertion_counters", run.rate_insertions);
  });
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  try {
    const hdf5::File file = hdf5::File::open_read_only(path);
    if (file.string_attribute("/", "format") != kFormat)
      throw std::runtime_error(fmt::format("{}: format is not '{}'", path.string(), kFormat));
    Checkpoint checkpoint;
    checkpoint.state = read_engine_state(file, "/");

    RunRecord& run = checkpoint.run;
    run.scene_fingerprint = file.string_attribute("/", "scene_fingerprint");
    run.wall_seconds = file.double_attribute("/", "wall_seconds");
    const auto steps = file.read_uint64("run/snapshot_step").values;
    const auto times = file.read_doubles("run/snapshot_time").values;
    const auto spheres = file.read_int64("run/snapshot_sphere_count").values;
    if (times.size() != steps.size() || spheres.size() != steps.size())
      throw std::runtime_error(fmt::format("{}: snapshot arrays differ in length", path.string()));
    for (std::size_t s = 0; s < steps.size(); ++s)
      run.snapshots.push_back({steps[s], times[s], static_cast<std::size_t>(std::max<std::int64_t>(spheres[s], 0))});
    const auto energy = file.read_doubles("run/initial_energy").values;
    if (energy.size() != 4) throw std::runtime_error(fmt::format("{}: initial_energy is not 4 values", path.string()));
    run.initial_energy = {energy[0], energy[1], energy[2], energy[3]};
    run.rate_insertions = read_rate_insertion_counters(file, "run/rate_insertion_counters");
    return checkpoint;
  } catch (const std::runtime_error& error) {
    throw_input_error(path.string(), "", error.what(), "a clumpflow DEM checkpoint (checkpoint.h5 of an earlier run)");
  }
}

std::vector<dem::RateInsertionCounters> read_rate_insertion_counters(const hdf5::File& file, const std::string& dataset) {
  std::vector<dem::RateInsertionCounters> result;
  if (!file.exists(dataset)) return result;
  const auto counters = file.read_uint64(dataset);
  if (counters.shape.size() != 2 || counters.shape[1] != 3)
    throw std::runtime_error(fmt::format("{}: {} is not k × 3", file.path().string(), dataset));
  for (std::size_t k = 0; k < counters.shape[0]; ++k)
    result.push_back({counters.values[3 * k], counters.values[3 * k + 1], counters.values[3 * k + 2]});
  return result;
}

void write_rate_insertion_counters(hdf5::File& file, const std::string& dataset, const std::vector<dem::RateInsertionCounters>& counters) {
  if (counters.empty()) return;
  std::vector<std::uint64_t> flat;
  for (const dem::RateInsertionCounters& c : counters) flat.insert(flat.end(), {c.batches, c.requested, c.placed});
  file.write(dataset, std::span<const std::uint64_t>(flat), {counters.size(), 3});
}

}  // namespace clumpflow::dem_run
