// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// probes.csv of a coupled run: one row per probe interval (and at the start and the end), written by rank 0 and
// flushed row by row, so a killed run keeps what it measured; a resumed run keeps the rows up to its checkpoint.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>

#include "probes.hpp"

namespace clumpflow::unresolved::run {

struct ProbeRow {
  std::uint64_t fluid_step = 0;
  double time = 0.0;
  ProbeValues values;
  std::optional<double> exchange_balance;  ///< |on_fluid + on_particles| / |on_particles| of the step (none at the start)
  double fluid_seconds = 0.0, coupling_seconds = 0.0, dem_seconds = 0.0;  ///< wall time so far, all sessions
};

/// The header line (without its line end).
[[nodiscard]] const char* probe_table_header();

class ProbeTable {
 public:
  /// Call on the writer (rank 0) only: a new table, or, with keep_through_step, the rows of the existing one up to
  /// that fluid step (a row cut short by a kill, and every later row, dropped). Throws std::runtime_error if it
  /// cannot be written.
  void open(const std::filesystem::path& path, std::optional<std::uint64_t> keep_through_step);
  /// Appends a row (nothing on a rank that did not open the table).
  void write(const ProbeRow& row);

 private:
  std::ofstream out_;
};

}  // namespace clumpflow::unresolved::run
