// SPDX-License-Identifier: BSD-3-Clause
// The coupled CFD-DEM solver on a small poured bed, in the default test set (label integration; about 15 s): 800
// spheres of CFDEMcoupling's ErgunTestMPI (d = 1 mm, ρ_p = 2000 kg/m³; fluid ρ = 10 kg/m³, μ = 1.5e-3 Pa s) poured
// into an 8 mm square box on a velocity inlet, cells of 2 mm, gidaspow drag:
//   packed at U = 4 mm/s: the pressure gradient between the centres of the third cell and of the last cell at least
//     two cells under the surface against Ergun at the fluid fraction between them (5 %), models A and B (2 % apart);
//   fluidised at U = 30 mm/s (about twice U_mf): the whole bed's pressure drop is its buoyant weight per area (2 %).
// The full-size runs (10 000 spheres, the whole ΔP–U curve) are the validation tests
// (tests/validation/unresolved_bed_validation.cpp); the tolerances are argued in docs/validation.md.
#include <gtest/gtest.h>

#include <cstdio>

#include "coupled_bed.hpp"

using namespace clumpflow;
using unresolved::MomentumModel;

TEST(CoupledBedSmall, ErgunBelowAndTheBedsWeightAboveMinimumFluidisation) {
  bed_test::BedSpec spec;
  spec.particles = 800;
  spec.width = 8e-3;
  spec.cell = 2e-3;
  spec.cells_z = 14;
  spec.pour_height = 0.03;
  bed_test::Bed bed(spec);
  const double poured = bed.pour(0.1, 1.0, 2e-3);
  const double top = bed.top();
  const auto [low, high] = bed_test::interior_planes(bed.layout(), top, 2, 2);
  const double weight = bed.buoyant_weight_per_area();
  std::printf("[ measured ] %zu spheres poured for %.2f s: top %.2f mm, planes %.1f and %.1f mm, buoyant weight %.3f Pa\n", spec.particles,
              poured, 1e3 * top, 1e3 * low, 1e3 * high, weight);
  const dem::EngineState settled = bed.engine().export_state();
  double packed_a = 0.0;
  for (const auto model : {MomentumModel::A, MomentumModel::B}) {
    const char* name = model == MomentumModel::A ? "A" : "B";
    bed.engine().restore_state(settled);
    bed_test::RunSpec run;
    run.model = model;
    run.velocity = 0.004;
    run.duration = 0.05;
    run.average = 0.02;
    run.low = low;
    run.high = high;
    const bed_test::RunResult packed = bed_test::run_bed(bed, run);
    const double ergun = bed_test::ergun_gradient(spec.viscosity, spec.fluid_density, spec.diameter, packed.fraction, run.velocity);
    std::printf("[ measured ] model %s, U = %.3f m/s: dP/L = %.1f Pa/m at eps %.4f, Ergun %.1f Pa/m (%+.2f %%), mean |v| %.1e m/s, %.1f s\n", name,
                run.velocity, packed.gradient(), packed.fraction, ergun, 100.0 * (packed.gradient() / ergun - 1.0), packed.mean_speed,
                packed.wall_seconds);
    EXPECT_NEAR(packed.gradient() / ergun, 1.0, 0.05);
    EXPECT_LT(packed.mean_speed, 1e-3);
    EXPECT_LT(packed.worst_balance, 1e-10);
    if (model == MomentumModel::A) packed_a = packed.pressure_drop;
    else EXPECT_NEAR(packed.pressure_drop / packed_a, 1.0, 0.02) << "the same steady pressure drop in both models";

    run.velocity = 0.03;
    run.duration = 0.3;
    run.average = 0.15;
    run.low = bed.layout().centre(2, 0);  // the whole bed (docs/validation.md)
    run.high = bed.layout().centre(2, bed.layout().cells(2) - 1);
    const bed_test::RunResult fluidised = bed_test::run_bed(bed, run);
    std::printf("[ measured ] model %s, U = %.3f m/s: dP = %.3f Pa = %.4f x the buoyant weight (the fluid's force on the particles %.3f Pa, "
                "the walls' %.3f Pa), top %.2f mm, %.1f s\n",
                name, run.velocity, fluidised.pressure_drop, fluidised.pressure_drop / weight, fluidised.lift_per_area,
                fluidised.wall_support_per_area, 1e3 * fluidised.top, fluidised.wall_seconds);
    EXPECT_NEAR(fluidised.pressure_drop / weight, 1.0, 0.02);
    EXPECT_GT(fluidised.top, top + spec.diameter) << "the bed expands";
  }
}
