#include "clumpflow/dem/walls.hpp"

#include <cmath>
#include <fmt/format.h>

#include "clumpflow/core/input_error.hpp"

namespace clumpflow::dem {
namespace {

std::string vector_text(const Eigen::Vector3d& v) { return fmt::format("({}, {}, {})", v.x(), v.y(), v.z()); }

void require_direction(const Eigen::Vector3d& v, const std::string& source, const char* key) {
  if (!v.allFinite() || std::abs(v.norm() - 1.0) > 1e-9)
    throw_input_error(source, key, vector_text(v), "a finite unit vector");
}

/// A unit vector perpendicular to the unit vector u.
Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& u) {
  const Eigen::Vector3d trial = std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return (trial - trial.dot(u) * u).normalized();
}

}  // namespace

WallProximity wall_proximity(const WallShape& shape, const Eigen::Vector3d& centre) {
  WallProximity result;
  if (const auto* plane = std::get_if<PlaneWall>(&shape)) {
    result.applicable = true;
    result.distance = (centre - plane->point).dot(plane->normal);
    result.normal = plane->normal;
    return result;
  }
  const auto& cylinder = std::get<CylinderWall>(shape);
  const Eigen::Vector3d relative = centre - cylinder.axis_point;
  const double axial = relative.dot(cylinder.axis_direction);
  if (axial < cylinder.axial_min || axial > cylinder.axial_max) return result;
  result.applicable = true;
  const Eigen::Vector3d radial = relative - axial * cylinder.axis_direction;
  const double rho = radial.norm();
  const Eigen::Vector3d outward = rho > 0.0 ? Eigen::Vector3d(radial / rho) : any_perpendicular(cylinder.axis_direction);
  if (cylinder.particles_inside) {
    result.distance = cylinder.radius - rho;
    result.normal = -outward;
  } else {
    result.distance = rho - cylinder.radius;
    result.normal = outward;
  }
  return result;
}

void validate_wall(const Wall& wall) {
  const std::string source = fmt::format("wall '{}'", wall.name);
  if (const auto* plane = std::get_if<PlaneWall>(&wall.shape)) {
    if (!plane->point.allFinite()) throw_input_error(source, "point", vector_text(plane->point), "a finite point");
    require_direction(plane->normal, source, "normal");
    return;
  }
  const auto& cylinder = std::get<CylinderWall>(wall.shape);
  if (!cylinder.axis_point.allFinite())
    throw_input_error(source, "axis_point", vector_text(cylinder.axis_point), "a finite point");
  require_direction(cylinder.axis_direction, source, "axis_direction");
  if (!std::isfinite(cylinder.radius) || cylinder.radius <= 0.0)
    throw_input_error(source, "radius", fmt::format("{}", cylinder.radius), "a radius > 0 (m)");
  if (std::isnan(cylinder.axial_min) || std::isnan(cylinder.axial_max) || !(cylinder.axial_min < cylinder.axial_max))
    throw_input_error(source, "axial_range", fmt::format("[{}, {}]", cylinder.axial_min, cylinder.axial_max),
                      "axial_min < axial_max");
}

std::array<Wall, 6> make_box(const Eigen::Vector3d& low, const Eigen::Vector3d& high, std::size_t material,
                             const std::string& name) {
  if (!low.allFinite() || !high.allFinite() || !(low.array() < high.array()).all())
    throw_input_error(fmt::format("box '{}'", name), "", vector_text(low) + " to " + vector_text(high),
                      "finite corners with low < high on every axis");
  std::array<Wall, 6> walls;
  const char* axis_names[3] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d unit = Eigen::Vector3d::Unit(axis);
    walls[static_cast<std::size_t>(2 * axis)] = {fmt::format("{}.{}-", name, axis_names[axis]), PlaneWall{low, unit}, material};
    walls[static_cast<std::size_t>(2 * axis + 1)] = {fmt::format("{}.{}+", name, axis_names[axis]), PlaneWall{high, -unit},
                                                     material};
  }
  return walls;
}

}  // namespace clumpflow::dem
