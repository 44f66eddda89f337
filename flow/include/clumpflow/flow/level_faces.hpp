// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The faces of one level of the pressure multigrid (cell_multigrid.hpp), numbered two ways, for a face field
/// such as the coefficient ε of the variable-coefficient Poisson equation (face_coefficient_levels.hpp):
///  - owned: every face has one owner, the rank owning the cell above it (its low face); on a bounded axis the
///    closing face n belongs to the owner of cell n - 1. Numbered rank by rank in rank order, within a rank the faces
///    normal to x, then y, then z, x fastest in each block, so a distributed Vec of them needs no DM.
///  - box: the faces this rank's cells touch: normal to d, the indices [owned_begin(d), owned_end(d)] along d (the
///    low faces and the high faces of the last layer; index n is face 0 on a periodic axis) and the owned cells
///    across. Local, in the same block order; a face on a rank boundary is in the boxes of both ranks.
#include <petscsys.h>

#include <array>
#include <vector>

#include "clumpflow/flow/cell_multigrid.hpp"

namespace clumpflow::flow {

using FaceIndex = std::array<PetscInt, 3>;

/// A block of faces normal to one axis: index ranges [begin, begin + extent) per axis, x fastest.
struct FaceBlock {
  FaceIndex begin{};
  FaceIndex extent{};
  [[nodiscard]] PetscInt size() const { return extent[0] * extent[1] * extent[2]; }
  [[nodiscard]] PetscInt offset(const FaceIndex& face) const {
    return (face[0] - begin[0]) + extent[0] * ((face[1] - begin[1]) + extent[1] * (face[2] - begin[2]));
  }
};

class LevelFaces {
 public:
  LevelFaces(const CellLevel& level, const std::array<bool, 3>& periodic);

  /// This rank's owned faces normal to d, and how many it owns in all.
  [[nodiscard]] const FaceBlock& owned_block(int d) const { return owned_[static_cast<std::size_t>(d)]; }
  [[nodiscard]] PetscInt owned_count() const { return owned_count_; }
  /// Position of an owned face of this rank among its owned faces.
  [[nodiscard]] PetscInt owned_local(int d, const FaceIndex& face) const;
  /// Global owned-face number of any face of the level (index n along a periodic d is face 0).
  [[nodiscard]] PetscInt owned_global(int d, FaceIndex face) const;

  /// This rank's box faces normal to d, and how many there are in all.
  [[nodiscard]] const FaceBlock& box_block(int d) const { return box_[static_cast<std::size_t>(d)]; }
  [[nodiscard]] PetscInt box_count() const { return box_count_; }
  /// Position of a face of this rank's box in the box.
  [[nodiscard]] PetscInt box_local(int d, const FaceIndex& face) const;

 private:
  [[nodiscard]] int owner(int d, const FaceIndex& face) const;

  std::array<std::vector<PetscInt>, 3> range_starts_;  ///< the level's rank columns (CellLevel::range_starts)
  std::vector<int> rank_at_;                           ///< rank of each rank-grid position (CellLevel::rank_at)
  std::array<bool, 3> periodic_;
  std::array<FaceBlock, 3> owned_{}, box_{};
  PetscInt owned_count_ = 0, box_count_ = 0;
  std::vector<std::array<FaceBlock, 3>> rank_owned_;  ///< per rank, its owned blocks
  std::vector<PetscInt> rank_first_;                  ///< per rank, its first global owned-face number
};

/// The values of a face field on this rank's box of one level (read by the level's Poisson assembly).
class LevelFaceField {
 public:
  explicit LevelFaceField(const LevelFaces& faces) : faces_(&faces), values_(static_cast<std::size_t>(faces.box_count()), 1.0) {}
  [[nodiscard]] double at(int d, const FaceIndex& face) const { return values_[static_cast<std::size_t>(faces_->box_local(d, face))]; }
  [[nodiscard]] std::vector<double>& values() { return values_; }

 private:
  const LevelFaces* faces_;
  std::vector<double> values_;
};

}  // namespace clumpflow::flow
