// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The flow field of a resolved run for ParaView: velocity (interpolated to cell centres, the mean of
/// the two faces) and pressure at cell centres in one HDF5 file written by PETSc's HDF5 viewer (datasets
/// /velocity [nz][ny][nx][3], /pressure [nz][ny][nx], face coordinates /x_faces, /y_faces, /z_faces), and
/// an XDMF file describing it as a 3DRectMesh (stretched axes, VXVYVZ geometry) with cell-centred data.
/// Both files appear atomically (temporary name, then rename).
#include <petscvec.h>

#include <filesystem>
#include <string>

#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::flow {

/// Writes <directory>/<stem>.h5 and <directory>/<stem>.xdmf (collective).
void write_cell_fields(const StaggeredLayout& layout, Vec velocity, Vec pressure, const std::filesystem::path& directory,
                       const std::string& stem, double time);

}  // namespace clumpflow::flow
