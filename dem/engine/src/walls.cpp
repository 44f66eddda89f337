#include "clumpflow/dem/walls.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <type_traits>
#include <variant>

#include "clumpflow/core/input_error.hpp"
#include "clumpflow/dem/mesh_wall.hpp"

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

namespace {

WallProximity plane_proximity(const PlaneWall& plane, const Eigen::Vector3d& centre) {
  return {true, (centre - plane.point).dot(plane.normal), plane.normal};
}

WallProximity cylinder_proximity(const CylinderWall& cylinder, const Eigen::Vector3d& centre) {
  WallProximity result;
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

// In the meridional half-plane (ρ, u) the frustum is the segment A = (R_min, u_min) to B = (R_max, u_max);
// the closest point of the segment (rims included) gives distance and normal.
WallProximity cone_proximity(const ConeWall& cone, const Eigen::Vector3d& centre) {
  WallProximity result;
  const Eigen::Vector3d relative = centre - cone.axis_point;
  const double axial = relative.dot(cone.axis_direction);
  const Eigen::Vector3d radial = relative - axial * cone.axis_direction;
  const double rho = radial.norm();
  const Eigen::Vector3d outward = rho > 0.0 ? Eigen::Vector3d(radial / rho) : any_perpendicular(cone.axis_direction);
  const Eigen::Vector2d a(cone.radius_at_min, cone.axial_min);
  const Eigen::Vector2d d(cone.radius_at_max - cone.radius_at_min, cone.axial_max - cone.axial_min);
  const Eigen::Vector2d q(rho, axial);
  // Unit normal of the segment towards the particles: (−d_u, d_ρ)/|d| points towards the axis (inside).
  Eigen::Vector2d side = Eigen::Vector2d(-d.y(), d.x()).normalized();
  if (!cone.particles_inside) side = -side;
  const double t = (q - a).dot(d) / d.squaredNorm();
  const Eigen::Vector2d foot = a + std::clamp(t, 0.0, 1.0) * d;
  const Eigen::Vector2d offset = q - foot;
  const double signed_distance = offset.dot(side);
  Eigen::Vector2d normal_2d = side;
  if (t > 0.0 && t < 1.0) {
    result.distance = signed_distance;
  } else {
    // Beyond a rim: the rim circle is the closest feature, reachable from the particle side only.
    if (signed_distance < 0.0) return result;
    result.distance = offset.norm();
    if (result.distance > 0.0) normal_2d = offset / result.distance;
  }
  result.applicable = true;
  result.normal = normal_2d.x() * outward + normal_2d.y() * cone.axis_direction;
  return result;
}

WallProximity mesh_proximity(const MeshWall& mesh, const Eigen::Vector3d& centre) {
  const auto [point, triangle] = mesh.surface->closest_point(centre);
  WallProximity result;
  result.applicable = true;
  result.distance = (centre - point).norm();
  result.normal = result.distance > 0.0 ? Eigen::Vector3d((centre - point) / result.distance)
                                        : mesh.surface->face_normals()[triangle];
  return result;
}

bool parallel(const Eigen::Vector3d& a, const Eigen::Vector3d& unit) { return a.cross(unit).norm() <= 1e-12 * a.norm(); }

bool on_axis(const Eigen::Vector3d& point, const Eigen::Vector3d& axis_point, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d r = point - axis_point;
  return (r - r.dot(axis) * axis).norm() <= 1e-12 * std::max(1.0, r.norm());
}

}  // namespace

WallProximity wall_proximity(const WallShape& shape, const Eigen::Vector3d& centre) {
  return std::visit(
      [&centre](const auto& s) -> WallProximity {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, PlaneWall>) return plane_proximity(s, centre);
        else if constexpr (std::is_same_v<S, CylinderWall>) return cylinder_proximity(s, centre);
        else if constexpr (std::is_same_v<S, ConeWall>) return cone_proximity(s, centre);
        else return mesh_proximity(s, centre);
      },
      shape);
}

WallProximity wall_proximity(const Wall& wall, const Eigen::Vector3d& centre, double time) {
  if (wall.motion.is_static()) return wall_proximity(wall.shape, centre);
  const WallPose pose = wall_pose(wall.motion, time);
  WallProximity result = wall_proximity(wall.shape, pose.to_reference(centre));
  result.normal = pose.direction_to_world(result.normal);
  return result;
}

WallPose wall_pose(const WallMotion& motion, double time) {
  WallPose pose;
  pose.moving = !motion.is_static();
  pose.reference_centre = motion.axis_point;
  pose.centre = motion.axis_point + time * motion.velocity;
  pose.velocity = motion.velocity;
  pose.angular_velocity = motion.angular_velocity;
  const double rate = motion.angular_velocity.norm();
  if (rate > 0.0) pose.rotation = Eigen::AngleAxisd(rate * time, motion.angular_velocity / rate).toRotationMatrix();
  return pose;
}

double wall_displacement_bound(const Wall& wall, double elapsed) {
  const WallMotion& m = wall.motion;
  if (m.is_static() || elapsed <= 0.0) return 0.0;
  const double infinite = std::numeric_limits<double>::infinity();
  const bool rotating = !m.angular_velocity.isZero(0.0);
  return std::visit(
      [&](const auto& s) -> double {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, PlaneWall>) {
          // In-plane sliding and spinning about the normal leave a plane in place.
          if (rotating && !parallel(m.angular_velocity, s.normal)) return infinite;
          return std::abs(m.velocity.dot(s.normal)) * elapsed;
        } else if constexpr (std::is_same_v<S, MeshWall>) {
          return (m.velocity.norm() + m.angular_velocity.norm() * s.surface->reach_from(m.axis_point)) * elapsed;
        } else {
          // Cylinder or cone: sliding along and spinning about its own axis leave it in place.
          if (rotating && (!parallel(m.angular_velocity, s.axis_direction) || !on_axis(m.axis_point, s.axis_point, s.axis_direction)))
            return infinite;
          const Eigen::Vector3d across = m.velocity - m.velocity.dot(s.axis_direction) * s.axis_direction;
          bool slides_in_place = false;  // an endless cylinder sliding along its axis
          if constexpr (std::is_same_v<S, CylinderWall>)
            slides_in_place = !std::isfinite(s.axial_min) && !std::isfinite(s.axial_max);
          return (slides_in_place ? across.norm() : m.velocity.norm()) * elapsed;
        }
      },
      wall.shape);
}

void validate_wall(const Wall& wall) {
  const std::string source = fmt::format("wall '{}'", wall.name);
  const WallMotion& motion = wall.motion;
  if (!motion.velocity.allFinite() || !motion.angular_velocity.allFinite() || !motion.axis_point.allFinite())
    throw_input_error(source, "motion", vector_text(motion.velocity) + ", " + vector_text(motion.angular_velocity),
                      "a finite velocity, angular velocity and axis point");
  const auto require_range = [&source](double low, double high) {
    if (std::isnan(low) || std::isnan(high) || !(low < high))
      throw_input_error(source, "axial_range", fmt::format("[{}, {}]", low, high), "axial_min < axial_max");
  };
  if (const auto* plane = std::get_if<PlaneWall>(&wall.shape)) {
    if (!plane->point.allFinite()) throw_input_error(source, "point", vector_text(plane->point), "a finite point");
    require_direction(plane->normal, source, "normal");
  } else if (const auto* cylinder = std::get_if<CylinderWall>(&wall.shape)) {
    if (!cylinder->axis_point.allFinite())
      throw_input_error(source, "axis_point", vector_text(cylinder->axis_point), "a finite point");
    require_direction(cylinder->axis_direction, source, "axis_direction");
    if (!std::isfinite(cylinder->radius) || cylinder->radius <= 0.0)
      throw_input_error(source, "radius", fmt::format("{}", cylinder->radius), "a radius > 0 (m)");
    require_range(cylinder->axial_min, cylinder->axial_max);
  } else if (const auto* cone = std::get_if<ConeWall>(&wall.shape)) {
    if (!cone->axis_point.allFinite())
      throw_input_error(source, "axis_point", vector_text(cone->axis_point), "a finite point");
    require_direction(cone->axis_direction, source, "axis_direction");
    if (!std::isfinite(cone->axial_min) || !std::isfinite(cone->axial_max))
      throw_input_error(source, "axial_range", fmt::format("[{}, {}]", cone->axial_min, cone->axial_max),
                        "a finite range");
    require_range(cone->axial_min, cone->axial_max);
    for (const double r : {cone->radius_at_min, cone->radius_at_max})
      if (!std::isfinite(r) || r < 0.0) throw_input_error(source, "radius", fmt::format("{}", r), "radii >= 0 (m)");
  } else {
    const auto& mesh = std::get<MeshWall>(wall.shape);
    if (!mesh.surface) throw_input_error(source, "mesh", "none", "a triangle surface");
  }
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
    walls[static_cast<std::size_t>(2 * axis)] = {fmt::format("{}.{}-", name, axis_names[axis]), PlaneWall{low, unit}, material, {}};
    walls[static_cast<std::size_t>(2 * axis + 1)] = {fmt::format("{}.{}+", name, axis_names[axis]), PlaneWall{high, -unit},
                                                     material, {}};
  }
  return walls;
}

}  // namespace clumpflow::dem
