// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/flow/field_output.hpp"

#include <fmt/format.h>
#include <petscdmda.h>
#include <petscviewerhdf5.h>

#include "clumpflow/core/atomic_file.hpp"
#include "clumpflow/core/petsc_check.hpp"
#include "clumpflow/flow/stag_arrays.hpp"

namespace clumpflow::flow {
namespace {

/// A DMDA of cell centres with the cell DM's decomposition, `dof` values per cell.
DM make_cell_da(const StaggeredLayout& layout, PetscInt dof) {
  PetscInt ranks[3];
  const PetscInt* ranges[3];
  CLUMPFLOW_PETSC(DMStagGetNumRanks(layout.cell_dm(), &ranks[0], &ranks[1], &ranks[2]));
  CLUMPFLOW_PETSC(DMStagGetOwnershipRanges(layout.cell_dm(), &ranges[0], &ranges[1], &ranges[2]));
  DM da = nullptr;
  CLUMPFLOW_PETSC(DMDACreate3d(PetscObjectComm(reinterpret_cast<PetscObject>(layout.cell_dm())), DM_BOUNDARY_NONE, DM_BOUNDARY_NONE,
                               DM_BOUNDARY_NONE, DMDA_STENCIL_STAR, layout.cells(0), layout.cells(1), layout.cells(2), ranks[0], ranks[1],
                               ranks[2], dof, 0, ranges[0], ranges[1], ranges[2], &da));
  CLUMPFLOW_PETSC(DMSetUp(da));
  return da;
}

/// The face coordinates of one axis as a Vec held on rank 0, named for the HDF5 dataset.
void view_axis(const StaggeredLayout& layout, int a, const char* name, PetscViewer viewer) {
  const auto& faces = layout.axis(a).faces;
  MPI_Comm comm = PetscObjectComm(reinterpret_cast<PetscObject>(layout.cell_dm()));
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  Vec v = nullptr;
  const auto n = static_cast<PetscInt>(faces.size());
  CLUMPFLOW_PETSC(VecCreateMPI(comm, rank == 0 ? n : 0, n, &v));
  if (rank == 0) {
    PetscScalar* array = nullptr;
    CLUMPFLOW_PETSC(VecGetArray(v, &array));
    for (PetscInt i = 0; i < n; ++i) array[i] = faces[static_cast<std::size_t>(i)];
    CLUMPFLOW_PETSC(VecRestoreArray(v, &array));
  }
  CLUMPFLOW_PETSC(PetscObjectSetName(reinterpret_cast<PetscObject>(v), name));
  CLUMPFLOW_PETSC(VecView(v, viewer));
  CLUMPFLOW_PETSC(VecDestroy(&v));
}

std::string xdmf_text(const StaggeredLayout& layout, const std::string& h5_name, double time) {
  const auto nx = layout.cells(0), ny = layout.cells(1), nz = layout.cells(2);
  auto item = [&](const std::string& dims, const std::string& dataset) {
    return fmt::format("        <DataItem Dimensions=\"{}\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">{}:/{}</DataItem>\n", dims, h5_name,
                       dataset);
  };
  std::string text = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n    <Grid Name=\"flow\" GridType=\"Uniform\">\n";
  text += fmt::format("      <Time Value=\"{:.10g}\"/>\n", time);
  text += fmt::format("      <Topology TopologyType=\"3DRectMesh\" Dimensions=\"{} {} {}\"/>\n", nz + 1, ny + 1, nx + 1);
  text += "      <Geometry GeometryType=\"VXVYVZ\">\n";
  text += item(std::to_string(nx + 1), "x_faces") + item(std::to_string(ny + 1), "y_faces") + item(std::to_string(nz + 1), "z_faces");
  text += "      </Geometry>\n      <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Cell\">\n";
  text += item(fmt::format("{} {} {} 3", nz, ny, nx), "velocity");
  text += "      </Attribute>\n      <Attribute Name=\"pressure\" AttributeType=\"Scalar\" Center=\"Cell\">\n";
  text += item(fmt::format("{} {} {}", nz, ny, nx), "pressure");
  text += "      </Attribute>\n    </Grid>\n  </Domain>\n</Xdmf>\n";
  return text;
}

}  // namespace

void write_cell_fields(const StaggeredLayout& layout, Vec velocity, Vec pressure, const std::filesystem::path& directory,
                       const std::string& stem, double time) {
  DM vector_da = make_cell_da(layout, 3), scalar_da = make_cell_da(layout, 1);
  Vec cell_velocity = nullptr, cell_pressure = nullptr;
  CLUMPFLOW_PETSC(DMCreateGlobalVector(vector_da, &cell_velocity));
  CLUMPFLOW_PETSC(DMCreateGlobalVector(scalar_da, &cell_pressure));
  const auto& owned = layout.owned();
  {
    const StagArrayRead faces(layout.face_dm(), velocity);
    const StagArrayRead cells(layout.cell_dm(), pressure);
    PetscScalar**** u = nullptr;
    PetscScalar*** p = nullptr;
    CLUMPFLOW_PETSC(DMDAVecGetArrayDOF(vector_da, cell_velocity, &u));
    CLUMPFLOW_PETSC(DMDAVecGetArray(scalar_da, cell_pressure, &p));
    const auto f = faces.get();
    for (PetscInt k = owned.begin[2]; k < owned.begin[2] + owned.count[2]; ++k)
      for (PetscInt j = owned.begin[1]; j < owned.begin[1] + owned.count[1]; ++j)
        for (PetscInt i = owned.begin[0]; i < owned.begin[0] + owned.count[0]; ++i) {
          u[k][j][i][0] = 0.5 * (f[k][j][i][layout.face_slot(0)] + f[k][j][i + 1][layout.face_slot(0)]);
          u[k][j][i][1] = 0.5 * (f[k][j][i][layout.face_slot(1)] + f[k][j + 1][i][layout.face_slot(1)]);
          u[k][j][i][2] = 0.5 * (f[k][j][i][layout.face_slot(2)] + f[k + 1][j][i][layout.face_slot(2)]);
          p[k][j][i] = cells.get()[k][j][i][layout.cell_slot()];
        }
    CLUMPFLOW_PETSC(DMDAVecRestoreArrayDOF(vector_da, cell_velocity, &u));
    CLUMPFLOW_PETSC(DMDAVecRestoreArray(scalar_da, cell_pressure, &p));
  }
  MPI_Comm comm = PetscObjectComm(reinterpret_cast<PetscObject>(layout.cell_dm()));
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const auto final_h5 = directory / (stem + ".h5");
  const auto temporary_h5 = directory / (stem + ".h5.tmp");
  PetscViewer viewer = nullptr;
  CLUMPFLOW_PETSC(PetscViewerHDF5Open(comm, temporary_h5.c_str(), FILE_MODE_WRITE, &viewer));
  CLUMPFLOW_PETSC(PetscObjectSetName(reinterpret_cast<PetscObject>(cell_velocity), "velocity"));
  CLUMPFLOW_PETSC(PetscObjectSetName(reinterpret_cast<PetscObject>(cell_pressure), "pressure"));
  CLUMPFLOW_PETSC(VecView(cell_velocity, viewer));
  CLUMPFLOW_PETSC(VecView(cell_pressure, viewer));
  view_axis(layout, 0, "x_faces", viewer);
  view_axis(layout, 1, "y_faces", viewer);
  view_axis(layout, 2, "z_faces", viewer);
  CLUMPFLOW_PETSC(PetscViewerDestroy(&viewer));
  CLUMPFLOW_PETSC(VecDestroy(&cell_velocity));
  CLUMPFLOW_PETSC(VecDestroy(&cell_pressure));
  CLUMPFLOW_PETSC(DMDestroy(&vector_da));
  CLUMPFLOW_PETSC(DMDestroy(&scalar_da));
  if (rank == 0) {
    std::filesystem::rename(temporary_h5, final_h5);
    write_text_atomically(directory / (stem + ".xdmf"), xdmf_text(layout, final_h5.filename().string(), time));
  }
  CLUMPFLOW_PETSC(MPI_Barrier(comm));
}

}  // namespace clumpflow::flow
