// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/flow/cell_coarsening.hpp"

namespace clumpflow::flow {

std::vector<double> coarsen_faces(const std::vector<double>& fine_faces) {
  std::vector<double> coarse;
  const std::size_t fine_cells = fine_faces.size() - 1;
  for (std::size_t face = 0; face < fine_cells; face += 2) coarse.push_back(fine_faces[face]);
  coarse.push_back(fine_faces.back());
  return coarse;
}

std::vector<LinearWeights> prolongation_weights(const std::vector<double>& fine_faces, const std::vector<double>& coarse_faces,
                                                bool periodic) {
  const std::size_t fine_cells = fine_faces.size() - 1, coarse_cells = coarse_faces.size() - 1;
  const double period = fine_faces.back() - fine_faces.front();
  const auto coarse_centre = [&](std::size_t cell) { return 0.5 * (coarse_faces[cell] + coarse_faces[cell + 1]); };
  std::vector<LinearWeights> weights(fine_cells);
  for (std::size_t fine = 0; fine < fine_cells; ++fine) {
    const double x = 0.5 * (fine_faces[fine] + fine_faces[fine + 1]);
    const std::size_t parent = parent_cell(fine);
    const double centre = coarse_centre(parent);
    LinearWeights& w = weights[fine];
    w.coarse_cell = {parent, parent};
    w.weight = {1.0, 0.0};
    const bool below = x < centre;
    if (x == centre || coarse_cells == 1) continue;  // a coarse cell with one child, or nothing to interpolate from
    const bool at_end = below ? parent == 0 : parent + 1 == coarse_cells;
    if (at_end && !periodic) continue;  // constant beyond the outermost coarse centre
    std::size_t other = below ? parent - 1 : parent + 1;
    double other_centre = 0.0;
    if (at_end) {  // periodic image across the end
      other = below ? coarse_cells - 1 : 0;
      other_centre = coarse_centre(other) + (below ? -period : period);
    } else {
      other_centre = coarse_centre(other);
    }
    const double t = (x - centre) / (other_centre - centre);  // linear interpolation between the two centres
    w.coarse_cell[1] = other;
    w.weight = {1.0 - t, t};
  }
  return weights;
}

}  // namespace clumpflow::flow
