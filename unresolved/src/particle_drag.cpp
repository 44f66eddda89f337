// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/unresolved/particle_drag.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "clumpflow/geometry/mass_properties.hpp"
#include "clumpflow/geometry/surface.hpp"
#include "clumpflow/unresolved/displaced_volume.hpp"

namespace clumpflow::unresolved {
namespace {

constexpr std::array<std::string_view, 5> kNames{"lohse-palzer", "holzer-sommerfeld", "schiller-naumann", "di-felice", "gidaspow"};

/// The template's spheres in its principal frame (the frame of q and of the sphere offsets).
geometry::Clump principal_clump(const dem::ClumpTemplate& t) {
  geometry::Clump clump;
  clump.name = t.name;
  for (std::size_t k = 0; k < t.sphere_count(); ++k) clump.spheres.push_back({t.sphere_offsets[k], t.sphere_radii[k]});
  return clump;
}

/// a_sh and a_bs averaged over all directions [ours: the descriptors of a clump that sees no mean flow]: the table's
/// nodes with the trapezoid weights of each gnomonic face times its solid-angle density (1 + a^2 + b^2)^(-3/2).
std::vector<geometry::SphereShadowing> direction_mean(const geometry::DirectionTable& table) {
  const int n = table.cells_per_face();
  std::vector<geometry::SphereShadowing> mean(table.sphere_count()), node;
  double total = 0.0;
  for (int face = 0; face < 6; ++face) {
    const int major = face / 2;
    for (int j = 0; j <= n; ++j) {
      for (int i = 0; i <= n; ++i) {
        const double a = -1.0 + 2.0 * i / n, b = -1.0 + 2.0 * j / n;
        Eigen::Vector3d e = Eigen::Vector3d::Zero();
        e[major] = face % 2 == 0 ? 1.0 : -1.0;
        e[(major + 1) % 3] = a;
        e[(major + 2) % 3] = b;
        const double weight = (i == 0 || i == n ? 0.5 : 1.0) * (j == 0 || j == n ? 0.5 : 1.0) / std::pow(1.0 + a * a + b * b, 1.5);
        table.lookup(e, node);
        for (std::size_t k = 0; k < mean.size(); ++k) {
          mean[k].a_sh += weight * node[k].a_sh;
          mean[k].a_bs += weight * node[k].a_bs;
        }
        total += weight;
      }
    }
  }
  for (auto& m : mean) {
    m.a_sh = std::clamp(m.a_sh / total, 0.0, 1.0);
    m.a_bs = std::clamp(m.a_bs / total, 0.0, 1.0);
  }
  return mean;
}

}  // namespace

std::optional<DragLaw> find_drag_law(std::string_view name) {
  for (std::size_t k = 0; k < kNames.size(); ++k)
    if (kNames[k] == name) return static_cast<DragLaw>(k);
  return std::nullopt;
}

std::string_view drag_law_name(DragLaw law) { return kNames.at(static_cast<std::size_t>(law)); }

std::span<const std::string_view> drag_law_names() { return kNames; }

ParticleDrag::ParticleDrag(const DragSettings& settings, const drag::FluidProperties& fluid,
                           std::span<const dem::ClumpTemplate> templates)
    : settings_(settings), fluid_(fluid) {
  drag::check_fluid("particle drag", fluid);
  if (settings.direction_table_cells < 1)
    throw std::invalid_argument(fmt::format("particle drag: direction_table_cells = {} must be >= 1", settings.direction_table_cells));
  if (!settings.voidage_correction && (settings.law == DragLaw::di_felice || settings.law == DragLaw::gidaspow))
    throw std::invalid_argument(fmt::format("particle drag: {} is a voidage law; voidage_correction = false does not apply to it",
                                            drag_law_name(settings.law)));
  const bool lohse_palzer = settings.law == DragLaw::lohse_palzer;
  const bool holzer_sommerfeld = settings.law == DragLaw::holzer_sommerfeld;
  std::size_t largest = 0;
  for (const dem::ClumpTemplate& source : templates) {
    const geometry::Clump clump = principal_clump(source);
    TemplateData t;
    t.spheres = source.sphere_count();
    largest = std::max(largest, t.spheres);
    const std::vector<double> displaced = displaced_volumes(clump);  // V_s (displaced_volume.hpp)
    for (double v : displaced) t.volume += v;
    t.volume_equivalent_diameter = std::cbrt(6.0 * t.volume / std::numbers::pi);  // d_V = (6V/pi)^(1/3)
    for (std::size_t k = 0; k < t.spheres; ++k) {
      t.volume_share.push_back(displaced[k] / t.volume);
      t.diameter.push_back(2.0 * source.sphere_radii[k]);
    }
    if (lohse_palzer) {
      if (t.spheres == 1) {
        t.exposed_fraction = {1.0};  // an isolated sphere: a_sh = a_bs = a_fs = 1 (docs/conventions.md §5)
      } else {
        t.exposed_fraction = geometry::compute_surface(clump).exposed_fraction;  // a_fs, direction-free
        geometry::ShadowingOptions options;
        options.variant = settings.shadowing;
        t.directions.emplace(clump, settings.direction_table_cells, options);
        t.mean_shadowing = direction_mean(*t.directions);
      }
    }
    if (holzer_sommerfeld && t.spheres > 1) {
      const double union_area = geometry::compute_surface(clump).union_area;
      t.shape.emplace(clump, settings.direction_table_cells, t.volume_equivalent_diameter, union_area);
    }
    templates_.push_back(std::move(t));
  }
  shadowing_.reserve(largest);
}

DragReport ParticleDrag::evaluate(const dem::Engine& engine, std::span<const Eigen::Vector3d> fluid_velocity,
                                  std::span<const double> void_fraction, std::span<double> beta) {
  const dem::Particles& particles = engine.particles();
  const dem::Spheres& spheres = engine.spheres();
  if (fluid_velocity.size() != spheres.size() || void_fraction.size() != spheres.size() || beta.size() != spheres.size())
    throw std::invalid_argument(fmt::format("particle drag: {} spheres, but {} fluid velocities, {} fluid fractions and {} coefficients",
                                            spheres.size(), fluid_velocity.size(), void_fraction.size(), beta.size()));
  const auto& engine_templates = engine.templates();
  bool same_templates = engine_templates.size() == templates_.size();
  for (std::size_t t = 0; same_templates && t < templates_.size(); ++t) same_templates = engine_templates[t].sphere_count() == templates_[t].spheres;
  if (!same_templates) throw std::logic_error("particle drag: the engine's clump templates are not those the drag was built for");

  DragReport report;
  report.clumps = particles.size();
  report.spheres = spheres.size();
  std::size_t first = 0;  // the engine keeps each clump's spheres together, in template order
  for (std::size_t p = 0; p < particles.size(); ++p) {
    const TemplateData& t = templates_[particles.template_index[p]];
    if (first + t.spheres > spheres.size()) throw std::logic_error("particle drag: the engine's sphere arrays are stale (call prepare())");
    // Σ V_s x_s / V formed as x_0 + Σ (V_s/V)(x_s - x_0): exact for a uniform field (no spurious U_rel from round-off).
    const Eigen::Vector3d& base_velocity = fluid_velocity[first];
    const double base_fraction = void_fraction[first];
    Eigen::Vector3d velocity_offset = Eigen::Vector3d::Zero();
    double fraction_offset = 0.0;
    for (std::size_t k = 0; k < t.spheres; ++k) {
      const std::size_t s = first + k;
      if (spheres.owner[s] != p || spheres.local_index[s] != k)
        throw std::logic_error("particle drag: the engine's sphere arrays are stale (call prepare())");
      const Eigen::Vector3d& u = fluid_velocity[s];
      if (!u.allFinite())
        throw std::invalid_argument(fmt::format("particle drag: fluid velocity at sphere {} = ({}, {}, {}) must be finite", s, u.x(), u.y(), u.z()));
      const double eps = void_fraction[s];
      if (!(std::isfinite(eps) && eps > 0.0 && eps <= 1.0))
        throw std::invalid_argument(fmt::format("particle drag: fluid fraction at sphere {} = {} must be in (0, 1]", s, eps));
      report.smallest_void_fraction = std::min(report.smallest_void_fraction, eps);
      velocity_offset += t.volume_share[k] * (u - base_velocity);
      fraction_offset += t.volume_share[k] * (eps - base_fraction);
    }
    const Eigen::Vector3d relative_velocity = base_velocity + velocity_offset - particles.velocity[p];  // Σ V_s u_s / V - v_p
    const double mean_fraction = std::clamp(base_fraction + fraction_offset, std::numeric_limits<double>::min(), 1.0);  // Σ V_s eps_s / V
    if (settings_.law == DragLaw::lohse_palzer) {
      lohse_palzer(t, engine, p, first, relative_velocity, fluid_velocity, void_fraction, beta, report);
    } else {
      const double clump = clump_beta(t, particles.orientation[p], relative_velocity, mean_fraction, report);
      for (std::size_t k = 0; k < t.spheres; ++k) beta[first + k] = clump * t.volume_share[k];  // beta_s = beta V_s / V
    }
    first += t.spheres;
  }
  if (first != spheres.size()) throw std::logic_error("particle drag: the engine's sphere arrays are stale (call prepare())");
  return report;
}

}  // namespace clumpflow::unresolved
