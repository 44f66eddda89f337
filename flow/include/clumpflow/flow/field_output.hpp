// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Flow fields for ParaView: named cell-centred fields (scalars and 3-vectors) in one HDF5 file written by
/// PETSc's HDF5 viewer on a DMDA with the cell DM's decomposition (datasets /<name> [nz][ny][nx] or [nz][ny][nx][3],
/// face coordinates /x_faces, /y_faces, /z_faces), and XDMF text describing one such file, or a time series of them,
/// as a 3DRectMesh (stretched axes, VXVYVZ geometry) with cell-centred data. Files appear atomically (temporary
/// name, then rename). write_cell_fields is the velocity-and-pressure pair of a resolved run; the unresolved run adds
/// the fluid fraction, the exchange force and time averages through the same CellField list.
#include <petscvec.h>

#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::flow {

/// One cell-centred field of this rank: its owned cells in the order i + n_i (j + n_j k) from the rank's first
/// cell, `components` values per cell (1: a scalar, 3: a vector, components interleaved).
struct CellField {
  std::string name;  ///< the HDF5 dataset and the XDMF attribute
  int components = 1;
  std::vector<double> values;
};

/// The mean of each cell's two faces, per component, of a face-DM vector (the velocity at the cell centres; a face
/// force shared out half to each of its two cells, so its sum over the cells is its sum over the faces when the
/// boundary faces hold none). Collective only in the sense that every rank fills its own cells.
[[nodiscard]] CellField face_mean_field(const StaggeredLayout& layout, Vec faces, std::string name);

/// A cell-DM vector times `scale`, as a scalar field.
[[nodiscard]] CellField cell_scalar_field(const StaggeredLayout& layout, Vec cells, std::string name, double scale = 1.0);

/// Writes `fields` and the face coordinates into the HDF5 file `path` (temporary "<path>.tmp", then renamed by
/// rank 0). Field names must be unique and differ from x_faces, y_faces, z_faces (std::invalid_argument). Collective.
void write_cell_field_file(const StaggeredLayout& layout, std::span<const CellField> fields, const std::filesystem::path& path);

/// One written field file, as the XDMF text names it.
struct CellFieldFile {
  std::string file_name;  ///< relative to the XDMF file
  double time = 0.0;
  std::vector<std::pair<std::string, int>> fields;  ///< name and components of each dataset
};

/// XDMF 3 text of the files: one Uniform grid "flow" for a lone file unless `temporal` is set, else a Temporal
/// collection "flow" of one grid per file (a time series for ParaView).
[[nodiscard]] std::string cell_fields_xdmf(const StaggeredLayout& layout, std::span<const CellFieldFile> files, bool temporal);

/// Writes <directory>/<stem>.h5 with the velocity (face_mean_field) and the pressure, and <directory>/<stem>.xdmf
/// (collective).
void write_cell_fields(const StaggeredLayout& layout, Vec velocity, Vec pressure, const std::filesystem::path& directory,
                       const std::string& stem, double time);

}  // namespace clumpflow::flow
