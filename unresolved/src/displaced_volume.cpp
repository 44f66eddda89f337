// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/unresolved/displaced_volume.hpp"

#include <numeric>

#include "clumpflow/geometry/free_volume.hpp"
#include "clumpflow/geometry/mass_properties.hpp"

namespace clumpflow::unresolved {

std::vector<double> displaced_volumes(const geometry::Clump& clump) {
  std::vector<double> volumes = geometry::unshared_volumes(clump);
  const double unshared = std::accumulate(volumes.begin(), volumes.end(), 0.0);
  const double scale = geometry::compute_mass_properties(clump).volume / unshared;  // V / Σ U_j
  for (double& v : volumes) v *= scale;
  return volumes;
}

}  // namespace clumpflow::unresolved
