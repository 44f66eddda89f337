// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/flow/run_guards.hpp"

#include <fmt/format.h>

#include <cmath>

#include "clumpflow/flow/face_loops.hpp"
#include "clumpflow/core/petsc_check.hpp"
#include "clumpflow/flow/stag_arrays.hpp"

namespace clumpflow::flow {
namespace {

double face_coordinate(const StaggeredLayout& layout, int face_axis, int a, PetscInt index) {
  const auto& axis = layout.axis(a);
  return a == face_axis ? axis.faces[static_cast<std::size_t>(index)] : axis.centre(static_cast<std::size_t>(index));
}

std::string face_description(const StaggeredLayout& layout, int d, const Index3& f) {
  static const char* names[3] = {"u", "v", "w"};
  return fmt::format("{} at ({:.4g}, {:.4g}, {:.4g})", names[d], face_coordinate(layout, d, 0, f[0]), face_coordinate(layout, d, 1, f[1]),
                     face_coordinate(layout, d, 2, f[2]));
}

/// `text` as found on rank `from`, on every rank.
std::string broadcast_text(MPI_Comm comm, int from, const std::string& text) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  char buffer[256] = {};
  if (rank == from) std::snprintf(buffer, sizeof buffer, "%s", text.c_str());
  CLUMPFLOW_PETSC(MPI_Bcast(buffer, sizeof buffer, MPI_CHAR, from, comm));
  return buffer;
}

}  // namespace

std::optional<std::string> locate_non_finite_velocity(const StaggeredLayout& layout, Vec velocity, double largest_speed) {
  if (std::isfinite(largest_speed)) return std::nullopt;
  std::string where;
  {
    const StagArrayRead array(layout.face_dm(), velocity);
    for (int d = 0; d < 3 && where.empty(); ++d) {
      for_each_owned_face(layout, d, [&](const Index3& f) {
        if (!where.empty() || std::isfinite(array.get()[f[2]][f[1]][f[0]][layout.face_slot(d)])) return;
        where = face_description(layout, d, f);
      });
    }
  }
  MPI_Comm comm = PetscObjectComm(reinterpret_cast<PetscObject>(velocity));
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  // the lowest rank that found one reports it
  int mine = where.empty() ? size : rank, first = size;
  CLUMPFLOW_PETSC(MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm));
  const std::string found = broadcast_text(comm, first < size ? first : 0, where);
  return found.empty() ? "somewhere (not located)" : found;
}

std::string locate_fastest_velocity(const StaggeredLayout& layout, Vec velocity) {
  struct {
    double speed;
    int rank;
  } mine{-1.0, 0}, fastest{};
  std::string where;
  MPI_Comm comm = PetscObjectComm(reinterpret_cast<PetscObject>(velocity));
  MPI_Comm_rank(comm, &mine.rank);
  {
    const StagArrayRead array(layout.face_dm(), velocity);
    for (int d = 0; d < 3; ++d) {
      for_each_owned_face(layout, d, [&](const Index3& f) {
        const double value = array.get()[f[2]][f[1]][f[0]][layout.face_slot(d)];
        if (std::abs(value) <= mine.speed) return;
        mine.speed = std::abs(value);
        where = fmt::format("{:.4g}, {}", value, face_description(layout, d, f));
      });
    }
  }
  CLUMPFLOW_PETSC(MPI_Allreduce(&mine, &fastest, 1, MPI_DOUBLE_INT, MPI_MAXLOC, comm));
  return broadcast_text(comm, fastest.rank, where);
}

double cfl_bound(const StaggeredLayout& layout, double largest_speed, double dt) {
  return largest_speed * dt / layout.smallest_cell_width();
}

}  // namespace clumpflow::flow
