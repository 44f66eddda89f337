// SPDX-License-Identifier: BSD-3-Clause
// The linear fluid force on a non-spherical clump (the dumbbell of fluid_force_test_support.hpp) from per-sphere drag
// f_s = β_s (u − v − ω × r_s) at the current orientation (set again every 10 steps in DumbbellInStream::run, as a
// coupling would at each fluid step). Steady states from the definition: F = Σ f_s + m g = 0 and τ = Σ r_s × f_s = 0.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "fluid_force_test_support.hpp"

namespace clumpflow::dem::test {
namespace {

constexpr double kStep = 1e-4;  // s
const Eigen::Vector3d kGravity(0, 0, -9.81);
const Eigen::Vector3d kStream(0.1, -0.05, 0.3);  // m/s, uniform

/// One dumbbell with drag coefficients β_s = share_s B, B = x m/h, its fluid force refreshed every 10 steps.
struct DumbbellInStream {
  Engine engine;
  std::vector<double> betas;
  LinearFluidForce fluid;                // the one set last
  std::vector<Eigen::Vector3d> offsets;  // r_s it was set with
  Eigen::Vector3d stream;
  DumbbellInStream(double x, std::vector<double> shares, const Eigen::Vector3d& gravity, const ParticleInit& init,
                   const Eigen::Vector3d& fluid_velocity = kStream)
      : engine(make_fluid_engine(kStep, gravity)), stream(fluid_velocity) {
    engine.add_particle(init);
    const double rate = x * engine.clump_template(kDumbbell).mass / kStep;
    for (const double share : shares) betas.push_back(share * rate);
    couple();
  }
  void couple() {
    offsets = world_offsets(engine, 0);
    fluid = sphere_drags(offsets, betas, stream);
    engine.set_fluid_force(engine.particles().id[0], fluid);
  }
  void run(int steps) {
    for (int n = 0; n < steps; n += 10) {
      engine.run(10);
      couple();
    }
  }
  [[nodiscard]] double mass() const { return engine.clump_template(kDumbbell).mass; }
  [[nodiscard]] Eigen::Vector3d axis() const { return engine.particles().orientation[0] * Eigen::Vector3d::UnitX(); }
  [[nodiscard]] Eigen::Vector3d terminal() const { return stream + mass() * engine.settings().gravity / fluid.drag_rate; }
};

const Eigen::Quaterniond kTilted(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -1).normalized()));

// Equal β: C = 0 (up to the round-off of the offsets), so v* = u + m g/B and the transverse spin is damped
// (J = B d² (I − a aᵀ)); point-sphere drag has no torque about the axis a, so L·a stays (to the NO_SQUISH splitting
// error of the free rotation, O((ω h)²) with ω h = 1e-3, here 1e-7 of |L|).
TEST(FluidForceClump, SymmetricDumbbellReachesTerminalVelocityAndStopsTumbling) {
  for (const double x : {0.01, 1000.0}) {
    DumbbellInStream scene(x, {0.5, 0.5}, kGravity,
                           {kDumbbell, Eigen::Vector3d::Zero(), kTilted, Eigen::Vector3d::Zero(), Eigen::Vector3d(5, -3, 8)});
    EXPECT_LT(scene.fluid.drag_moment.norm(), 1e-15 * scene.fluid.drag_rate * 1e-3);
    const double axial_start = scene.engine.particles().angular_momentum[0].dot(scene.axis());
    const double momentum_start = scene.engine.particles().angular_momentum[0].norm();
    scene.run(x < 1.0 ? 15000 : 200);  // translation: 150 (x = 0.01) or 2e5 response times; rotation about half that
    const Particles& p = scene.engine.particles();
    EXPECT_LT((p.velocity[0] - scene.terminal()).norm(), settled_round_off(scene.terminal().norm(), x)) << x;
    EXPECT_LT(p.angular_velocity[0].cross(scene.axis()).norm(), 1e-14 * 10.0) << x;  // round-off of |ω0| ≈ 10 rad/s
    EXPECT_NEAR(p.angular_momentum[0].dot(scene.axis()), axial_start, 1e-6 * momentum_start) << x;
  }
}

// The engine's force and torque of the last half kick are the per-sphere drags at the velocities that kick ended
// with (v, ω), summed from the definition with the offsets the force was set with; uneven β (C ≠ 0).
TEST(FluidForceClump, AppliedForceIsThePerSphereDragAtTheEndOfTheKick) {
  for (const double x : {0.01, 1000.0}) {
    DumbbellInStream scene(x, {0.75, 0.25}, kGravity,
                           {kDumbbell, Eigen::Vector3d::Zero(), kTilted, Eigen::Vector3d(0.2, 0.1, -0.3), Eigen::Vector3d(40, -20, 10)});
    ASSERT_GT(scene.fluid.drag_moment.norm(), 0.4 * scene.fluid.drag_rate * 0.6e-3);
    for (int refresh = 0; refresh < 5; ++refresh) {
      scene.engine.step();
      const Particles& p = scene.engine.particles();
      Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
      double scale = 0.0;  // the size of the terms summed: round-off is relative to it
      for (std::size_t s = 0; s < 2; ++s) {
        const Eigen::Vector3d f = scene.betas[s] * (kStream - p.velocity[0] - p.angular_velocity[0].cross(scene.offsets[s]));
        force += f;
        torque += scene.offsets[s].cross(f);
        scale += scene.betas[s] * (kStream.norm() + p.velocity[0].norm() + p.angular_velocity[0].norm() * 1.6e-3);
      }
      // 1e-14: some 40 roundings of ε = 2.2e-16 of the terms summed, in the engine's kick and in these sums
      EXPECT_LT((p.applied_fluid_force[0] - force).norm(), 1e-14 * scale) << x;
      EXPECT_LT((p.applied_fluid_torque[0] - torque).norm(), 1e-14 * scale * 1.6e-3) << x;
      scene.couple();
    }
  }
}

// β 3:1 (C = B d a/2 towards the draggier sphere) under gravity, x = 0.01, from rest tilted 60° off the vertical in a
// vertical stream: the torque τ = C × (u − v) vanishes at v* = u + m g/B only when C ∥ g, and restores towards C
// upwards, so the clump swings (ω_n ≈ 60 rad/s, damped at ≈ 25/s) to hang with its draggier sphere up, at rest in
// rotation, falling at v*. (The swing stays in its plane, so the undamped spin about the axis stays 0; in a slanted
// stream it swings in 3-D and the world-frame C, J frozen over 10 steps leave it 0.76 rad/s of axial spin, 0.07
// rad/s when re-set every step: the O(ω Δt) error of freezing them, docs/dem.md.)
TEST(FluidForceClump, UnevenDumbbellSettlesWithItsDraggierSphereUp) {
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(-std::numbers::pi / 6.0, Eigen::Vector3d::UnitY()));  // a 60° off z
  DumbbellInStream scene(0.01, {0.25, 0.75}, kGravity, {kDumbbell, Eigen::Vector3d::Zero(), tilt}, Eigen::Vector3d(0, 0, 0.3));
  scene.run(30000);  // 3 s: e^(-75) of the swing
  const Particles& p = scene.engine.particles();
  const Eigen::Vector3d up = scene.fluid.drag_moment.normalized();
  EXPECT_GT(up.z(), 0.0);
  EXPECT_LT(up.cross(Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  // the swing has decayed by e^-75; what is left is round-off: in v (settled_round_off), and in ω ω_n times the
  // orientation's round-off (measured 3e-14 rad in the direction of C), 2e-12 rad/s
  EXPECT_LT((p.velocity[0] - scene.terminal()).norm(), settled_round_off(scene.terminal().norm(), 0.01));
  EXPECT_LT(p.angular_velocity[0].norm(), 1e-10);
}

// The same clump with x = 1000 (m/B = h/1000), spun about a transverse axis: the kinetic energy relative to the
// stream never grows (backward Euler in the whole drag contracts it), and is gone within a few steps; under gravity
// the clump stays finite and its velocity is the translational steady state for its ω, v = v* + C × ω/B.
TEST(FluidForceClump, UnevenDumbbellStaysFiniteAndDissipatesWhenStiff) {
  const Eigen::Vector3d spin = 30.0 * (kTilted * Eigen::Vector3d::UnitY());
  DumbbellInStream scene(1000.0, {0.25, 0.75}, Eigen::Vector3d::Zero(),
                         {kDumbbell, Eigen::Vector3d::Zero(), kTilted, Eigen::Vector3d::Zero(), spin});
  const auto energy = [&] {
    const Particles& p = scene.engine.particles();
    return 0.5 * scene.mass() * (p.velocity[0] - kStream).squaredNorm() + 0.5 * p.angular_momentum[0].dot(p.angular_velocity[0]);
  };
  const double start = energy();
  double previous = start;
  for (int n = 0; n < 50; ++n) {
    scene.engine.step();
    const double now = energy();
    // below 1e-20 E0 only round-off is left: the balance t − C × v of terms ~B |u| d leaves an ε-sized torque on
    // the undamped spin about the axis, which grows slowly (to 1e-24 E0 here)
    if (previous > 1e-20 * start) {
      EXPECT_LE(now, previous) << "step " << n;
    }
    previous = now;
  }
  EXPECT_LT(previous, 1e-20 * start);

  DumbbellInStream falling(1000.0, {0.25, 0.75}, kGravity, {kDumbbell, Eigen::Vector3d::Zero(), kTilted});
  falling.run(2000);
  falling.engine.step();  // with the force just set, so that `fluid` is the one this step used
  const Particles& p = falling.engine.particles();
  EXPECT_TRUE(p.velocity[0].allFinite() && p.angular_momentum[0].allFinite());
  const Eigen::Vector3d quasi_steady = falling.terminal() + falling.fluid.drag_moment.cross(p.angular_velocity[0]) / falling.fluid.drag_rate;
  EXPECT_LT((p.velocity[0] - quasi_steady).norm(), settled_round_off(quasi_steady.norm(), 1000.0));
}

// Drag on one sphere only (β = B on sphere 0), m/B = h/1e6: the drag pins that sphere's centre to the fluid and the
// clump is free to pivot about it. The drag acts at the pivot r0, so the angular momentum about it in the fluid's
// frame, L_p = L − r0 × m (v − u), is kept — by each backward-Euler kick exactly (m a' = m a + k f, L' = L + k r0 × f),
// hence to round-off; the sphere's velocity relative to the fluid v − u + ω × r0 is gone; the energy ends in the
// pivoting, E_p = ½ L_pᵀ (I + m (|r0|² 1 − r0 r0ᵀ))⁻¹ L_p (inertia about the pivot), not damped away by the stiff drag.
TEST(FluidForceClump, StiffDragOnOneSpherePinsItAndLeavesThePivotingFree) {
  const double x = 1e6;
  const Eigen::Vector3d v0(0.1, 0.2, -0.3), omega0 = kTilted * Eigen::Vector3d(10, 30, -15);
  DumbbellInStream scene(x, {1.0, 0.0}, Eigen::Vector3d::Zero(), {kDumbbell, Eigen::Vector3d::Zero(), kTilted, v0, omega0});
  const Eigen::Vector3d& r0 = scene.offsets[0];
  const double m = scene.mass();
  const Particles& p = scene.engine.particles();
  const auto pivot_momentum = [&] { return Eigen::Vector3d(p.angular_momentum[0] - r0.cross(m * (p.velocity[0] - kStream))); };
  const auto energy = [&] { return 0.5 * m * (p.velocity[0] - kStream).squaredNorm() + 0.5 * p.angular_momentum[0].dot(p.angular_velocity[0]); };
  const Eigen::Vector3d kept = pivot_momentum();
  const Eigen::Matrix3d rotation = kTilted.toRotationMatrix();
  const Eigen::Matrix3d about_pivot = rotation * scene.engine.clump_template(kDumbbell).principal_inertia.asDiagonal() * rotation.transpose() +
                                      m * (r0.squaredNorm() * Eigen::Matrix3d::Identity() - r0 * r0.transpose());
  const double pivoting = 0.5 * kept.dot(about_pivot.ldlt().solve(kept));
  // Round-off: k (t − C × v) is a difference of terms ~k B |u| |r0|, 3e5 times L_p here (B h/m = 1e6), so L_p
  // keeps ~ε of those per kick. The pin is made again after each drift, in which the free rotation
  // turned ω by ~|ω|² h: the sphere then slips at that change, |ω|² h |r0|, divided by the stiffness x/2.
  const double torque_scale = 0.5 * kStep * (scene.fluid.torque.norm() + scene.fluid.drag_moment.norm() * kStream.norm());
  const double slip = 2.0 * omega0.squaredNorm() * kStep * r0.norm() / x;
  double previous = energy();
  for (int n = 1; n <= 50; ++n) {
    scene.engine.step();
    EXPECT_LT((pivot_momentum() - kept).norm(), 8.0 * n * std::numeric_limits<double>::epsilon() * torque_scale) << n;
    EXPECT_LT((p.velocity[0] - kStream + p.angular_velocity[0].cross(r0)).norm(), 5.0 * slip) << n;
    if (n == 1) {  // the first kicks leave only the pivoting (to O(1/x); measured < 1e-6)
      EXPECT_NEAR(energy(), pivoting, 1e-5 * pivoting);
    }
    EXPECT_LE(energy(), previous * (1.0 + 1e-5)) << n;  // the free rotation's O((ω h)²) energy error, ω h = 3e-3
    previous = energy();
  }
  EXPECT_NEAR(previous, pivoting, 1e-4 * pivoting);  // each re-pin after a drift costs a little: 2e-6 in all
}

}  // namespace
}  // namespace clumpflow::dem::test
