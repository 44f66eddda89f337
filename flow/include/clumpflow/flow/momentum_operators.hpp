// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The momentum terms on the MAC grid, second order on stretched grids (finite volumes on the
/// staggered control volume of each face; Harlow & Welch 1965, as in PetIBM):
///   viscous  L u  : three-point second differences 2[(u+ - u)/d+ - (u - u-)/d-]/(d+ + d-) per axis (as PetIBM),
///             first order in truncation where the spacing changes, second order on uniform cells; free-slip
///             walls by a mirror ghost (zero normal derivative);
///   convective N(u) = div(u u) in divergence form, central, velocities interpolated linearly to the
///             control-volume faces (zero flux through walls, where the normal velocity is 0).
/// Boundary faces (normal velocity on the domain boundary) are prescribed: L and N are not applied there.
/// Tangential velocities: zero gradient (mirror ghost) at walls and the outflow, zero (antisymmetric ghost)
/// at the inflow (flow_boundaries.hpp).
#include <petscdmstag.h>
#include <petscmat.h>

#include "clumpflow/flow/flow_boundaries.hpp"
#include "clumpflow/flow/staggered_layout.hpp"

namespace clumpflow::flow {

/// Assembles A = I - alpha L on the face DM (identity rows at boundary faces).
[[nodiscard]] Mat assemble_helmholtz(const StaggeredLayout& layout, double alpha, const FlowBoundaries& boundaries = {});

/// result = N(velocity) at interior faces, 0 at boundary faces.
void convective_term(const StaggeredLayout& layout, Vec velocity, Vec result, const FlowBoundaries& boundaries = {});

}  // namespace clumpflow::flow
