// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The volume each sphere of a clump displaces in the fluid-fraction field (docs/unresolved.md, "Fluid
/// fraction"): its unshared volume U_i (geometry/free_volume.hpp: the part in no other sphere of the clump) scaled so
/// that the spheres together displace the clump's volume V (geometry/mass_properties.hpp):
///   V_i = U_i V / Σ_j U_j,
/// i.e. the lenses two or more spheres share are shared out in proportion to the unshared parts. Σ U_j alone would
/// miss the lenses, Σ of the ball volumes would count them twice; this keeps Σ (1 − ε) V_cell = Σ V_clump.
#include <vector>

#include "clumpflow/geometry/clump.hpp"

namespace clumpflow::unresolved {

/// V_i of every sphere, m^3, in clump order. A sphere wholly inside others (U_i = 0) displaces nothing.
[[nodiscard]] std::vector<double> displaced_volumes(const geometry::Clump& clump);

}  // namespace clumpflow::unresolved
