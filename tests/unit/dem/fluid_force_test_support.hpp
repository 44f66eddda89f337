// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Builders shared by the fluid-force tests (fluid_force_*_test.cpp): a scene with a sphere and a dumbbell
/// template, the per-sphere drag of a particle written out from its definition, and bit-for-bit comparison.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "clumpflow/dem/fluid_force.hpp"
#include "dem_test_support.hpp"

namespace clumpflow::dem::test {

inline constexpr std::size_t kSphere = 0;    // template of make_fluid_engine: one sphere, r = 1 mm
inline constexpr std::size_t kDumbbell = 1;  // two overlapping spheres, r = 1 mm, centres ±0.6 mm on the axis

/// An engine with step h and gravity g, one material (ρ = 2500 kg/m³), templates kSphere and kDumbbell.
inline Engine make_fluid_engine(double time_step, const Eigen::Vector3d& gravity) {
  MaterialTable materials;
  materials.add(make_material("glass", 1e7, 0.3, 2500.0, 0.9, 0.3));
  EngineSettings settings;
  settings.time_step = time_step;
  settings.gravity = gravity;
  Engine engine(materials, settings);
  engine.add_template(make_sphere_template(1e-3, materials, 0));
  geometry::Clump dumbbell;
  dumbbell.name = "dumbbell";
  dumbbell.spheres = {{Eigen::Vector3d(-0.6e-3, 0, 0), 1e-3}, {Eigen::Vector3d(0.6e-3, 0, 0), 1e-3}};
  engine.add_template(make_clump_template(dumbbell, materials, 0));
  return engine;
}

/// r_s = R(q) s_body: the sphere centres of particle p from its centre of mass, world frame, at its orientation now.
inline std::vector<Eigen::Vector3d> world_offsets(const Engine& engine, std::size_t p) {
  std::vector<Eigen::Vector3d> offsets;
  for (const Eigen::Vector3d& s : engine.clump_template(engine.particles().template_index[p]).sphere_offsets)
    offsets.push_back(engine.particles().orientation[p] * s);
  return offsets;
}

/// The per-sphere drags β_s (u − v − ω × r_s) at the given offsets as one linear fluid force.
inline LinearFluidForce sphere_drags(const std::vector<Eigen::Vector3d>& offsets, const std::vector<double>& betas,
                                     const Eigen::Vector3d& fluid_velocity) {
  LinearFluidForce f;
  for (std::size_t s = 0; s < offsets.size(); ++s) add_sphere_drag(f, offsets[s], betas[s], fluid_velocity);
  return f;
}

/// How close the rounded scheme settles to a steady velocity of size `speed` (m/s) at x = B h/m: each half kick
/// rounds v by ε |v| (ε = 2.2e-16) and contracts the error by the factor 1/(1 + x/2) only, so the rounded map's fixed
/// point is within ~ε |v|/(x/2) of the exact one; 4 × (1 + 2/x) ε |v| with a margin for the test's own arithmetic.
inline double settled_round_off(double speed, double x) {
  return 4.0 * std::numeric_limits<double>::epsilon() * speed * (1.0 + 2.0 / x);
}

/// Every dynamic array equal bit for bit (±0 compare equal).
inline void expect_identical_particles(const Particles& a, const Particles& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.id[i], b.id[i]);
    EXPECT_EQ(a.position[i], b.position[i]) << "particle " << a.id[i];
    EXPECT_EQ(a.orientation[i].coeffs(), b.orientation[i].coeffs()) << "particle " << a.id[i];
    EXPECT_EQ(a.velocity[i], b.velocity[i]) << "particle " << a.id[i];
    EXPECT_EQ(a.angular_momentum[i], b.angular_momentum[i]) << "particle " << a.id[i];
    EXPECT_EQ(a.angular_velocity[i], b.angular_velocity[i]) << "particle " << a.id[i];
    EXPECT_EQ(a.force[i], b.force[i]) << "particle " << a.id[i];
    EXPECT_EQ(a.torque[i], b.torque[i]) << "particle " << a.id[i];
    EXPECT_EQ(a.applied_fluid_force[i], b.applied_fluid_force[i]) << "particle " << a.id[i];
    EXPECT_EQ(a.applied_fluid_torque[i], b.applied_fluid_torque[i]) << "particle " << a.id[i];
  }
}

}  // namespace clumpflow::dem::test
