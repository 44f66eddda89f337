#include "clumpflow/geometry/shadowing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "adaptive_quadrature.hpp"
#include "ring_quadrature.hpp"

namespace clumpflow::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

/// Sphere j seen from sphere i in the frame (axis = -e, u, v): transverse offset and streamwise lag.
struct ShadowCaster {
  double transverse_angle = 0.0;  ///< psi_j of the projected centre offset
  double transverse_distance = 0.0;  ///< D
  double streamwise_offset = 0.0;  ///< delta = (c_j - c_i).e
  double radius = 0.0;
};

/// A point p of sphere i is hidden by sphere j when its upstream ray p - t e meets sphere j, i.e.
/// p lies in sphere j or in the half-cylinder of radius r_j downstream of c_j. On the ring at polar
/// angle theta about -e (rho = r sin(theta), lag Delta = delta + r cos(theta) of c_j behind p) that is
/// |q - c_j,perp|^2 < R^2 with R^2 = r_j^2 (Delta <= 0) or r_j^2 - Delta^2 (Delta > 0): one arc.
void append_shadow_arcs(const std::vector<ShadowCaster>& casters, double r, double theta, std::vector<detail::Arc>& arcs) {
  const double rho = r * std::sin(theta);
  for (const ShadowCaster& caster : casters) {
    const double lag = caster.streamwise_offset + r * std::cos(theta);
    const double reach_squared = lag <= 0.0 ? caster.radius * caster.radius : caster.radius * caster.radius - lag * lag;
    if (reach_squared <= 0.0) continue;
    const double D = caster.transverse_distance;
    if (rho * D <= 1e-300) {
      if (rho * rho + D * D < reach_squared) arcs.push_back({0.0, kPi});
      continue;
    }
    detail::Arc arc;
    if (detail::arc_where_cosine_exceeds(caster.transverse_angle, (rho * rho + D * D - reach_squared) / (2.0 * rho * D), arc)) {
      arcs.push_back(arc);
    }
  }
}

/// Polar angles where an arc of the shadow can appear, vanish or switch from the sphere to the cylinder part.
void append_shadow_break_points(const std::vector<ShadowCaster>& casters, double r, std::vector<double>& points) {
  for (const ShadowCaster& caster : casters) {
    const double D = caster.transverse_distance;
    for (const double rho : {D + caster.radius, std::abs(D - caster.radius)}) {
      if (rho < r) points.push_back(std::asin(rho / r));
    }
    if (std::abs(caster.streamwise_offset) < r) points.push_back(std::acos(-caster.streamwise_offset / r));
    // circle where the ring meets sphere j itself (law of cosines in the plane of c_i, c_j and -e)
    const double L = std::hypot(D, caster.streamwise_offset);
    if (L > 0.0 && L < r + caster.radius && L > std::abs(r - caster.radius)) {
      const double alpha = std::acos(std::clamp((r * r + L * L - caster.radius * caster.radius) / (2.0 * r * L), -1.0, 1.0));
      const double beta = std::acos(std::clamp(-caster.streamwise_offset / L, -1.0, 1.0));
      points.insert(points.end(), {beta - alpha, beta + alpha, alpha - beta});
    }
  }
}

double front_exposure(const Clump& clump, std::size_t i, const Eigen::Vector3d& e, const ShadowingOptions& options) {
  if (detail::caps_on_sphere(clump, i).fully_hidden) return 0.0;
  const Sphere& self = clump.spheres[i];
  const double r = self.radius;
  const detail::RingFrame frame = detail::make_ring_frame(-e);
  std::vector<ShadowCaster> casters;
  for (std::size_t j = 0; j < clump.spheres.size(); ++j) {
    if (j == i) continue;
    const Sphere& other = clump.spheres[j];
    const Eigen::Vector3d offset = other.centre - self.centre;
    const double du = offset.dot(frame.u);
    const double dv = offset.dot(frame.v);
    const double D = std::hypot(du, dv);
    const double delta = offset.dot(e);
    if (D >= r + other.radius) continue;       // shadows do not meet in projection
    if (delta - other.radius >= 0.0) continue;  // wholly downstream of the front hemisphere
    casters.push_back({std::atan2(dv, du), D, delta, other.radius});
  }
  if (casters.empty()) return 1.0;
  std::vector<double> breaks;
  append_shadow_break_points(casters, r, breaks);
  std::vector<detail::Arc> arcs;
  const bool flux_weighted = options.variant == ShadowingVariant::flux_weighted;
  auto ring = [&](double theta) {
    arcs.clear();
    append_shadow_arcs(casters, r, theta, arcs);
    const double visible = detail::visible_length(arcs);
    // model.md: weight max(0, -n.e) = cos(theta) over pi r^2, or unweighted over 2 pi r^2
    const double weight = flux_weighted ? std::cos(theta) * std::sin(theta) / kPi : std::sin(theta) / (2.0 * kPi);
    return std::array<double, 1>{weight * visible};
  };
  const double value = detail::integrate_adaptive<1>(ring, 0.0, kPi / 2.0, breaks, options.absolute_tolerance).value[0];
  return std::clamp(value, 0.0, 1.0);
}

Eigen::Vector3d unit(const Eigen::Vector3d& direction) {
  const double norm = direction.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) throw std::invalid_argument("flow direction must be finite and non-zero");
  return direction / norm;
}

}  // namespace

double incident_exposure(const Clump& clump, std::size_t sphere, const Eigen::Vector3d& unit_direction, const ShadowingOptions& options) {
  return front_exposure(clump, sphere, unit_direction, options);
}

std::vector<SphereShadowing> compute_shadowing(const Clump& clump, const Eigen::Vector3d& direction, const ShadowingOptions& options) {
  const Eigen::Vector3d e = unit(direction);
  std::vector<SphereShadowing> result(clump.spheres.size());
  for (std::size_t i = 0; i < clump.spheres.size(); ++i) {
    result[i].a_sh = front_exposure(clump, i, e, options);
    result[i].a_bs = front_exposure(clump, i, -e, options);
  }
  return result;
}

std::vector<double> streamwise_positions(const Clump& clump, const Eigen::Vector3d& direction) {
  const Eigen::Vector3d e = unit(direction);
  double lead = std::numeric_limits<double>::infinity();
  for (const Sphere& sphere : clump.spheres) lead = std::min(lead, sphere.centre.dot(e));
  std::vector<double> positions;
  for (const Sphere& sphere : clump.spheres) positions.push_back(sphere.centre.dot(e) - lead);
  return positions;
}

}  // namespace clumpflow::geometry
