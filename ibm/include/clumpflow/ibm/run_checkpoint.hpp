// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Checkpoint of a resolved run: `checkpoint.h5` in the output folder, replaced atomically (written to
/// a temporary file, then renamed). It holds everything the next step reads, so a resumed run continues bit
/// for bit on the same number of ranks: the face velocity, pressure, last potential phi (the Poisson solver's
/// initial guess) and last convective term (Adams-Bashforth) through PETSc's HDF5 viewer; the carried marker
/// forces in global marker order; the run's counters and the samples of its end criterion; and the scene
/// echo the resume is checked against.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "clumpflow/ibm/direct_forcing.hpp"
#include "clumpflow/flow/fractional_step.hpp"

namespace clumpflow::ibm {

struct RunCounters {
  double time = 0.0;
  long steps = 0;
  long pressure_iterations = 0;
  long velocity_iterations = 0;
  double next_check = 0.0;        ///< time of the next end-criterion check
  double wall_seconds = 0.0;      ///< wall time of the run up to the checkpoint, all sessions
  std::vector<double> step_seconds;
  std::vector<double> sample_times;                  ///< end-criterion samples (per check, or per step if unsteady)
  std::array<std::vector<double>, 6> sample_values;  ///< c_D, c_L,y, c_L,z, c_T,x, c_T,y, c_T,z at sample_times
  std::array<double, 6> last{};                      ///< the last step's coefficients
  std::array<double, 3> last_control_volume{};
  std::string scene;   ///< the scene echo (JSON) without the keys a resume may change
  int ranks = 1;
};

/// Writes `path` (collective). Throws std::runtime_error if the file cannot be written.
void write_run_checkpoint(const std::filesystem::path& path, const flow::FractionalStep& solver, const DirectForcing& forcing,
                          std::size_t marker_count, const RunCounters& counters);

/// The counters and scene echo of `path` (collective), without touching a solver.
[[nodiscard]] RunCounters read_run_counters(const std::filesystem::path& path);

/// Restores the flow state and carried marker forces of `path` into `solver` and `forcing` (collective).
void restore_run_state(const std::filesystem::path& path, flow::FractionalStep& solver, DirectForcing& forcing, std::size_t marker_count);

}  // namespace clumpflow::ibm
