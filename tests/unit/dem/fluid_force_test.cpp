// SPDX-License-Identifier: BSD-3-Clause
// The linear fluid force on one body (Engine::set_fluid_force, docs/dem.md sec. 4 "Fluid coupling") against closed
// forms. Each half kick is backward Euler, so a relaxation with rate B/m (or J/I) gives, per step of length h,
//   e_{n+1} = e_n / (1 + x/2)²,   x = B h/m (or j h/I),                                                     (1)
// for the error e from the steady state: it keeps its sign for every x (no overshoot), and the steady state is the
// scheme's fixed point. Against the exact e(t) = e_0 exp(−s), s = n x: −2 ln(1 + x/2) ∈ [−x, −x + x²/4], so
//   0 <= (e_n − e_0 exp(−s))/e_0 <= exp(−s) (exp(s x/4) − 1) ≈ (x/4) s exp(−s),                               (2)
// first order in h, largest at s = 1: x/(4e).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "fluid_force_test_support.hpp"

namespace clumpflow::dem::test {
namespace {

double step_factor(double x) { return 1.0 / ((1.0 + 0.5 * x) * (1.0 + 0.5 * x)); }  // eq. (1)
double first_order_bound(double s, double x) { return std::exp(-s) * std::expm1(s * x / 4.0); }  // eq. (2)

// A sphere falling through a stream u with F = B u − B v: v* = u + m g/B, for a response time m/B of 100 h and h/1000.
TEST(FluidForce, SphereReachesTerminalVelocityForAnyResponseTime) {
  const double h = 1e-4;
  const Eigen::Vector3d gravity(0, 0, -9.81), stream(0.1, -0.05, 0.3);
  for (const double x : {0.01, 1000.0}) {
    Engine engine = make_fluid_engine(h, gravity);
    const ParticleId id = engine.add_particle({kSphere});
    const double mass = engine.clump_template(kSphere).mass;
    LinearFluidForce fluid;
    fluid.drag_rate = x * mass / h;
    fluid.force = fluid.drag_rate * stream;
    engine.set_fluid_force(id, fluid);
    const Eigen::Vector3d terminal = stream + mass * gravity / fluid.drag_rate;
    const double round_off = settled_round_off(terminal.norm(), x);  // 6e-14 m/s at x = 0.01, 3e-16 at x = 1000
    const Eigen::Vector3d start = -terminal;  // v0 = 0
    Eigen::Vector3d previous = start;
    const int steps = static_cast<int>(60.0 / x) + 100;  // 60 response times, then some
    for (int n = 1; n <= steps; ++n) {
      engine.step();
      const Eigen::Vector3d error = engine.particles().velocity[0] - terminal;
      if (n == 1) {
        EXPECT_LT((error - step_factor(x) * start).norm(), round_off) << x;  // eq. (1)
      }
      for (int i = 0; i < 3; ++i) {
        if (std::abs(previous[i]) < round_off) continue;  // settled: only round-off left
        EXPECT_GE(error[i] * start[i], 0.0) << "overshoot at step " << n << ", x = " << x;
        EXPECT_LE(std::abs(error[i]), std::abs(previous[i])) << "step " << n << ", x = " << x;
      }
      previous = error;
    }
    EXPECT_LT(previous.cwiseAbs().maxCoeff(), round_off) << x;
    // at rest in the stream the fluid force carries the weight: B (u − v) = −m g
    EXPECT_LT((engine.particles().applied_fluid_force[0] + mass * gravity).norm(), 2.0 * fluid.drag_rate * round_off) << x;
  }
}

// v(t) = u + (v0 − u) exp(−B t/m), no gravity, x = B h/m = 0.01 and 0.005: within bound (2) at every step, and at
// s = 1 the error is (x/4e)(v0 − u)(1 − 5x/24 + 5x²/96 + O(x³)) (the series of 4(e (1 + x/2)^(−2/x) − 1)/x):
// first order in h.
TEST(FluidForce, RelaxationIsFirstOrderAccurate) {
  const double h = 1e-4;
  const Eigen::Vector3d stream(-0.05, 0.1, 0.0), v0(0.2, 0.0, -0.1);
  const Eigen::Vector3d gap = v0 - stream;
  for (const double x : {0.01, 0.005}) {
    Engine engine = make_fluid_engine(h, Eigen::Vector3d::Zero());
    const ParticleId id = engine.add_particle({kSphere, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), v0});
    LinearFluidForce fluid;
    fluid.drag_rate = x * engine.clump_template(kSphere).mass / h;
    fluid.force = fluid.drag_rate * stream;
    engine.set_fluid_force(id, fluid);
    const int steps = static_cast<int>(std::lround(5.0 / x));
    for (int n = 1; n <= steps; ++n) {
      engine.step();
      const double s = n * x;
      const Eigen::Vector3d error = engine.particles().velocity[0] - (stream + gap * std::exp(-s));
      for (int i = 0; i < 3; ++i) {
        // + 1e-16 m/s: the round-off of v ≈ 0.1 m/s after n steps, below the bound's 1e-6 m/s
        EXPECT_GE(error[i] * gap[i], -1e-16 * std::abs(gap[i])) << n;
        EXPECT_LE(std::abs(error[i]), std::abs(gap[i]) * first_order_bound(s, x) + 1e-16) << n;
        if (n == static_cast<int>(std::lround(1.0 / x)) && gap[i] != 0.0) {  // s = 1
          EXPECT_NEAR(error[i] / (gap[i] * x / (4.0 * std::numbers::e)), 1.0 - 5.0 * x / 24.0 + 5.0 * x * x / 96.0, x * x * x) << x;
        }
      }
    }
  }
}

// ω decays under τ = −J ω with J = j I (sphere) or J = j (I − a aᵀ) about a transverse principal axis of the
// dumbbell (axis a; the anisotropic solve), at j h/I = 0.01 and 1000: eq. (1) to round-off at every step, direction
// kept, bound (2) against exp(−j t/I); stiff, ω keeps its sign and falls below 1e-12 ω0 within 10 steps.
TEST(FluidForce, SpinDecaysAsTheRotationalDragPrescribes) {
  const double h = 1e-4;
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -1).normalized()));
  for (const std::size_t body : {kSphere, kDumbbell}) {
    for (const double y : {0.01, 1000.0}) {
      Engine engine = make_fluid_engine(h, Eigen::Vector3d::Zero());
      const ClumpTemplate& clump = engine.clump_template(body);
      const double inertia = clump.principal_inertia[1];  // transverse (the sphere's are all equal)
      const Eigen::Vector3d axis = q0 * Eigen::Vector3d::UnitX();
      const Eigen::Vector3d direction = body == kSphere ? Eigen::Vector3d(3, -1, 2).normalized() : Eigen::Vector3d(q0 * Eigen::Vector3d::UnitY());
      const Eigen::Vector3d omega0 = 30.0 * direction;
      const ParticleId id = engine.add_particle({body, Eigen::Vector3d::Zero(), q0, Eigen::Vector3d::Zero(), omega0});
      LinearFluidForce fluid;
      const double j = y * inertia / h;
      fluid.rotational_drag = body == kSphere ? Eigen::Matrix3d(j * Eigen::Matrix3d::Identity())
                                              : Eigen::Matrix3d(j * (Eigen::Matrix3d::Identity() - axis * axis.transpose()));
      engine.set_fluid_force(id, fluid);
      const int steps = y < 1.0 ? static_cast<int>(std::lround(5.0 / y)) : 10;
      double discrete = 30.0;
      for (int n = 1; n <= steps; ++n) {
        engine.step();
        discrete *= step_factor(y);
        const Eigen::Vector3d& omega = engine.particles().angular_velocity[0];
        const double along = omega.dot(direction);
        // eq. (1); 1e-13 = n (<= 500) steps of round-off ε = 2.2e-16 in the 3×3 solve and ω = R I⁻¹ Rᵀ L
        EXPECT_NEAR(along, discrete, 1e-13 * 30.0) << body << " " << y << " step " << n;
        EXPECT_LT((omega - along * direction).norm(), 1e-13 * 30.0) << body << " " << y;
        if (y < 1.0) {
          const double error = along - 30.0 * std::exp(-n * y);
          EXPECT_GE(error, -1e-12);
          EXPECT_LE(error, 30.0 * first_order_bound(n * y, y) + 1e-12);
        } else if (discrete > 1e-12 * 30.0) {  // below, only round-off is left (as the axial part of the dumbbell's)
          EXPECT_GT(along, 0.0);
        }
      }
      if (y > 1.0) {
        EXPECT_LT(engine.particles().angular_velocity[0].norm(), 1e-12 * 30.0);
      }
    }
  }
}

}  // namespace
}  // namespace clumpflow::dem::test
