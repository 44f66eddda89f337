// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/flow/face_coefficient_levels.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "clumpflow/core/petsc_check.hpp"
#include "clumpflow/flow/stag_arrays.hpp"

namespace clumpflow::flow {

namespace {

MPI_Comm comm_of(const StaggeredLayout& layout) { return PetscObjectComm(reinterpret_cast<PetscObject>(layout.cell_dm())); }

double width(const CellLevel& level, std::size_t a, PetscInt c) {
  return level.faces[a][static_cast<std::size_t>(c) + 1] - level.faces[a][static_cast<std::size_t>(c)];
}

/// Calls body(face) for every face of a block.
template <class Body>
void for_each_face(const FaceBlock& block, Body&& body) {
  for (PetscInt k = block.begin[2]; k < block.begin[2] + block.extent[2]; ++k)
    for (PetscInt j = block.begin[1]; j < block.begin[1] + block.extent[1]; ++j)
      for (PetscInt i = block.begin[0]; i < block.begin[0] + block.extent[0]; ++i) body(FaceIndex{i, j, k});
}

/// R: ε_F = Σ A_f ε_f / Σ A_f over the fine faces f lying on coarse face F (rows: the coarse owned faces).
Mat restriction_matrix(MPI_Comm comm, const CellLevel& fine, const LevelFaces& fine_faces, const CellLevel& coarse, const LevelFaces& coarse_faces) {
  Mat r = nullptr;
  CLUMPFLOW_PETSC(
      MatCreateAIJ(comm, coarse_faces.owned_count(), fine_faces.owned_count(), PETSC_DETERMINE, PETSC_DETERMINE, 4, nullptr, 4, nullptr, &r));
  for (int d = 0; d < 3; ++d)
    for_each_face(coarse_faces.owned_block(d), [&](const FaceIndex& face) {
      std::array<std::vector<PetscInt>, 3> children;  // per axis, the fine indices under the coarse face
      for (std::size_t a = 0; a < 3; ++a) {
        const bool coarsened = coarse.cells(static_cast<int>(a)) != fine.cells(static_cast<int>(a));
        if (!coarsened) {
          children[a] = {face[a]};
        } else if (static_cast<int>(a) == d) {
          children[a] = {std::min(2 * face[a], fine.cells(d))};  // coarse face I is fine face 2I, the closing one n
        } else {
          children[a] = {2 * face[a]};
          if (2 * face[a] + 1 < fine.cells(static_cast<int>(a))) children[a].push_back(2 * face[a] + 1);
        }
      }
      PetscInt columns[4];
      PetscScalar weights[4];
      PetscInt count = 0;
      double area_sum = 0.0;
      const auto b = static_cast<std::size_t>((d + 1) % 3), c = static_cast<std::size_t>((d + 2) % 3);
      for (const PetscInt k : children[2])
        for (const PetscInt j : children[1])
          for (const PetscInt i : children[0]) {
            const FaceIndex child = {i, j, k};
            columns[count] = fine_faces.owned_global(d, child);
            weights[count] = width(fine, b, child[b]) * width(fine, c, child[c]);  // A_f
            area_sum += weights[count++];
          }
      for (PetscInt n = 0; n < count; ++n) weights[n] /= area_sum;
      const PetscInt row = coarse_faces.owned_global(d, face);
      CLUMPFLOW_PETSC(MatSetValues(r, 1, &row, count, columns, weights, INSERT_VALUES));
    });
  CLUMPFLOW_PETSC(MatAssemblyBegin(r, MAT_FINAL_ASSEMBLY));
  CLUMPFLOW_PETSC(MatAssemblyEnd(r, MAT_FINAL_ASSEMBLY));
  return r;
}

const char* axis_name(int d) { return d == 0 ? "x" : d == 1 ? "y" : "z"; }

}  // namespace

FaceCoefficientLevels::FaceCoefficientLevels(const StaggeredLayout& layout, std::vector<CellLevel> levels, const PressureBoundaries& boundaries)
    : layout_(layout), levels_(std::move(levels)), boundaries_(boundaries) {
  const MPI_Comm comm = comm_of(layout_);
  faces_.reserve(levels_.size());  // the fields point into faces_
  for (const CellLevel& level : levels_) faces_.emplace_back(level, layout_.periodic_axes());
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    const LevelFaces& faces = faces_[l];
    fields_.emplace_back(faces);
    Vec owned = nullptr, box = nullptr;
    CLUMPFLOW_PETSC(VecCreateMPI(comm, faces.owned_count(), PETSC_DETERMINE, &owned));
    CLUMPFLOW_PETSC(VecCreateSeq(PETSC_COMM_SELF, faces.box_count(), &box));
    owned_.push_back(owned);
    boxes_.push_back(box);
    std::vector<PetscInt> sources(static_cast<std::size_t>(faces.box_count()));
    for (int d = 0; d < 3; ++d)
      for_each_face(faces.box_block(d), [&](const FaceIndex& face) {
        sources[static_cast<std::size_t>(faces.box_local(d, face))] = faces.owned_global(d, face);  // box slot <- its owned face
      });
    IS from = nullptr;
    VecScatter gather = nullptr;
    CLUMPFLOW_PETSC(ISCreateGeneral(PETSC_COMM_SELF, faces.box_count(), sources.data(), PETSC_COPY_VALUES, &from));
    CLUMPFLOW_PETSC(VecScatterCreate(owned, from, box, nullptr, &gather));
    CLUMPFLOW_PETSC(ISDestroy(&from));
    box_gathers_.push_back(gather);
    if (l > 0) restrictions_.push_back(restriction_matrix(comm, levels_[l - 1], faces_[l - 1], levels_[l], faces));
  }
}

FaceCoefficientLevels::~FaceCoefficientLevels() {
  for (Mat& r : restrictions_) MatDestroy(&r);
  for (VecScatter& s : box_gathers_) VecScatterDestroy(&s);
  for (Vec& v : owned_) VecDestroy(&v);
  for (Vec& v : boxes_) VecDestroy(&v);
}

void FaceCoefficientLevels::read_fine(Vec face_coefficient) {
  const CellLevel& fine = levels_[0];
  const LevelFaces& faces = faces_[0];
  PetscInt refused = 0;
  std::array<double, 5> first{};  // axis, face index, value of the first refused face
  {
    const StagArrayRead epsilon(layout_.face_dm(), face_coefficient);
    PetscScalar* owned = nullptr;
    CLUMPFLOW_PETSC(VecGetArray(owned_[0], &owned));
    for (int d = 0; d < 3; ++d)
      for_each_face(faces.owned_block(d), [&](const FaceIndex& face) {
        const PetscInt along = face[static_cast<std::size_t>(d)];
        const bool boundary = !layout_.periodic(d) && (along == 0 || along == fine.cells(d));
        const PetscInt local = faces.owned_local(d, face);
        if (boundary && boundaries_.face[static_cast<std::size_t>(d)][along == 0 ? 0 : 1] == PressureBoundary::neumann) {
          owned[local] = 1.0;  // no flux through the face: ε is not read
          return;
        }
        const double value = epsilon.get()[face[2]][face[1]][face[0]][layout_.face_slot(d)];
        if (!(std::isfinite(value) && value > 0.0) && refused++ == 0)
          first = {static_cast<double>(d), static_cast<double>(face[0]), static_cast<double>(face[1]), static_cast<double>(face[2]), value};
        owned[local] = value;
      });
    CLUMPFLOW_PETSC(VecRestoreArray(owned_[0], &owned));
  }
  const MPI_Comm comm = comm_of(layout_);
  PetscInt total = 0;
  MPI_Allreduce(&refused, &total, 1, MPIU_INT, MPI_SUM, comm);
  if (total == 0) return;
  int rank = 0, size = 1, reporter = 0;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const int candidate = refused > 0 ? rank : size;
  MPI_Allreduce(&candidate, &reporter, 1, MPI_INT, MPI_MIN, comm);  // the lowest rank holding a refused face names it
  MPI_Bcast(first.data(), 5, MPI_DOUBLE, reporter, comm);
  throw std::invalid_argument(fmt::format("pressure Poisson: the face coefficient must be finite and > 0 on every interior and Dirichlet boundary "
                                          "face; {} face(s) are not, the first the face normal to {} at ({}, {}, {}): {}",
                                          total, axis_name(static_cast<int>(first[0])), first[1], first[2], first[3], first[4]));
}

void FaceCoefficientLevels::update(Vec face_coefficient) {
  read_fine(face_coefficient);
  for (std::size_t l = 1; l < levels_.size(); ++l) CLUMPFLOW_PETSC(MatMult(restrictions_[l - 1], owned_[l - 1], owned_[l]));
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    CLUMPFLOW_PETSC(VecScatterBegin(box_gathers_[l], owned_[l], boxes_[l], INSERT_VALUES, SCATTER_FORWARD));
    CLUMPFLOW_PETSC(VecScatterEnd(box_gathers_[l], owned_[l], boxes_[l], INSERT_VALUES, SCATTER_FORWARD));
    const PetscScalar* box = nullptr;
    CLUMPFLOW_PETSC(VecGetArrayRead(boxes_[l], &box));
    std::copy(box, box + faces_[l].box_count(), fields_[l].values().begin());
    CLUMPFLOW_PETSC(VecRestoreArrayRead(boxes_[l], &box));
  }
}

}  // namespace clumpflow::flow
