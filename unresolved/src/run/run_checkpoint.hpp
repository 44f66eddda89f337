// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// checkpoint.h5 of a coupled run: everything the next step reads, so that --resume continues bit for bit on the same
// number of ranks (docs/unresolved.md, "Run"). One file, replaced atomically: PETSc's HDF5 viewer writes the fluid's
// vectors into checkpoint.h5.tmp (collective), rank 0 adds the DEM state and the run's record through core_hdf5, and
// renames it. Layout:
//   /velocity, /pressure, /potential, /previous_convection   the fractional step (flow::FractionalStep)
//   /fluid_fraction                                           ε^n (the next step's continuity source needs it)
//   /velocity_sum, /pressure_sum, /fraction_sum               the time-average sums
//   /dem/...                                                  the engine state (dem_run::write_engine_state)
//   /run  attributes format, fingerprint, ranks, fluid_steps, time, averaged_steps and the totals; datasets of the
//         snapshots and field outputs written so far and the rate insertions' counters
// The fluid force in the engine is set again at every coupled step, so it is not kept.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "clumpflow/dem/engine_state.hpp"
#include "clumpflow/dem/rate_insertion.hpp"
#include "clumpflow/dem_run/checkpoint.hpp"
#include "clumpflow/unresolved/coupled_solver.hpp"
#include "field_series.hpp"
#include "time_averages.hpp"

namespace clumpflow::unresolved::run {

/// Sums over the steps of a run (all sessions), for the summary; timings are not bit for bit, the rest is.
struct RunTotals {
  double fluid_seconds = 0.0, coupling_seconds = 0.0, dem_seconds = 0.0;  ///< wall time of the parts of the steps
  double wall_seconds = 0.0;                   ///< the whole run up to the checkpoint
  std::uint64_t floored_cell_steps = 0;        ///< Σ over the steps of the cells where ε's floor bit
  std::uint64_t most_floored_cells = 0;        ///< the most in one step
  double smallest_fraction = 1.0;              ///< the smallest ε before the floor in any step
  double largest_stiffness = 0.0;              ///< max Δt_f a over the faces and steps
  double worst_balance = 0.0;                  ///< max |on_fluid + on_particles| / |on_particles| over the steps
  std::uint64_t pressure_iterations = 0, velocity_iterations = 0;
};

struct RunRecord {
  std::string fingerprint;   ///< resume_fingerprint of the scene
  int ranks = 1;
  std::uint64_t fluid_steps = 0;  ///< done
  double time = 0.0;              ///< the fluid's
  std::uint64_t averaged_steps = 0;
  std::optional<std::uint64_t> last_probe_step;    ///< the fluid step of the last row of probes.csv
  std::vector<dem_run::SnapshotRecord> snapshots;  ///< index k is particles_<k>.h5
  std::vector<FieldRecord> fields;                 ///< index k is fields_<k>.h5
  std::vector<dem::RateInsertionCounters> rate_insertions;
  RunTotals totals;
};

/// Writes `path` (collective; a failure on rank 0 is thrown on every rank).
void write_run_checkpoint(const std::filesystem::path& path, const CoupledSolver& solver, const TimeAverages& averages,
                          const dem::EngineState& engine, const RunRecord& record);

/// The record and the engine state of `path` (every rank reads them). Throws InputError naming the file when it is
/// not a coupled run's checkpoint.
[[nodiscard]] RunRecord read_run_record(const std::filesystem::path& path, dem::EngineState& engine);

/// The fluid's state, ε^n and the time-average sums of `path` into the solver (the engine must be restored first:
/// CoupledSolver::resume builds the footprints from it) and the averages. Collective.
void restore_run_fields(const std::filesystem::path& path, CoupledSolver& solver, TimeAverages& averages);

}  // namespace clumpflow::unresolved::run
