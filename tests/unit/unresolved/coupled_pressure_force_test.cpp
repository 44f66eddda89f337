// SPDX-License-Identifier: BSD-3-Clause
// Model A's pressure force on the particles is the transpose of the fluid's share of the pressure gradient: with a
// pressure p' = ρ c z (uniform gradient) and the fluid at rest, the particles' fluid forces less their buoyancy add up
// to −ρ c Σ_f (1 − ε_f) ΔV_f over the interior z faces, so that with the fluid's −ρ c Σ_f ε_f ΔV_f the mixture feels
// −ρ c × (the box volume between the first and last cell centres), the pressure difference of the end cells. 300
// spheres fill the box from the inlet to the outlet (they touch the boundary cells). Sampling the gradient as the
// velocity is sampled gave the spheres of a boundary cell the gradient of the one interior face it is spread to, with
// its whole solid volume: the sum was ρ c Σ V_s, 8.9 % more here (in a fluidised bed resting on the inlet, the measured
// pressure drop fell 4.7 % short of the bed's weight though the fluid carried it all).
#include <gtest/gtest.h>

#include "coupled_bed.hpp"

using namespace clumpflow;

TEST(CoupledPressureForce, ModelAGivesTheParticlesTheTransposeOfTheFluidsShare) {
  bed_test::BedSpec spec;
  spec.particles = 300;
  spec.width = 6e-3;
  spec.cell = 2e-3;
  spec.cells_z = 10;
  spec.floor_cells = 0;
  spec.pour_height = 0.02;  // the whole box: spheres in the boundary cells at both ends
  bed_test::Bed bed(spec);
  const flow::StaggeredLayout& layout = bed.layout();
  const double c = -750.0;  // ∂(p'/ρ)/∂z, m/s²
  for (const auto model : {unresolved::MomentumModel::A, unresolved::MomentumModel::B}) {
    unresolved::DragSettings drag_settings;
    drag_settings.law = unresolved::DragLaw::gidaspow;
    unresolved::ParticleDrag drag(drag_settings, {spec.fluid_density, spec.viscosity / spec.fluid_density}, bed.engine().templates());
    const unresolved::CouplingSettings settings{spec.fluid_density, spec.viscosity / spec.fluid_density, model,
                                                unresolved::VoidageMethod::divided, 0.1, 1, true};
    unresolved::CoupledSolver solver(layout, bed.scene().boundaries, settings, bed.engine(), drag, "pressure_force");
    solver.start();
    {
      const flow::StagArrayWrite p(layout.cell_dm(), solver.fluid().pressure());
      flow::for_each_owned_cell(layout, [&](const flow::Index3& k) { p.get()[k[2]][k[1]][k[0]][layout.cell_slot()] = c * layout.centre(2, k[2]); });
    }
    // Σ_f (1 − ε_f) ΔV_f over the interior z faces, ε_f the mean of the two cells (face_cell_transfer.hpp)
    double fluid_share_solid = 0.0;
    {
      const flow::StagArrayRead eps(layout.cell_dm(), solver.fluid_fraction());
      const PetscInt slot = layout.cell_slot();
      flow::for_each_owned_face(layout, 2, [&](const flow::Index3& f) {
        if (flow::is_boundary_face(layout, 2, f)) return;
        const double face = 0.5 * (eps.get()[f[2] - 1][f[1]][f[0]][slot] + eps.get()[f[2]][f[1]][f[0]][slot]);
        fluid_share_solid += (1.0 - face) * layout.face_area(2, f) * layout.centre_spacing(2, f[2]);
      });
    }
    solver.step();  // sets every particle's fluid force from the state above, then steps
    const auto& particles = bed.engine().particles();
    double pressure_force = 0.0;
    for (std::size_t p = 0; p < particles.size(); ++p)
      pressure_force += particles.fluid_force[p].z() - spec.fluid_density * bed_test::kGravity * bed.engine().clump_template(particles.template_index[p]).volume;
    const double expected = model == unresolved::MomentumModel::A ? -spec.fluid_density * c * fluid_share_solid : 0.0;
    const double sampled = -spec.fluid_density * c * bed.particle_volume();  // every sphere at the face gradient c
    if (model == unresolved::MomentumModel::A) {
      std::printf("model A: particles' pressure force %.9e N, transpose of the fluid's share %.9e N, every sphere at c (the old "
                  "sampling) %.9e N (%+.2f %%)\n", pressure_force, expected, sampled, 100.0 * (sampled / expected - 1.0));
      EXPECT_NEAR(pressure_force / expected, 1.0, 1e-10);
    } else {
      std::printf("model B: particles' pressure force %.3e N\n", pressure_force);
      EXPECT_NEAR(pressure_force, 0.0, 1e-12 * std::abs(sampled));  // model B: no pressure force on the particles
    }
  }
}
