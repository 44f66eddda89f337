// SPDX-License-Identifier: BSD-3-Clause
#include "field_series.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include "clumpflow/core/atomic_file.hpp"
#include "clumpflow/core/petsc_check.hpp"
#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/flow/field_output.hpp"

namespace clumpflow::unresolved::run {
namespace {

int rank_of(const flow::StaggeredLayout& layout) {
  int rank = 0;
  MPI_Comm_rank(PetscObjectComm(reinterpret_cast<PetscObject>(layout.cell_dm())), &rank);
  return rank;
}

/// The particles' force on the fluid per unit volume, N/m³: each face's M_f − K_f u_f shared half to each of its two
/// cells (the boundary faces carry none), over the cell's volume, so Σ_c f_c V_c is the whole exchange.
flow::CellField exchange_force_density(const CoupledSolver& solver, const flow::StaggeredLayout& layout) {
  Vec force = nullptr;
  CLUMPFLOW_PETSC(DMCreateGlobalVector(layout.face_dm(), &force));
  solver.exchange_force(force);
  flow::CellField field = flow::face_mean_field(layout, force, "exchange_force");
  CLUMPFLOW_PETSC(VecDestroy(&force));
  std::size_t n = 0;
  flow::for_each_owned_cell(layout, [&](const flow::Index3& c) {
    const double volume = layout.cell_volume(c[0], c[1], c[2]);
    for (int q = 0; q < 3; ++q) field.values[3 * n + static_cast<std::size_t>(q)] /= volume;
    ++n;
  });
  return field;
}

}  // namespace

std::string field_file_name(std::size_t index) { return fmt::format("fields_{:06d}.h5", index); }

void write_field_index(const flow::StaggeredLayout& layout, const std::filesystem::path& folder, const std::vector<FieldRecord>& records) {
  if (rank_of(layout) != 0) return;
  std::vector<flow::CellFieldFile> files;
  for (std::size_t k = 0; k < records.size(); ++k) {
    flow::CellFieldFile file{field_file_name(k), records[k].time, {{"velocity", 3}, {"pressure", 1}, {"fluid_fraction", 1}, {"exchange_force", 3}}};
    if (records[k].with_averages) file.fields.insert(file.fields.end(), {{"mean_velocity", 3}, {"mean_pressure", 1}, {"mean_fluid_fraction", 1}});
    files.push_back(std::move(file));
  }
  write_text_atomically(folder / "fields.xdmf", flow::cell_fields_xdmf(layout, files, true));
}

void write_field_output(const CoupledSolver& solver, const flow::StaggeredLayout& layout, double fluid_density,
                        const TimeAverages* averages, const std::filesystem::path& folder, std::uint64_t fluid_step,
                        std::vector<FieldRecord>& records) {
  std::vector<flow::CellField> fields;
  fields.push_back(flow::face_mean_field(layout, solver.fluid().velocity(), "velocity"));
  fields.push_back(flow::cell_scalar_field(layout, solver.fluid().pressure(), "pressure", fluid_density));  // p' = ρ p_kinematic, Pa
  fields.push_back(flow::cell_scalar_field(layout, solver.fluid_fraction(), "fluid_fraction"));
  fields.push_back(exchange_force_density(solver, layout));
  const bool with_averages = averages && averages->count() > 0;
  if (with_averages)
    for (flow::CellField& field : averages->fields(fluid_density)) fields.push_back(std::move(field));
  flow::write_cell_field_file(layout, fields, folder / field_file_name(records.size()));
  records.push_back({fluid_step, solver.fluid().time(), with_averages});
  write_field_index(layout, folder, records);
  CLUMPFLOW_PETSC(MPI_Barrier(PetscObjectComm(reinterpret_cast<PetscObject>(layout.cell_dm()))));
}

}  // namespace clumpflow::unresolved::run
