// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Checkpoints of a DEM run: one HDF5 file, replaced atomically (temporary + rename), with the whole
/// dynamic state of the engine (dem/engine_state.hpp) and what the run loop needs to continue: the snapshots
/// written so far, wall time, the initial energies and the scene fingerprint that a --resume must match.
///
/// Layout: root attributes format, time, step_count, next_id, elastic_energy, wall_seconds, scene_fingerprint;
/// /particles/{id (uint64), template (int64), position, orientation (w x y z), velocity, angular_momentum,
/// angular_velocity, force, torque}; /contacts/{spheres,walls}/{first, second (uint64), tangential_displacement,
/// rolling_torque}; /run/{snapshot_step (uint64), snapshot_time, snapshot_sphere_count (int64), initial_energy
/// (translational, rotational, gravitational, elastic), rate_insertion_counters (uint64, one row of batches,
/// requested, placed per rate insertion; absent when the scene has none)}. Every double is stored as an IEEE
/// binary64, bit for bit. No random-number state: the insertions at t = 0 are never redone on resume, and a rate
/// insertion's batch k draws from seed + k, so its counters are its whole state.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "clumpflow/dem/engine.hpp"
#include "clumpflow/dem/rate_insertion.hpp"

namespace clumpflow::hdf5 {
class File;
}

namespace clumpflow::dem_run {

struct SnapshotRecord {
  std::uint64_t step = 0;
  double time = 0.0;
  std::size_t sphere_count = 0;
};

/// The run loop's own state (beside the engine's).
struct RunRecord {
  std::string scene_fingerprint;
  std::vector<SnapshotRecord> snapshots;  ///< index k is particles_<k>.h5
  double wall_seconds = 0.0;              ///< spent in earlier sessions of this run
  dem::EnergyReport initial_energy;
  std::vector<dem::RateInsertionCounters> rate_insertions;  ///< in the scene's order of rate insertions
};

struct Checkpoint {
  dem::EngineState state;
  RunRecord run;
};

void write_checkpoint(const std::filesystem::path& path, const dem::EngineState& state, const RunRecord& run);

/// Throws InputError naming the file when it is missing, unreadable or not a clumpflow DEM checkpoint.
[[nodiscard]] Checkpoint read_checkpoint(const std::filesystem::path& path);

/// The engine's state in `group` of an open file ("/" for a DEM checkpoint): attributes time, step_count, next_id,
/// elastic_energy on the group, and its particles/ and contacts/ as above, bit for bit. For a run that keeps more in
/// the same file (the CFD-DEM run's checkpoint keeps it in "dem"). The group is created when it is not "/".
void write_engine_state(hdf5::File& file, const std::string& group, const dem::EngineState& state);
/// Throws std::runtime_error (naming the file) for a missing or inconsistent dataset.
[[nodiscard]] dem::EngineState read_engine_state(const hdf5::File& file, const std::string& group);

/// Rate-insertion counters as a k × 3 uint64 dataset (batches, requested, placed); none written when empty, and
/// none read (an empty list) when the dataset is absent.
void write_rate_insertion_counters(hdf5::File& file, const std::string& dataset, const std::vector<dem::RateInsertionCounters>& counters);
[[nodiscard]] std::vector<dem::RateInsertionCounters> read_rate_insertion_counters(const hdf5::File& file, const std::string& dataset);

}  // namespace clumpflow::dem_run
