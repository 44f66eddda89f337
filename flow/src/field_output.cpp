// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/flow/field_output.hpp"

#include <fmt/format.h>
#include <petscdmda.h>
#include <petscviewerhdf5.h>

#include <set>
#include <stdexcept>

#include "clumpflow/core/atomic_file.hpp"
#include "clumpflow/core/petsc_check.hpp"
#include "clumpflow/flow/face_loops.hpp"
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

std::size_t owned_cell_count(const StaggeredLayout& layout) {
  const auto& o = layout.owned();
  return static_cast<std::size_t>(o.count[0] * o.count[1] * o.count[2]);
}

/// Position of cell c in the owned-cell order i + n_i (j + n_j k).
std::size_t owned_position(const StaggeredLayout& layout, const Index3& c) {
  const auto& o = layout.owned();
  return static_cast<std::size_t>((c[0] - o.begin[0]) + o.count[0] * ((c[1] - o.begin[1]) + o.count[1] * (c[2] - o.begin[2])));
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

/// One field through a DMDA vector of its dof, into the open viewer.
void view_field(const StaggeredLayout& layout, const CellField& field, PetscViewer viewer) {
  if (field.components != 1 && field.components != 3) throw std::invalid_argument("cell field '" + field.name + "': 1 or 3 components");
  const std::size_t dof = static_cast<std::size_t>(field.components);
  if (field.values.size() != dof * owned_cell_count(layout))
    throw std::invalid_argument(fmt::format("cell field '{}': {} values for {} owned cells of {} components", field.name, field.values.size(),
                                            owned_cell_count(layout), dof));
  DM da = make_cell_da(layout, field.components);
  Vec v = nullptr;
  CLUMPFLOW_PETSC(DMCreateGlobalVector(da, &v));
  {
    PetscScalar**** array = nullptr;
    CLUMPFLOW_PETSC(DMDAVecGetArrayDOF(da, v, &array));
    for_each_owned_cell(layout, [&](const Index3& c) {
      const std::size_t at = dof * owned_position(layout, c);
      for (std::size_t q = 0; q < dof; ++q) array[c[2]][c[1]][c[0]][q] = field.values[at + q];
    });
    CLUMPFLOW_PETSC(DMDAVecRestoreArrayDOF(da, v, &array));
  }
  CLUMPFLOW_PETSC(PetscObjectSetName(reinterpret_cast<PetscObject>(v), field.name.c_str()));
  CLUMPFLOW_PETSC(VecView(v, viewer));
  CLUMPFLOW_PETSC(VecDestroy(&v));
  CLUMPFLOW_PETSC(DMDestroy(&da));
}

std::string grid_text(const StaggeredLayout& layout, const CellFieldFile& file, const std::string& name, const std::string& indent) {
  const auto nx = layout.cells(0), ny = layout.cells(1), nz = layout.cells(2);
  auto item = [&](const std::string& dims, const std::string& dataset) {
    return fmt::format("{}    <DataItem Dimensions=\"{}\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">{}:/{}</DataItem>\n", indent, dims,
                       file.file_name, dataset);
  };
  std::string text = fmt::format("{}<Grid Name=\"{}\" GridType=\"Uniform\">\n", indent, name);
  text += fmt::format("{}  <Time Value=\"{:.10g}\"/>\n", indent, file.time);
  text += fmt::format("{}  <Topology TopologyType=\"3DRectMesh\" Dimensions=\"{} {} {}\"/>\n", indent, nz + 1, ny + 1, nx + 1);
  text += indent + "  <Geometry GeometryType=\"VXVYVZ\">\n";
  text += item(std::to_string(nx + 1), "x_faces") + item(std::to_string(ny + 1), "y_faces") + item(std::to_string(nz + 1), "z_faces");
  text += indent + "  </Geometry>\n";
  for (const auto& [field, components] : file.fields) {
    text += fmt::format("{}  <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Cell\">\n", indent, field, components == 3 ? "Vector" : "Scalar");
    text += item(components == 3 ? fmt::format("{} {} {} 3", nz, ny, nx) : fmt::format("{} {} {}", nz, ny, nx), field);
    text += indent + "  </Attribute>\n";
  }
  text += indent + "</Grid>\n";
  return text;
}

}  // namespace

CellField face_mean_field(const StaggeredLayout& layout, Vec faces, std::string name) {
  CellField field{std::move(name), 3, std::vector<double>(3 * owned_cell_count(layout))};
  const StagArrayRead array(layout.face_dm(), faces);
  const auto f = array.get();
  for_each_owned_cell(layout, [&](const Index3& c) {
    double* out = &field.values[3 * owned_position(layout, c)];
    const auto [i, j, k] = c;
    out[0] = 0.5 * (f[k][j][i][layout.face_slot(0)] + f[k][j][i + 1][layout.face_slot(0)]);
    out[1] = 0.5 * (f[k][j][i][layout.face_slot(1)] + f[k][j + 1][i][layout.face_slot(1)]);
    out[2] = 0.5 * (f[k][j][i][layout.face_slot(2)] + f[k + 1][j][i][layout.face_slot(2)]);
  });
  return field;
}

CellField cell_scalar_field(const StaggeredLayout& layout, Vec cells, std::string name, double scale) {
  CellField field{std::move(name), 1, std::vector<double>(owned_cell_count(layout))};
  const StagArrayRead array(layout.cell_dm(), cells);
  for_each_owned_cell(layout, [&](const Index3& c) {
    field.values[owned_position(layout, c)] = scale * array.get()[c[2]][c[1]][c[0]][layout.cell_slot()];
  });
  return field;
}

void write_cell_field_file(const StaggeredLayout& layout, std::span<const CellField> fields, const std::filesystem::path& path) {
  std::set<std::string> names = {"x_faces", "y_faces", "z_faces"};
  for (const CellField& field : fields)
    if (!names.insert(field.name).second) throw std::invalid_argument("cell field '" + field.name + "' named twice or as a face axis");
  MPI_Comm comm = PetscObjectComm(reinterpret_cast<PetscObject>(layout.cell_dm()));
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const auto temporary = std::filesystem::path(path.string() + ".tmp");
  PetscViewer viewer = nullptr;
  CLUMPFLOW_PETSC(PetscViewerHDF5Open(comm, temporary.c_str(), FILE_MODE_WRITE, &viewer));
  for (const CellField& field : fields) view_field(layout, field, viewer);
  view_axis(layout, 0, "x_faces", viewer);
  view_axis(layout, 1, "y_faces", viewer);
  view_axis(layout, 2, "z_faces", viewer);
  CLUMPFLOW_PETSC(PetscViewerDestroy(&viewer));
  if (rank == 0) std::filesystem::rename(temporary, path);
  CLUMPFLOW_PETSC(MPI_Barrier(comm));
}

std::string cell_fields_xdmf(const StaggeredLayout& layout, std::span<const CellFieldFile> files, bool temporal) {
  std::string text = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n";
  if (!temporal && files.size() == 1) {
    text += grid_text(layout, files.front(), "flow", "    ");
  } else {
    text += "    <Grid Name=\"flow\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < files.size(); ++k) text += grid_text(layout, files[k], fmt::format("flow_{:06d}", k), "      ");
    text += "    </Grid>\n";
  }
  text += "  </Domain>\n</Xdmf>\n";
  return text;
}

void write_cell_fields(const StaggeredLayout& layout, Vec velocity, Vec pressure, const std::filesystem::path& directory,
                       const std::string& stem, double time) {
  const std::vector<CellField> fields = {face_mean_field(layout, velocity, "velocity"), cell_scalar_field(layout, pressure, "pressure")};
  const auto h5 = directory / (stem + ".h5");
  write_cell_field_file(layout, fields, h5);
  int rank = 0;
  MPI_Comm_rank(PetscObjectComm(reinterpret_cast<PetscObject>(layout.cell_dm())), &rank);
  if (rank == 0) {
    const CellFieldFile file{h5.filename().string(), time, {{"velocity", 3}, {"pressure", 1}}};
    write_text_atomically(directory / (stem + ".xdmf"), cell_fields_xdmf(layout, std::span(&file, 1), false));
  }
  CLUMPFLOW_PETSC(MPI_Barrier(PetscObjectComm(reinterpret_cast<PetscObject>(layout.cell_dm()))));
}

}  // namespace clumpflow::flow
