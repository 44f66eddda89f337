// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The fluid fields of a coupled run for ParaView: fields_<k>.h5 (velocity, p' in Pa, ε, the exchange force per unit
// volume, and the time averages in the last file) and fields.xdmf, the time series of them all.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "clumpflow/flow/staggered_layout.hpp"
#include "clumpflow/unresolved/coupled_solver.hpp"
#include "time_averages.hpp"

namespace clumpflow::unresolved::run {

struct FieldRecord {
  std::uint64_t fluid_step = 0;
  double time = 0.0;
  bool with_averages = false;  ///< the file also holds mean_velocity, mean_pressure, mean_fluid_fraction
};

/// "fields_000042.h5" for output 42.
[[nodiscard]] std::string field_file_name(std::size_t index);

/// Writes the solver's current fields (and the averages, when given and non-empty) as output records.size(),
/// appends its record and rewrites fields.xdmf (rank 0). Collective.
void write_field_output(const CoupledSolver& solver, const flow::StaggeredLayout& layout, double fluid_density,
                        const TimeAverages* averages, const std::filesystem::path& folder, std::uint64_t fluid_step,
                        std::vector<FieldRecord>& records);

/// fields.xdmf for the records (rank 0 writes it; the text is the same everywhere).
void write_field_index(const flow::StaggeredLayout& layout, const std::filesystem::path& folder, const std::vector<FieldRecord>& records);

}  // namespace clumpflow::unresolved::run
