// SPDX-License-Identifier: BSD-3-Clause
// A momentum source implicit in the velocity (a drag u* <- u* / (1 + dt a), fixed particles) and the projection:
// flow through a column of uniform rate a = 200 1/s at dt a = 20, started impulsively. Continuity fixes the velocity
// in the first step; the pressure gradient that holds it against the drag, -G p = a u (model A form and no fraction)
// or a ε u (model B form), must follow. With the rate reported (implicit_rate, the correction scaled by
// 1/(1 + dt a)) it is exact from the second step: the first holds the impulsive start, u/dt more. Without it (what
// the fractional step did before), the projection's correction ignored the drag it was correcting against and the
// pressure relaxed towards the steady value by dt a/(1 + dt a) per step: 2/(1 + dt a) of it after two steps, 10 %.
#include <gtest/gtest.h>

#include <cmath>

#include "clumpflow/flow/fractional_step.hpp"
#include "flow_test_fields.hpp"

using namespace clumpflow;
using flow::FlowBoundary;

namespace {

constexpr double kRate = 200.0, kDt = 0.1, kSpeed = 1.0, kFraction = 0.5;

/// u* <- u* / (1 + dt a) on every interior face (boundary faces keep their values), a uniform.
class UniformDrag final : public flow::MomentumSource {
 public:
  UniformDrag(const flow::StaggeredLayout& layout, double rate, bool report) : report_(report) {
    CLUMPFLOW_PETSC(DMCreateGlobalVector(layout.face_dm(), &rate_));
    CLUMPFLOW_PETSC(VecZeroEntries(rate_));
    const flow::StagArrayWrite array(layout.face_dm(), rate_);
    for (int d = 0; d < 3; ++d) {
      flow::for_each_owned_face(layout, d, [&](const flow::Index3& f) {
        if (!flow::is_boundary_face(layout, d, f)) array.get()[f[2]][f[1]][f[0]][layout.face_slot(d)] = rate;
      });
    }
  }
  ~UniformDrag() override { VecDestroy(&rate_); }
  UniformDrag(const UniformDrag&) = delete;
  UniformDrag& operator=(const UniformDrag&) = delete;
  void add_to_rhs(Vec /*rhs*/, double /*dt*/, double /*time*/) override {}
  void correct_prediction(Vec velocity, double dt, double /*time*/) override {
    Vec factor = nullptr;
    CLUMPFLOW_PETSC(VecDuplicate(rate_, &factor));
    CLUMPFLOW_PETSC(VecCopy(rate_, factor));
    CLUMPFLOW_PETSC(VecScale(factor, dt));
    CLUMPFLOW_PETSC(VecShift(factor, 1.0));
    CLUMPFLOW_PETSC(VecPointwiseDivide(velocity, velocity, factor));  // backward Euler towards v = 0
    VecDestroy(&factor);
  }
  [[nodiscard]] Vec implicit_rate() const override { return report_ ? rate_ : nullptr; }

 private:
  bool report_;
  Vec rate_ = nullptr;
};

enum class Fraction { none, model_a, model_b };

/// -dp/dz between the centres of cells 3 and 12 of 16 along the column after `steps` steps.
double pressure_gradient(Fraction fraction, bool report, int steps) {
  PetscOptionsSetValue(nullptr, "-flow_velocity_ksp_rtol", "1e-12");
  PetscOptionsSetValue(nullptr, "-flow_pressure_ksp_rtol", "1e-12");
  const auto across = flow::make_stretched_axis({0.0, 1.0, 0.0, 1.0, 0.5, 1.0}, "x");
  const auto along = flow::make_stretched_axis({0.0, 1.0, 0.0, 1.0, 1.0 / 16.0, 1.0}, "z");
  const flow::StaggeredLayout layout(PETSC_COMM_SELF, {across, across, along});
  flow::FlowBoundaries b;  // free slip on the sides
  b.face[2][0].kind = FlowBoundary::velocity_inlet;
  b.face[2][0].velocity = Eigen::Vector3d(0.0, 0.0, kSpeed);
  b.face[2][1].kind = FlowBoundary::pressure_outlet;
  flow::FractionalStep solver(layout, 1e-3, kDt, b);
  UniformDrag drag(layout, kRate, report);
  solver.add_source(drag);
  Vec eps = nullptr;
  CLUMPFLOW_PETSC(DMCreateGlobalVector(layout.face_dm(), &eps));
  CLUMPFLOW_PETSC(VecSet(eps, kFraction));  // boundary faces too: the inlet's u is the interstitial one
  for (int n = 0; n < steps; ++n) {
    if (fraction != Fraction::none)
      solver.set_fluid_fraction(eps, fraction == Fraction::model_a ? flow::PressureForm::fraction_weighted : flow::PressureForm::plain, nullptr);
    solver.step();
  }
  VecDestroy(&eps);
  const flow::StagArrayRead p(layout.cell_dm(), solver.pressure());
  const PetscInt slot = layout.cell_slot();
  const double drop = p.get()[3][0][0][slot] - p.get()[12][0][0][slot];
  PetscOptionsClearValue(nullptr, "-flow_velocity_ksp_rtol");
  PetscOptionsClearValue(nullptr, "-flow_pressure_ksp_rtol");
  return drop / (layout.centre(2, 12) - layout.centre(2, 3));
}

// -G p of the steady state: a u, times ε in model B's form (u = the inlet's speed everywhere)
double steady(Fraction fraction) { return kRate * kSpeed * (fraction == Fraction::model_b ? kFraction : 1.0); }

}  // namespace

TEST(ImplicitMomentumSource, ThePressureMeetsAnImplicitDragInTheSecondStep) {
  for (const Fraction fraction : {Fraction::none, Fraction::model_a, Fraction::model_b}) {
    const double first = pressure_gradient(fraction, true, 1), second = pressure_gradient(fraction, true, 2);
    const double expected_first = steady(fraction) * (1.0 + 1.0 / (kDt * kRate));  // a u + u / dt (times ε in B)
    std::printf("fraction form %d: -dp/dz after 1 step %.9g (expected %.9g), after 2 steps %.9g (steady %.9g)\n", static_cast<int>(fraction),
                first, expected_first, second, steady(fraction));
    EXPECT_NEAR(first / expected_first, 1.0, 1e-8);
    EXPECT_NEAR(second / steady(fraction), 1.0, 1e-8);
  }
}

TEST(ImplicitMomentumSource, WithoutTheRateThePressureRelaxesByDtAOverOnePlusDtAPerStep) {
  for (const Fraction fraction : {Fraction::none, Fraction::model_a, Fraction::model_b}) {
    const double second = pressure_gradient(fraction, false, 2);
    const double expected = steady(fraction) * 2.0 / (1.0 + kDt * kRate);  // two steps of the relaxation (file comment)
    std::printf("fraction form %d, rate not reported: -dp/dz after 2 steps %.9g = %.4f of the steady value (expected %.4f)\n",
                static_cast<int>(fraction), second, second / steady(fraction), expected / steady(fraction));
    EXPECT_NEAR(second / expected, 1.0, 1e-8);
  }
}
