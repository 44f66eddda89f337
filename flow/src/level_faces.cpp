// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/flow/level_faces.hpp"

#include <algorithm>

namespace clumpflow::flow {

namespace {

/// The rank column along one axis holding `cell` (a column of no cells shares its start with the next one).
std::size_t column_of(const std::vector<PetscInt>& starts, PetscInt cell) {
  return static_cast<std::size_t>(std::upper_bound(starts.begin(), starts.end() - 1, cell) - starts.begin()) - 1;
}

/// The faces normal to each axis of the rank at rank-grid position p: its owned faces, or with `box` its box.
std::array<FaceBlock, 3> blocks_of(const std::array<std::vector<PetscInt>, 3>& starts, const std::array<std::size_t, 3>& p,
                                   const std::array<bool, 3>& periodic, bool box) {
  bool has_cells = true;
  for (std::size_t a = 0; a < 3; ++a) has_cells = has_cells && starts[a][p[a] + 1] > starts[a][p[a]];
  std::array<FaceBlock, 3> blocks{};
  for (std::size_t d = 0; d < 3; ++d)
    for (std::size_t a = 0; a < 3; ++a) {
      const PetscInt begin = starts[a][p[a]], end = starts[a][p[a] + 1];
      blocks[d].begin[a] = begin;
      if (!has_cells) continue;
      const bool closing = !periodic[a] && end == starts[a].back();  // this rank owns the closing face of the axis
      blocks[d].extent[a] = end - begin + (a == d && (box || closing) ? 1 : 0);
    }
  return blocks;
}

PetscInt block_start(const std::array<FaceBlock, 3>& blocks, int d) {
  PetscInt start = 0;
  for (int e = 0; e < d; ++e) start += blocks[static_cast<std::size_t>(e)].size();
  return start;
}

}  // namespace

LevelFaces::LevelFaces(const CellLevel& level, const std::array<bool, 3>& periodic)
    : range_starts_(level.range_starts), rank_at_(level.rank_at), periodic_(periodic) {
  const std::size_t columns_x = range_starts_[0].size() - 1, columns_y = range_starts_[1].size() - 1;
  rank_owned_.resize(rank_at_.size());
  for (std::size_t position = 0; position < rank_at_.size(); ++position) {
    const std::array<std::size_t, 3> p = {position % columns_x, (position / columns_x) % columns_y, position / (columns_x * columns_y)};
    rank_owned_[static_cast<std::size_t>(rank_at_[position])] = blocks_of(range_starts_, p, periodic_, false);
  }
  rank_first_.assign(rank_at_.size(), 0);
  for (std::size_t rank = 1; rank < rank_at_.size(); ++rank) rank_first_[rank] = rank_first_[rank - 1] + block_start(rank_owned_[rank - 1], 3);
  std::array<std::size_t, 3> mine{};
  for (std::size_t a = 0; a < 3; ++a) mine[a] = static_cast<std::size_t>(level.my_position[a]);
  owned_ = rank_owned_[static_cast<std::size_t>(rank_at_[mine[0] + columns_x * (mine[1] + columns_y * mine[2])])];
  box_ = blocks_of(range_starts_, mine, periodic_, true);
  owned_count_ = block_start(owned_, 3);
  box_count_ = block_start(box_, 3);
}

PetscInt LevelFaces::owned_local(int d, const FaceIndex& face) const {
  return block_start(owned_, d) + owned_[static_cast<std::size_t>(d)].offset(face);
}

PetscInt LevelFaces::box_local(int d, const FaceIndex& face) const { return block_start(box_, d) + box_[static_cast<std::size_t>(d)].offset(face); }

int LevelFaces::owner(int d, const FaceIndex& face) const {
  FaceIndex cell = face;
  const auto a = static_cast<std::size_t>(d);
  if (cell[a] == range_starts_[a].back()) cell[a] -= 1;  // the closing face belongs to the owner of the last cell
  std::array<std::size_t, 3> p{};
  for (std::size_t b = 0; b < 3; ++b) p[b] = column_of(range_starts_[b], cell[b]);
  const std::size_t columns_x = range_starts_[0].size() - 1, columns_y = range_starts_[1].size() - 1;
  return rank_at_[p[0] + columns_x * (p[1] + columns_y * p[2])];
}

PetscInt LevelFaces::owned_global(int d, FaceIndex face) const {
  const auto a = static_cast<std::size_t>(d);
  if (periodic_[a] && face[a] == range_starts_[a].back()) face[a] = 0;  // face n of a periodic axis is face 0
  const auto rank = static_cast<std::size_t>(owner(d, face));
  return rank_first_[rank] + block_start(rank_owned_[rank], d) + rank_owned_[rank][a].offset(face);
}

}  // namespace clumpflow::flow
