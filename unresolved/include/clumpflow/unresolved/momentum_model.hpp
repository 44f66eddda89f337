// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief The two forms of the volume-averaged momentum equation (Zhou, Kuang, Chu & Yu, J. Fluid Mech. 661, 2010,
/// 482, sets II and I; docs/unresolved.md):
///   A  ∂(ε u)/∂t + ∇·(ε u u) = −ε ∇p/ρ + ∇·(ε τ)/ρ + ε g − F/ρ,  the particle feels the drag f_d and −V_p ∇p
///      (Lohse & Palzer 2019, Eq. 5; CFDEMcoupling's model A)
///   B  the same with −∇p/ρ, and the particle feels f_d / ε (the drag then carries the pressure gradient's share)
/// Both with buoyancy −ρ V_p g on the particle and the pressure measured from the fluid's hydrostatic p = ρ g·x.
namespace clumpflow::unresolved {

enum class MomentumModel { A, B };

}  // namespace clumpflow::unresolved
