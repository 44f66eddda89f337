// SPDX-License-Identifier: BSD-3-Clause
// The drag coefficient of every sphere of a DEM engine's clumps (unresolved/particle_drag.hpp), each law against the
// drag/ functions evaluated here on geometry computed here independently: the clump is rebuilt in the world frame
// from the engine's sphere positions (so the template's principal frame, the orientation q and the body-frame lookup
// are checked, not reused), and its descriptors, shape factors and volumes come from the exact geometry routines.
#include "clumpflow/unresolved/particle_drag.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <new>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "clumpflow/dem/engine.hpp"
#include "clumpflow/drag/gidaspow.hpp"
#include "clumpflow/drag/holzer_sommerfeld.hpp"
#include "clumpflow/drag/sphere_drag.hpp"
#include "clumpflow/drag/voidage.hpp"
#include "clumpflow/drag/weighting_factor.hpp"
#include "clumpflow/geometry/direction_table.hpp"
#include "clumpflow/geometry/mass_properties.hpp"
#include "clumpflow/geometry/projection.hpp"
#include "clumpflow/geometry/shadowing.hpp"
#include "clumpflow/geometry/surface.hpp"
#include "clumpflow/unresolved/displaced_volume.hpp"
#include "clumpflow/unresolved/shape_factor_table.hpp"

// Counts the allocations of this binary while armed (the allocation-free check of evaluate).
namespace {
std::atomic<bool> g_count_allocations{false};
std::atomic<long> g_allocations{0};
}  // namespace
void* operator new(std::size_t size) {
  if (g_count_allocations.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// The replacement pair is malloc/free by design; GCC flags free() under a delete once it inlines both.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

using namespace clumpflow;

namespace {

const drag::FluidProperties kWater{1000.0, 1e-6};  // mu = 1e-3 Pa s
constexpr double kRoundOff = 1e-12;                // relative: a few hundred flops, pow/exp/log each within an ulp

double relative_difference(double value, double reference) { return std::abs(value - reference) / std::abs(reference); }

dem::Material test_material() {
  dem::Material m;
  m.name = "glass-like";
  m.youngs_modulus = 5e6;
  m.poisson_ratio = 0.45;
  m.density = 2500.0;
  m.restitution = 0.3;
  m.friction = 0.5;
  return m;
}

/// Three overlapping spheres (mm), asymmetric: the clump-file frame is neither centred nor along the principal axes.
/// Spheres 0-1 and 0-2 overlap, 1-2 do not (centre distance 1.857 mm > 1.5 mm), so the volumes are closed forms.
geometry::Clump three_spheres() {
  geometry::Clump clump;
  clump.name = "three";
  clump.spheres = {{Eigen::Vector3d(0, 0, 0), 1e-3}, {Eigen::Vector3d(1.2e-3, 0.3e-3, 0), 0.8e-3}, {Eigen::Vector3d(-0.4e-3, 1.1e-3, 0.5e-3), 0.7e-3}};
  return clump;
}

geometry::Clump one_sphere(double radius) {
  geometry::Clump clump;
  clump.name = "sphere";
  clump.spheres = {{Eigen::Vector3d::Zero(), radius}};
  return clump;
}

struct Scene {
  dem::MaterialTable materials;
  std::unique_ptr<dem::Engine> engine;
  explicit Scene(const std::vector<geometry::Clump>& clumps) {
    const std::size_t m = materials.add(test_material());
    dem::EngineSettings settings;
    settings.time_step = 1e-5;
    engine = std::make_unique<dem::Engine>(materials, settings);
    for (const auto& clump : clumps) engine->add_template(dem::make_clump_template(clump, materials, m));
  }
  dem::ParticleId add(std::size_t t, const Eigen::Vector3d& x, const Eigen::Quaterniond& q, const Eigen::Vector3d& v,
                      const Eigen::Vector3d& omega) {
    return engine->add_particle({t, x, q, v, omega});
  }
};

/// The spheres of particle p (indices into engine.spheres()).
std::vector<std::size_t> spheres_of(const dem::Engine& engine, std::size_t p) {
  std::vector<std::size_t> result;
  for (std::size_t s = 0; s < engine.spheres().size(); ++s)
    if (engine.spheres().owner[s] == p) result.push_back(s);
  return result;
}

/// Particle p's clump in the world frame, from the engine's sphere positions.
geometry::Clump world_clump(const dem::Engine& engine, std::size_t p) {
  geometry::Clump clump;
  for (std::size_t s : spheres_of(engine, p)) clump.spheres.push_back({engine.spheres().position[s], engine.spheres().radius[s]});
  return clump;
}

/// The template's spheres in its principal frame (as the drag's tables are built).
geometry::Clump principal_clump(const dem::ClumpTemplate& t) {
  geometry::Clump clump;
  for (std::size_t k = 0; k < t.sphere_count(); ++k) clump.spheres.push_back({t.sphere_offsets[k], t.sphere_radii[k]});
  return clump;
}

/// A linear flow u(x) = u0 + G (x - x0) and fluid fraction eps(x) = eps0 + g.(x - x0) at every sphere centre.
struct Field {
  Eigen::Vector3d x0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d u0 = Eigen::Vector3d(0.12, -0.03, 0.05);  // m/s
  Eigen::Matrix3d gradient = (Eigen::Matrix3d() << 0, 20, 0, -5, 0, 10, 3, 0, 0).finished();  // 1/s
  double eps0 = 0.6;
  Eigen::Vector3d eps_gradient = Eigen::Vector3d(100, 50, -30);  // 1/m: eps varies by about +-0.2 across a clump
  std::vector<Eigen::Vector3d> velocity;
  std::vector<double> fraction;
  void sample(const dem::Engine& engine) {
    velocity.clear();
    fraction.clear();
    for (const Eigen::Vector3d& x : engine.spheres().position) {
      velocity.push_back(u0 + gradient * (x - x0));
      fraction.push_back(eps0 + eps_gradient.dot(x - x0));
    }
  }
};

/// U_i = u_s - v_p - omega_p x (x_s - x_p).
Eigen::Vector3d sphere_slip(const dem::Engine& engine, const Field& field, std::size_t s) {
  const std::size_t p = engine.spheres().owner[s];
  const Eigen::Vector3d lever = engine.spheres().position[s] - engine.particles().position[p];
  return field.velocity[s] - engine.particles().velocity[p] - engine.particles().angular_velocity[p].cross(lever);
}

/// Clump quantities computed here: V_s, V, d_V, U_rel = Σ V_s u_s / V - v and eps = Σ V_s eps_s / V.
struct ClumpFlow {
  std::vector<double> share;
  double volume = 0.0, diameter = 0.0, fraction = 0.0;
  Eigen::Vector3d relative_velocity = Eigen::Vector3d::Zero();
};
ClumpFlow clump_flow(const dem::Engine& engine, const Field& field, std::size_t p) {
  const geometry::Clump clump = world_clump(engine, p);
  const std::vector<double> displaced = unresolved::displaced_volumes(clump);
  const auto mass = geometry::compute_mass_properties(clump);
  ClumpFlow result;
  result.volume = mass.volume;
  result.diameter = mass.volume_equivalent_diameter;
  const auto index = spheres_of(engine, p);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < index.size(); ++k) {
    result.share.push_back(displaced[k] / mass.volume);
    mean += result.share[k] * field.velocity[index[k]];
    result.fraction += result.share[k] * field.fraction[index[k]];
  }
  result.relative_velocity = mean - engine.particles().velocity[p];
  return result;
}

std::vector<double> evaluate(unresolved::ParticleDrag& drag, const dem::Engine& engine, const Field& field,
                             unresolved::DragReport* report = nullptr) {
  std::vector<double> beta(engine.spheres().size(), -1.0);
  const auto r = drag.evaluate(engine, field.velocity, field.fraction, beta);
  if (report) *report = r;
  return beta;
}

unresolved::DragSettings settings_for(unresolved::DragLaw law) {
  unresolved::DragSettings settings;
  settings.law = law;
  return settings;
}

const Eigen::Quaterniond kTurn = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()));

// ---------------------------------------------------------------------------------------------------------------------

// A one-sphere template, every law: beta is the force of the corresponding drag/ function over |U|, formed here from
// the pieces (W of Eq. 4, the sphere c_D, Di Felice's factor), at eps = 0.6 and at eps = 1, with and without voidage.
TEST(ParticleDrag, OneSphereEveryLawIsItsDragFunctionOverTheSpeed) {
  const double d = 1e-3;
  Scene scene({one_sphere(d / 2)});
  scene.add(0, Eigen::Vector3d(0.01, 0.02, 0.03), kTurn, Eigen::Vector3d(0.01, -0.02, 0.005), Eigen::Vector3d(40, 0, -30));
  scene.engine->prepare();
  const double volume = std::numbers::pi * d * d * d / 6.0;
  const double rho_area = 0.5 * kWater.density * std::numbers::pi / 4.0 * d * d;  // rho/2 pi/4 d^2
  for (double eps : {0.6, 1.0}) {
    Field field;
    field.eps0 = eps;
    field.eps_gradient.setZero();
    field.sample(*scene.engine);
    const Eigen::Vector3d slip = sphere_slip(*scene.engine, field, 0);  // the sphere sits at its centre: no omega x r
    const double speed = slip.norm();
    const double re = speed * d / kWater.kinematic_viscosity;  // ~ 120
    for (bool voidage : {true, false}) {
      const double e = voidage ? eps : 1.0;
      const double re_s = e * re;  // superficial
      const double factor = drag::voidage_factor(e, re_s);  // Di Felice 1994, eps^(2 - chi)
      // lohse-palzer: an isolated sphere (a = 1): W(Re_S) Morrison(Re_S) rho/2 |U| pi/4 d^2 factor (LP Eq. 2, d_V = d).
      const double lohse_palzer = drag::weighting_factor(drag::WeightCoefficients::table1(), re_s, 1, 1, 1).value *
                                  drag::morrison_cd(re_s) * rho_area * speed * factor;
      const double holzer = drag::holzer_sommerfeld_cd(re_s, drag::ShapeFactors{1, 1, 1}) * rho_area * speed * factor;
      const double schiller = drag::schiller_naumann_cd(re_s) * rho_area * speed * factor;
      const double expected[] = {lohse_palzer, holzer, schiller};
      const unresolved::DragLaw laws[] = {unresolved::DragLaw::lohse_palzer, unresolved::DragLaw::holzer_sommerfeld,
                                          unresolved::DragLaw::schiller_naumann};
      for (int k = 0; k < 3; ++k) {
        auto settings = settings_for(laws[k]);
        settings.voidage_correction = voidage;
        unresolved::ParticleDrag drag(settings, kWater, scene.engine->templates());
        EXPECT_LT(relative_difference(evaluate(drag, *scene.engine, field)[0], expected[k]), kRoundOff)
            << unresolved::drag_law_name(laws[k]) << " eps " << eps << " voidage " << voidage;
      }
    }
    // di-felice: Dallavalle with Di Felice's factor (di_felice_sphere_force); gidaspow: beta V/(1 - eps).
    unresolved::ParticleDrag di_felice(settings_for(unresolved::DragLaw::di_felice), kWater, scene.engine->templates());
    const double di_felice_expected = drag::di_felice_sphere_force(kWater, d, slip, eps).force.norm() / speed;
    EXPECT_LT(relative_difference(evaluate(di_felice, *scene.engine, field)[0], di_felice_expected), kRoundOff) << eps;
    unresolved::ParticleDrag gidaspow(settings_for(unresolved::DragLaw::gidaspow), kWater, scene.engine->templates());
    const double gidaspow_expected = drag::gidaspow_particle_force(kWater, d, volume, slip, eps).coefficient;
    EXPECT_LT(relative_difference(evaluate(gidaspow, *scene.engine, field)[0], gidaspow_expected), kRoundOff) << eps;
  }
}

// eps = 1, Re = |U| d/nu = 1e-3: every law tends to Stokes' 3 pi mu d, within its own deviation at that Re (30-digit
// evaluations of the printed formulas): lohse-palzer W(1e-3) c_D Re/24 = 1.03350 (W = 1.0335: Eq. 4 is a fit, not
// Stokes); holzer-sommerfeld 1 + (3 sqrt(Re) + 0.42 Re)/24 = 1.00397; schiller-naumann and gidaspow (Wen-Yu at eps = 1)
// 1 + 0.15 Re^0.687 = 1.00130; di-felice (Dallavalle) (0.63 sqrt(Re) + 4.8)^2/24 = 0.96799 (its 23.04/Re limit).
TEST(ParticleDrag, OneSphereTendsToStokesAtSmallReynolds) {
  const double d = 1e-3;
  Scene scene({one_sphere(d / 2)});
  scene.add(0, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  scene.engine->prepare();
  Field field;
  field.u0 = Eigen::Vector3d(0.6, 0.0, -0.8) * 1e-3 * kWater.kinematic_viscosity / d;  // Re = 1e-3
  field.gradient.setZero();
  field.eps0 = 1.0;
  field.eps_gradient.setZero();
  field.sample(*scene.engine);
  const double stokes = 3.0 * std::numbers::pi * kWater.density * kWater.kinematic_viscosity * d;
  const struct {
    unresolved::DragLaw law;
    double ratio, tolerance;
  } cases[] = {{unresolved::DragLaw::lohse_palzer, 1.03350395, 1e-7}, {unresolved::DragLaw::holzer_sommerfeld, 1.00397035, 1e-7},
               {unresolved::DragLaw::schiller_naumann, 1.00130344, 1e-7}, {unresolved::DragLaw::di_felice, 0.96798548, 1e-7},
               {unresolved::DragLaw::gidaspow, 1.00130344, 1e-7}};
  for (const auto& c : cases) {
    unresolved::ParticleDrag drag(settings_for(c.law), kWater, scene.engine->templates());
    const double ratio = evaluate(drag, *scene.engine, field)[0] / stokes;
    EXPECT_NEAR(ratio, c.ratio, c.tolerance) << unresolved::drag_law_name(c.law);
    EXPECT_NEAR(ratio, 1.0, 0.035) << unresolved::drag_law_name(c.law);  // all within 3.5 % of Stokes
  }
}

/// The force change descriptor errors of the measured size can cause: per sphere, the largest |F_i(a') - F_i(a_exact)|
/// over a 5 x 5 grid of a' in the box a_sh +- da_sh, a_bs +- da_bs (clipped to [0, 1]; the table's value lies in that
/// box), summed over the spheres (each F_i lies along its own U_i), times 1.05 for what the grid misses between its
/// points. A first-order bound would be useless here: d(a^0.256)/da (Eq. 4, exponent L) is unbounded as a -> 0.
double descriptor_error_bound(const std::vector<drag::SphereFlowState>& exact, const std::vector<double>& eps,
                              const std::vector<double>& da_sh, const std::vector<double>& da_bs, double d_v) {
  const auto table1 = drag::WeightCoefficients::table1();
  auto force = [&](const drag::SphereFlowState& state, std::size_t i) {
    return drag::sphere_partial_force(table1, kWater, d_v, state, {}, drag::LocalVoidage{eps[i]}).force;
  };
  double bound = 0.0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    const Eigen::Vector3d reference = force(exact[i], i);
    double envelope = 0.0;
    for (int u = -2; u <= 2; ++u) {
      for (int v = -2; v <= 2; ++v) {
        drag::SphereFlowState shifted = exact[i];
        shifted.descriptor.a_sh = std::clamp(shifted.descriptor.a_sh + 0.5 * u * da_sh[i], 0.0, 1.0);
        shifted.descriptor.a_bs = std::clamp(shifted.descriptor.a_bs + 0.5 * v * da_bs[i], 0.0, 1.0);
        envelope = std::max(envelope, (force(shifted, i) - reference).norm());
      }
    }
    bound += envelope;
  }
  return 1.05 * bound;
}

struct LohsePalzerCheck {
  double table_vs_code = 0.0;      ///< |F_code - F(table descriptors)| / |F|
  double exact_vs_code = 0.0;      ///< |F_code - F(exact descriptors)| / |F|
  double bound = 0.0;              ///< descriptor_error_bound / |F|
  double largest_descriptor_error = 0.0;
  double torque_vs_code = 0.0;     ///< |T_code - T(table)| / |T|
};

/// Σ_s beta_s U_s of particle p against clump_drag_with_voidage with (a) the descriptors of a DirectionTable built here
/// on the principal-frame spheres, looked up at q^-1 U_rel, and (b) the exact descriptors of the world-frame clump at U_rel.
LohsePalzerCheck check_lohse_palzer(const dem::Engine& engine, const Field& field, const std::vector<double>& beta, std::size_t p) {
  const auto index = spheres_of(engine, p);
  const ClumpFlow flow = clump_flow(engine, field, p);
  const geometry::Clump world = world_clump(engine, p);
  const auto exact = geometry::compute_shadowing(world, flow.relative_velocity);
  const auto a_fs = geometry::compute_surface(world).exposed_fraction;
  const geometry::DirectionTable table(principal_clump(engine.clump_template(engine.particles().template_index[p])), 8);
  std::vector<geometry::SphereShadowing> tabled;
  table.lookup(engine.particles().orientation[p].conjugate() * flow.relative_velocity, tabled);

  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  std::vector<drag::SphereFlowState> with_table, with_exact;
  std::vector<double> eps, da_sh, da_bs;
  LohsePalzerCheck check;
  for (std::size_t k = 0; k < index.size(); ++k) {
    const std::size_t s = index[k];
    const Eigen::Vector3d slip = sphere_slip(engine, field, s);
    const Eigen::Vector3d lever = engine.spheres().position[s] - engine.particles().position[p];
    force += beta[s] * slip;
    torque += lever.cross(beta[s] * slip);
    const double d = 2.0 * world.spheres[k].radius;
    with_table.push_back({{d, std::clamp(tabled[k].a_sh, 0.0, 1.0), std::clamp(tabled[k].a_bs, 0.0, 1.0), a_fs[k]}, slip, lever});
    with_exact.push_back({{d, exact[k].a_sh, exact[k].a_bs, a_fs[k]}, slip, lever});
    eps.push_back(field.fraction[s]);
    da_sh.push_back(std::abs(tabled[k].a_sh - exact[k].a_sh) + 2e-9);  // + the quadratures' tolerance, 1e-9 each
    da_bs.push_back(std::abs(tabled[k].a_bs - exact[k].a_bs) + 2e-9);
    check.largest_descriptor_error = std::max({check.largest_descriptor_error, da_sh.back(), da_bs.back()});
  }
  const auto table1 = drag::WeightCoefficients::table1();
  const auto by_table = drag::clump_drag_with_voidage(table1, kWater, flow.diameter, flow.relative_velocity, with_table, eps);
  const auto by_exact = drag::clump_drag_with_voidage(table1, kWater, flow.diameter, flow.relative_velocity, with_exact, eps);
  const double scale = by_exact.force.norm();
  check.table_vs_code = (force - by_table.force).norm() / scale;
  check.exact_vs_code = (force - by_exact.force).norm() / scale;
  check.bound = descriptor_error_bound(with_exact, eps, da_sh, da_bs, flow.diameter) / scale;
  check.torque_vs_code = (torque - by_table.torque).norm() / by_table.torque.norm();
  return check;
}

// Lohse-Palzer on a three-sphere clump in a sheared, non-uniform stream with rotation and a varying eps, beside a lone
// sphere: the clump's force and torque equal clump_drag_with_voidage (a) with the table's own descriptors to round-off
// (frames, levers, per-sphere voidage wired right) and (b) with the exact descriptors within the bound that the
// measured table-vs-exact descriptor difference at that direction implies; at a table node (U_rel along body x) the
// two agree to the quadratures' tolerance.
TEST(ParticleDrag, LohsePalzerClumpIsTheClumpModelWithItsDescriptors) {
  Scene scene({one_sphere(0.6e-3), three_spheres()});
  scene.add(0, Eigen::Vector3d(0, 0.004, 0), Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.02, 0, 0), Eigen::Vector3d::Zero());
  const auto id = scene.add(1, Eigen::Vector3d(0, 0, 0), kTurn, Eigen::Vector3d(0.01, 0.02, -0.01), Eigen::Vector3d(30, -50, 80));
  scene.engine->prepare();
  Field field;
  field.sample(*scene.engine);
  unresolved::ParticleDrag drag(settings_for(unresolved::DragLaw::lohse_palzer), kWater, scene.engine->templates());
  unresolved::DragReport report;
  const auto beta = evaluate(drag, *scene.engine, field, &report);
  EXPECT_EQ(report.clumps, 2u);
  EXPECT_EQ(report.spheres, 4u);
  EXPECT_EQ(report.clamped + report.skipped + report.without_direction, 0u);
  for (double b : beta) EXPECT_GT(b, 0.0);

  const LohsePalzerCheck generic = check_lohse_palzer(*scene.engine, field, beta, 1);
  std::printf("[ measured ] lohse-palzer, 3 spheres, 8 cells, generic direction: descriptors table-exact %.2e, force |code - "
              "table| %.1e, |code - exact| %.2e (bound %.2e), torque %.1e\n",
              generic.largest_descriptor_error, generic.table_vs_code, generic.exact_vs_code, generic.bound, generic.torque_vs_code);
  EXPECT_LT(generic.table_vs_code, kRoundOff);
  EXPECT_LT(generic.torque_vs_code, kRoundOff);
  EXPECT_LE(generic.exact_vs_code, generic.bound);

  // U_rel along the body's x axis, a node of the table (face centre): set v = ū - q (|U| e_x).
  const ClumpFlow flow = clump_flow(*scene.engine, field, 1);
  const Eigen::Vector3d mean = flow.relative_velocity + scene.engine->particles().velocity[1];
  scene.engine->set_velocity(id, mean - kTurn * Eigen::Vector3d(0.1, 0, 0));
  const auto at_node = check_lohse_palzer(*scene.engine, field, evaluate(drag, *scene.engine, field), 1);
  std::printf("[ measured ] lohse-palzer at a table node: |code - exact| %.1e (bound %.1e)\n", at_node.exact_vs_code, at_node.bound);
  EXPECT_LT(at_node.table_vs_code, kRoundOff);
  EXPECT_LE(at_node.exact_vs_code, at_node.bound);
  EXPECT_LT(at_node.exact_vs_code, 1e-7);
}

// Turning the particle and the flow together by R (about the centre of mass) leaves every beta_s unchanged: the
// descriptors are looked up at q^-1 U_rel, which R does not change.
TEST(ParticleDrag, FrameInvariance) {
  const Eigen::Quaterniond rotation(Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, 0.9, -0.4).normalized()));
  const Eigen::Vector3d centre(0.001, -0.002, 0.003), v(0.01, 0.02, -0.01), omega(30, -50, 80);
  Scene a({three_spheres()}), b({three_spheres()});
  a.add(0, centre, kTurn, v, omega);
  b.add(0, centre, rotation * kTurn, rotation * v, rotation * omega);
  a.engine->prepare();
  b.engine->prepare();
  Field field_a;
  field_a.x0 = centre;
  field_a.sample(*a.engine);
  Field field_b = field_a;  // the same eps at the same spheres, the velocities turned
  for (auto& u : field_b.velocity) u = rotation * u;
  for (std::size_t s = 0; s < 3; ++s)  // the spheres did turn with the particle
    EXPECT_LT((b.engine->spheres().position[s] - centre - rotation * (a.engine->spheres().position[s] - centre)).norm(), 1e-15);
  for (auto law : {unresolved::DragLaw::lohse_palzer, unresolved::DragLaw::holzer_sommerfeld}) {
    unresolved::ParticleDrag drag_a(settings_for(law), kWater, a.engine->templates());
    unresolved::ParticleDrag drag_b(settings_for(law), kWater, b.engine->templates());
    const auto beta_a = evaluate(drag_a, *a.engine, field_a);
    const auto beta_b = evaluate(drag_b, *b.engine, field_b);
    for (std::size_t s = 0; s < 3; ++s) EXPECT_LT(relative_difference(beta_b[s], beta_a[s]), kRoundOff) << unresolved::drag_law_name(law) << s;
  }
}

// Hoelzer-Sommerfeld on the three-sphere clump: Σ_s beta_s = c_D rho/2 |U| pi/4 d_V^2 eps^(2 - chi) with c_D from the
// exact shape factors of the world-frame clump at U_rel, within the bound the table's measured area errors imply
// (first order: d c_D/c_D <= dA_perp/A_perp + 1/2 dA_par/(S/2 - A_par), from the 1/phi_perp and phi_par^-1/2 terms),
// and equal to the table's own factors (built here) to round-off; beta_s shared as V_s/V.
TEST(ParticleDrag, HolzerSommerfeldIsTheCorrelationWithTheClumpsShapeFactors) {
  Scene scene({three_spheres()});
  scene.add(0, Eigen::Vector3d::Zero(), kTurn, Eigen::Vector3d(0.01, 0.02, -0.01), Eigen::Vector3d(30, -50, 80));
  scene.engine->prepare();
  Field field;
  field.sample(*scene.engine);
  unresolved::ParticleDrag drag(settings_for(unresolved::DragLaw::holzer_sommerfeld), kWater, scene.engine->templates());
  const auto beta = evaluate(drag, *scene.engine, field);
  const ClumpFlow flow = clump_flow(*scene.engine, field, 0);
  const geometry::Clump world = world_clump(*scene.engine, 0);
  const double union_area = geometry::compute_surface(world).union_area;
  const auto exact = geometry::compute_shape_factors(world, flow.relative_velocity, flow.diameter, union_area);
  const double speed = flow.relative_velocity.norm();
  const double re = flow.fraction * speed * flow.diameter / kWater.kinematic_viscosity;  // superficial
  auto beta_of = [&](const drag::ShapeFactors& shape) {
    return drag::holzer_sommerfeld_cd(re, shape) * 0.5 * kWater.density * speed * std::numbers::pi / 4.0 * flow.diameter *
           flow.diameter * drag::voidage_factor(flow.fraction, re);
  };
  const double beta_exact = beta_of({exact.sphericity, exact.crosswise_sphericity, exact.lengthwise_sphericity});
  const unresolved::ShapeFactorTable table(principal_clump(scene.engine->clump_template(0)), 8, flow.diameter, union_area);
  const Eigen::Vector3d e_body = scene.engine->particles().orientation[0].conjugate() * flow.relative_velocity;
  const double beta_table = beta_of(table.shape_factors(e_body));
  const auto areas = table.areas(e_body);
  const double bound = 1.1 * (std::abs(areas.crosswise - exact.projected_area) / exact.projected_area +
                              0.5 * std::abs(areas.longitudinal - exact.longitudinal_area) / (union_area / 2 - exact.longitudinal_area)) +
                       2e-9;  // + the areas' quadrature tolerance 1e-9, twice
  double sum = 0.0;
  for (double b : beta) sum += b;
  std::printf("[ measured ] holzer-sommerfeld, 8 cells: A_perp table-exact %.2e, A_par %.2e (relative); beta |code - exact| %.2e "
              "(bound %.2e), |code - table| %.1e\n",
              std::abs(areas.crosswise / exact.projected_area - 1), std::abs(areas.longitudinal / exact.longitudinal_area - 1),
              relative_difference(sum, beta_exact), bound, relative_difference(sum, beta_table));
  EXPECT_LT(relative_difference(sum, beta_table), kRoundOff);
  EXPECT_LE(relative_difference(sum, beta_exact), bound);
  for (std::size_t s = 0; s < 3; ++s) EXPECT_LT(relative_difference(beta[s], sum * flow.share[s]), kRoundOff);
}

// The shape-factor table is the exact geometry at its nodes (the same routines, so to round-off) and even in e.
TEST(ShapeFactorTable, ExactAtNodesAndEvenInTheDirection) {
  const geometry::Clump clump = three_spheres();
  const auto mass = geometry::compute_mass_properties(clump);
  const double union_area = geometry::compute_surface(clump).union_area;
  const unresolved::ShapeFactorTable table(clump, 4, mass.volume_equivalent_diameter, union_area);
  for (const Eigen::Vector3d& e : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(-1, 0.5, -1), Eigen::Vector3d(0, 0, -1)}) {
    const auto exact = geometry::compute_shape_factors(clump, e.normalized(), mass.volume_equivalent_diameter, union_area);
    const auto areas = table.areas(e);
    EXPECT_LT(relative_difference(areas.crosswise, exact.projected_area), kRoundOff);
    EXPECT_LT(relative_difference(areas.longitudinal, exact.longitudinal_area), kRoundOff);
    const auto shape = table.shape_factors(e);
    EXPECT_LT(relative_difference(shape.crosswise_sphericity, exact.crosswise_sphericity), kRoundOff);
    EXPECT_LT(relative_difference(shape.lengthwise_sphericity, exact.lengthwise_sphericity), kRoundOff);
    EXPECT_EQ(shape.sphericity, exact.sphericity);
  }
  const Eigen::Vector3d e(0.3, -0.7, 0.2);
  EXPECT_EQ(table.areas(e).crosswise, table.areas(-e).crosswise);
  EXPECT_EQ(table.areas(e).longitudinal, table.areas(-e).longitudinal);
  EXPECT_THROW((void)table.areas(Eigen::Vector3d::Zero()), std::invalid_argument);
}

// Gidaspow on clumps at a mean eps below and above the switch, and the volume-equivalent sphere laws on the clump:
// beta_clump = the drag/ function's coefficient at the clump's mean eps and d_V, shared as V_s/V.
TEST(ParticleDrag, ClumpLawsAreTheirFunctionsOfTheVolumeEquivalentSphere) {
  Scene scene({three_spheres()});
  scene.add(0, Eigen::Vector3d::Zero(), kTurn, Eigen::Vector3d(0.01, 0.02, -0.01), Eigen::Vector3d(30, -50, 80));
  scene.engine->prepare();
  for (double eps0 : {0.55, 0.9}) {
    Field field;
    field.eps0 = eps0;
    field.eps_gradient *= 0.3;  // keep every eps_s inside (0, 1]
    field.sample(*scene.engine);
    const ClumpFlow flow = clump_flow(*scene.engine, field, 0);
    const auto exchange = drag::gidaspow_particle_force(kWater, flow.diameter, flow.volume, flow.relative_velocity, flow.fraction);
    EXPECT_EQ(exchange.exchange.branch, eps0 < 0.8 ? drag::GidaspowBranch::ergun : drag::GidaspowBranch::wen_yu);
    const double speed = flow.relative_velocity.norm();
    drag::SphereVoidageOptions schiller;
    schiller.sphere_drag.law = drag::SphereDragLaw::schiller_naumann;
    const struct {
      unresolved::DragLaw law;
      double expected;
    } cases[] = {
        {unresolved::DragLaw::gidaspow, exchange.coefficient},
        {unresolved::DragLaw::di_felice, drag::di_felice_sphere_force(kWater, flow.diameter, flow.relative_velocity, flow.fraction).force.norm() / speed},
        {unresolved::DragLaw::schiller_naumann,
         drag::di_felice_sphere_force(kWater, flow.diameter, flow.relative_velocity, flow.fraction, schiller).force.norm() / speed}};
    for (const auto& c : cases) {
      unresolved::ParticleDrag drag(settings_for(c.law), kWater, scene.engine->templates());
      const auto beta = evaluate(drag, *scene.engine, field);
      for (std::size_t s = 0; s < 3; ++s)
        EXPECT_LT(relative_difference(beta[s], c.expected * flow.share[s]), kRoundOff) << unresolved::drag_law_name(c.law) << " " << eps0;
    }
  }
}

// No mean slip but a spinning clump: lohse-palzer uses the direction-averaged descriptors and says so. At zero slip
// beta is its limit |F|/|U| as U -> 0 (the implicit coupling multiplies the slip by it), not 0: Schiller-Naumann's
// clump beta is Stokes' 3 pi mu d_V (1 + 0.15 Re^0.687 at the evaluation floor Re = 1e-6: 1.1e-5 above it) shared by
// volume, gidaspow keeps its finite viscous coefficient, and lohse-palzer spheres at rest relative to the fluid too.
TEST(ParticleDrag, SpinWithoutMeanSlip) {
  Scene scene({three_spheres()});
  const auto id = scene.add(0, Eigen::Vector3d::Zero(), kTurn, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 100));
  scene.engine->prepare();
  Field field;
  field.gradient.setZero();
  field.sample(*scene.engine);
  scene.engine->set_velocity(id, field.u0);  // U_rel = 0 exactly (uniform flow)
  unresolved::ParticleDrag lohse_palzer(settings_for(unresolved::DragLaw::lohse_palzer), kWater, scene.engine->templates());
  unresolved::DragReport report;
  const auto beta = evaluate(lohse_palzer, *scene.engine, field, &report);
  EXPECT_EQ(report.without_direction, 1u);
  for (double b : beta) EXPECT_GT(b, 0.0);
  unresolved::ParticleDrag schiller(settings_for(unresolved::DragLaw::schiller_naumann), kWater, scene.engine->templates());
  Field clear = field;  // ε = 1: no Di Felice factor
  std::fill(clear.fraction.begin(), clear.fraction.end(), 1.0);
  const auto stokes = evaluate(schiller, *scene.engine, clear);
  const double clump_stokes = 3.0 * std::numbers::pi * kWater.density * kWater.kinematic_viscosity * schiller.volume_equivalent_diameter(0);
  for (std::size_t s = 0; s < stokes.size(); ++s) EXPECT_NEAR(stokes[s], clump_stokes * schiller.volume_shares(0)[s], 2e-5 * clump_stokes);
  unresolved::ParticleDrag gidaspow(settings_for(unresolved::DragLaw::gidaspow), kWater, scene.engine->templates());
  for (double b : evaluate(gidaspow, *scene.engine, field)) EXPECT_GT(b, 0.0);
  scene.engine->set_angular_velocity(id, Eigen::Vector3d::Zero());
  for (double b : evaluate(lohse_palzer, *scene.engine, field)) EXPECT_GT(b, 0.0);
}

TEST(ParticleDrag, RejectsBadFluidFractionsVelocitiesAndSettings) {
  Scene scene({three_spheres()});
  scene.add(0, Eigen::Vector3d::Zero(), kTurn, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  scene.engine->prepare();
  Field field;
  field.eps_gradient.setZero();
  field.sample(*scene.engine);
  for (auto law : {unresolved::DragLaw::lohse_palzer, unresolved::DragLaw::gidaspow}) {
    unresolved::ParticleDrag drag(settings_for(law), kWater, scene.engine->templates());
    for (double bad : {0.0, -0.1, 1.0 + 1e-9, std::nan(""), HUGE_VAL}) {
      Field broken = field;
      broken.fraction[2] = bad;
      EXPECT_THROW((void)evaluate(drag, *scene.engine, broken), std::invalid_argument) << bad;
    }
    Field broken = field;
    broken.velocity[1].y() = std::nan("");
    EXPECT_THROW((void)evaluate(drag, *scene.engine, broken), std::invalid_argument);
    std::vector<double> short_beta(2);
    EXPECT_THROW((void)drag.evaluate(*scene.engine, field.velocity, field.fraction, short_beta), std::invalid_argument);
  }
  auto settings = settings_for(unresolved::DragLaw::gidaspow);
  settings.voidage_correction = false;
  EXPECT_THROW((void)unresolved::ParticleDrag(settings, kWater, scene.engine->templates()), std::invalid_argument);
  settings = settings_for(unresolved::DragLaw::lohse_palzer);
  settings.direction_table_cells = 0;
  EXPECT_THROW((void)unresolved::ParticleDrag(settings, kWater, scene.engine->templates()), std::invalid_argument);
  EXPECT_THROW((void)unresolved::ParticleDrag(settings_for(unresolved::DragLaw::di_felice), drag::FluidProperties{0, 1e-6}, scene.engine->templates()),
               std::invalid_argument);
  // Built for other templates than the engine's.
  unresolved::ParticleDrag other(settings_for(unresolved::DragLaw::di_felice), kWater, Scene({one_sphere(1e-3)}).engine->templates());
  EXPECT_THROW((void)evaluate(other, *scene.engine, field), std::logic_error);
}

TEST(ParticleDrag, LawNames) {
  for (auto name : unresolved::drag_law_names()) EXPECT_EQ(unresolved::drag_law_name(*unresolved::find_drag_law(name)), name);
  EXPECT_EQ(unresolved::find_drag_law("gidaspow"), unresolved::DragLaw::gidaspow);
  EXPECT_EQ(unresolved::find_drag_law("lohse-palzer"), unresolved::DragLaw::lohse_palzer);
  EXPECT_FALSE(unresolved::find_drag_law("ergun"));
  EXPECT_EQ(unresolved::drag_law_names().size(), 5u);
}

// Once built, evaluate allocates nothing (the coupling calls it every step), for every law, with clumps of two sizes.
TEST(ParticleDrag, EvaluateAllocatesNothing) {
  Scene scene({one_sphere(0.6e-3), three_spheres()});
  for (int k = 0; k < 6; ++k)
    scene.add(k % 2, Eigen::Vector3d(0.005 * k, 0, 0), kTurn, Eigen::Vector3d(0.01 * k, 0, 0), Eigen::Vector3d(10, 20, 30 * k));
  scene.engine->prepare();
  Field field;
  field.eps_gradient *= 0.01;
  field.sample(*scene.engine);
  std::vector<double> beta(scene.engine->spheres().size());
  g_allocations = 0;  // the counter does see allocations
  g_count_allocations = true;
  std::vector<double> probe(1000, 1.0);
  g_count_allocations = false;
  EXPECT_GT(g_allocations.load(), 0);
  EXPECT_EQ(probe.back(), 1.0);
  for (auto name : unresolved::drag_law_names()) {
    unresolved::ParticleDrag drag(settings_for(*unresolved::find_drag_law(name)), kWater, scene.engine->templates());
    (void)drag.evaluate(*scene.engine, field.velocity, field.fraction, beta);
    g_allocations = 0;
    g_count_allocations = true;
    (void)drag.evaluate(*scene.engine, field.velocity, field.fraction, beta);
    g_count_allocations = false;
    EXPECT_EQ(g_allocations.load(), 0) << name;
  }
}

}  // namespace
