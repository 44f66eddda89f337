#include "clumpflow/ibm/run_guards.hpp"

#include <fmt/format.h>

#include <cmath>

#include "clumpflow/ibm/face_loops.hpp"
#include "clumpflow/ibm/petsc_check.hpp"
#include "clumpflow/ibm/stag_arrays.hpp"

namespace clumpflow::ibm {
namespace {

double face_coordinate(const StaggeredLayout& layout, int face_axis, int a, PetscInt index) {
  const auto& axis = layout.axis(a);
  return a == face_axis ? axis.faces[static_cast<std::size_t>(index)] : axis.centre(static_cast<std::size_t>(index));
}

}  // namespace

std::optional<std::string> locate_non_finite_velocity(const StaggeredLayout& layout, Vec velocity, double largest_speed) {
  if (std::isfinite(largest_speed)) return std::nullopt;
  std::string where;
  {
    const StagArrayRead array(layout.face_dm(), velocity);
    const char* names[3] = {"u", "v", "w"};
    for (int d = 0; d < 3 && where.empty(); ++d) {
      for_each_owned_face(layout, d, [&](const Index3& f) {
        if (!where.empty() || std::isfinite(array.get()[f[2]][f[1]][f[0]][layout.face_slot(d)])) return;
        where = fmt::format("{} at ({:.4g}, {:.4g}, {:.4g})", names[d], face_coordinate(layout, d, 0, f[0]), face_coordinate(layout, d, 1, f[1]),
                            face_coordinate(layout, d, 2, f[2]));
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
  char buffer[256] = {};
  if (rank == first) std::snprintf(buffer, sizeof buffer, "%s", where.c_str());
  CLUMPFLOW_PETSC(MPI_Bcast(buffer, sizeof buffer, MPI_CHAR, first < size ? first : 0, comm));
  return std::string(buffer[0] ? buffer : "somewhere (not located)");
}

double cfl_bound(const StaggeredLayout& layout, double largest_speed, double dt) {
  return largest_speed * dt / layout.smallest_cell_width();
}

}  // namespace clumpflow::ibm
