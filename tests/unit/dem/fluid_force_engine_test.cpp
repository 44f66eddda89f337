// SPDX-License-Identifier: BSD-3-Clause
// Bookkeeping of the fluid force (Engine::set_fluid_force): run = step repeated bit for bit, clearing returns to the
// uncoupled trajectory bit for bit, the force is not checkpointed and moves with its particle, bad input is refused
// and a NaN is still caught. The references are other runs of the same scene, not stored numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "clumpflow/core/input_error.hpp"
#include "clumpflow/dem/insertion.hpp"
#include "fluid_force_test_support.hpp"

namespace clumpflow::dem::test {
namespace {

/// 30 frictional, rolling-resistant dimers (make_dimer_engine: h = 2 µs, gravity) thrown into a box: contacts with
/// history, wall contacts and neighbour rebuilds all take part.
Engine make_bed() {
  Engine engine = make_dimer_engine();
  for (const Wall& wall : make_box({0, 0, 0}, {0.006, 0.006, 0.02}, 1)) engine.add_wall(wall);
  InsertionRequest request;
  request.count = 30;
  request.region = BoxRegion{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.006, 0.006, 0.006)};
  request.seed = 5;
  const InsertionResult inserted = insert_random(engine, request);
  EXPECT_TRUE(inserted.complete(request));
  std::mt19937_64 random(7);
  std::normal_distribution<double> gaussian(0.0, 0.3);
  for (const ParticleId id : inserted.ids) {
    engine.set_velocity(id, {gaussian(random), gaussian(random), gaussian(random) - 0.5});
    engine.set_angular_velocity(id, {100.0 * gaussian(random), 100.0 * gaussian(random), 100.0 * gaussian(random)});
  }
  return engine;
}

/// Every other particle (by index) gets the per-sphere drag of its unequal spheres (C ≠ 0) in an upward stream, with
/// B h/m ≈ 10 (stiff for an explicit drag).
void couple_every_other(Engine& engine) {
  const double mass = engine.clump_template(0).mass;
  const double beta = 10.0 * mass / engine.settings().time_step;
  for (std::size_t p = 0; p < engine.particles().size(); p += 2)
    engine.set_fluid_force(engine.particles().id[p],
                           sphere_drags(world_offsets(engine, p), {0.6 * beta, 0.4 * beta}, Eigen::Vector3d(0.01, 0.0, 0.2)));
}

TEST(FluidForceEngine, RunIsStepRepeatedBitForBit) {
  Engine stepped = make_bed(), run = make_bed();
  for (int interval = 0; interval < 4; ++interval) {  // a coupling interval of 500 steps, the force set anew each time
    couple_every_other(stepped);
    couple_every_other(run);
    for (int n = 0; n < 500; ++n) stepped.step();
    run.run(500);
  }
  ASSERT_GT(stepped.sphere_contact_count() + stepped.wall_contact_count(), 0u);
  expect_identical_particles(stepped.particles(), run.particles());
}

TEST(FluidForceEngine, ClearingReturnsToTheUncoupledTrajectoryBitForBit) {
  // coupled for 300 steps, cleared; an engine that never had a fluid force continues from that state alike
  Engine coupled = make_bed(), uncoupled = make_bed();
  couple_every_other(coupled);
  coupled.run(300);
  coupled.clear_fluid_forces();
  uncoupled.restore_state(coupled.export_state());
  coupled.run(300);
  uncoupled.run(300);
  expect_identical_particles(coupled.particles(), uncoupled.particles());
  for (std::size_t p = 0; p < coupled.particles().size(); ++p) EXPECT_EQ(coupled.particles().fluid_coupled[p], 0);
  // set and cleared before any step: the trajectory of a scene that never had one
  Engine cleared = make_bed(), never = make_bed();
  couple_every_other(cleared);
  cleared.clear_fluid_forces();
  cleared.run(300);
  never.run(300);
  expect_identical_particles(cleared.particles(), never.particles());
}

TEST(FluidForceEngine, IsNotCheckpointed) {
  Engine coupled = make_bed();
  couple_every_other(coupled);
  coupled.run(100);
  const EngineState state = coupled.export_state();
  for (std::size_t p = 0; p < state.particles.size(); ++p) {
    EXPECT_EQ(state.particles.fluid_coupled[p], 0);
    EXPECT_EQ(state.particles.fluid_drag_rate[p], 0.0);
    EXPECT_TRUE(state.particles.applied_fluid_force[p].isZero(0.0));
  }
  // a coupled engine restored from it is uncoupled: it continues as one that never was
  Engine restored = make_bed(), reference = make_bed();
  couple_every_other(restored);
  restored.restore_state(state);
  reference.restore_state(state);
  restored.run(200);
  reference.run(200);
  expect_identical_particles(restored.particles(), reference.particles());
}

// 20 spheres apart, each with its own B_i and stream u_i (x_i = B_i h/m from 0.1 to 2), re-sorted at neighbour
// rebuilds and one extracted on the way: each ends at its own u_i (to round-off), so the force moved with it.
TEST(FluidForceEngine, MovesWithItsParticle) {
  const double h = 1e-4;
  const Engine plain = make_fluid_engine(h, Eigen::Vector3d::Zero());
  EngineSettings settings = plain.settings();
  settings.spatial_sorting = true;
  Engine sorted(plain.materials(), settings);
  sorted.add_template(plain.clump_template(kSphere));
  const double mass = sorted.clump_template(0).mass;
  const auto stream_of = [](ParticleId id) {
    const double k = static_cast<double>(id);
    return Eigen::Vector3d(0.1 * std::cos(k), 0.1 * std::sin(k), 0.02 * k);
  };
  std::vector<ParticleId> ids;
  for (int k = 0; k < 20; ++k) {
    const ParticleId id = sorted.add_particle({0, Eigen::Vector3d(0.01 * (k % 5), 0.01 * (k / 5), 0.0)});
    LinearFluidForce fluid;
    fluid.drag_rate = 0.1 * static_cast<double>(id) * mass / h;
    fluid.force = fluid.drag_rate * stream_of(id);
    sorted.set_fluid_force(id, fluid);
    ids.push_back(id);
  }
  sorted.run(300);
  sorted.extract_particle(ids[7]);
  sorted.run(700);  // >= 100 response times of the slowest
  EXPECT_GT(sorted.neighbour_list().build_count(), 1u);
  for (const ParticleId id : ids) {  // round-off ε |u|/(x/2) <= 4.4e-16 m/s (fluid_force_test.cpp)
    if (id == ids[7]) continue;
    EXPECT_LT((sorted.particles().velocity[*sorted.index_of(id)] - stream_of(id)).norm(), 1e-15) << id;
  }
}

TEST(FluidForceEngine, RefusesBadInput) {
  Engine engine = make_fluid_engine(1e-4, Eigen::Vector3d::Zero());
  const ParticleId id = engine.add_particle({kDumbbell});
  EXPECT_THROW(engine.set_fluid_force(id + 1, LinearFluidForce{}), std::out_of_range);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto refused = [&](auto change) {
    LinearFluidForce f = sphere_drags(world_offsets(engine, 0), {1.0, 2.0}, Eigen::Vector3d(0, 0, 0.1));
    change(f);
    EXPECT_THROW(engine.set_fluid_force(id, f), InputError);
  };
  refused([&](LinearFluidForce& f) { f.force.x() = nan; });
  refused([&](LinearFluidForce& f) { f.torque.y() = std::numeric_limits<double>::infinity(); });
  refused([&](LinearFluidForce& f) { f.drag_rate = nan; });
  refused([&](LinearFluidForce& f) { f.drag_moment.z() = nan; });
  refused([&](LinearFluidForce& f) { f.rotational_drag(1, 2) = nan; });
  refused([](LinearFluidForce& f) { f.drag_rate = -1.0; });
  refused([](LinearFluidForce& f) { f.rotational_drag(0, 1) += 1e-3 * f.rotational_drag.norm(); });  // not symmetric
  refused([](LinearFluidForce& f) { f.drag_moment *= 4.0; });  // |C|²/B = 16/3 d² > J = 3 d²: not dissipative
  refused([](LinearFluidForce& f) { f.drag_rate = 0.0; });     // C ≠ 0 with B = 0
  EXPECT_EQ(engine.particles().fluid_coupled[0], 0);           // nothing was set
  // one sphere off the centre: J − (|C|² I − C Cᵀ)/B is 0 (singular, to round-off), still dissipative
  LinearFluidForce one;
  add_sphere_drag(one, Eigen::Vector3d(0.3e-3, -0.2e-3, 0.5e-3), 3.0, Eigen::Vector3d(0.1, 0, 0));
  EXPECT_NO_THROW(engine.set_fluid_force(id, one));
  EXPECT_EQ(engine.particles().fluid_coupled[0], 2);
}

TEST(FluidForceEngine, NonFiniteStateIsStillCaught) {
  for (const bool use_run : {false, true}) {
    Engine engine = make_fluid_engine(1e-4, Eigen::Vector3d(0, 0, -9.81));
    const ParticleId id = engine.add_particle({kDumbbell});
    engine.set_fluid_force(id, sphere_drags(world_offsets(engine, 0), {1e-3, 2e-3}, Eigen::Vector3d(0, 0, 0.1)));
    engine.run(5);
    engine.set_velocity(id, Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 0));
    if (use_run) {
      EXPECT_THROW(engine.run(3), NonFiniteStateError);
    } else {
      EXPECT_THROW(engine.step(), NonFiniteStateError);
    }
  }
}

}  // namespace
}  // namespace clumpflow::dem::test
