#pragma once
/// @brief Static walls: planes (a box is six), and cylinders (inner or outer surface, optionally finite).
/// A wall acts on a sphere like a sphere of infinite radius and mass (R* = r, m* = clump mass), the
/// usual DEM convention (LIGGGHTS fix wall/gran); a curved wall's own curvature is not in R*.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <variant>

namespace clumpflow::dem {

/// Half-space wall: particles live on the side the normal points to.
struct PlaneWall {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit, towards the particles
};

/// Cylinder of radius `radius` about the line through `axis_point` along `axis_direction`; contact only
/// where the axial coordinate (x − axis_point)·axis_direction lies in [axial_min, axial_max] (no end caps:
/// add planes for those).
struct CylinderWall {
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_direction = Eigen::Vector3d::UnitZ();  ///< unit
  double radius = 0.0;                                        ///< m
  bool particles_inside = true;  ///< true: a container; false: a rod the particles flow around
  double axial_min = -std::numeric_limits<double>::infinity();
  double axial_max = std::numeric_limits<double>::infinity();
};

using WallShape = std::variant<PlaneWall, CylinderWall>;

struct Wall {
  std::string name;
  WallShape shape;
  std::size_t material = 0;  ///< index in the MaterialTable
};

/// Where a sphere centre is relative to a wall surface.
struct WallProximity {
  bool applicable = false;  ///< false outside a cylinder's axial range
  double distance = 0.0;    ///< m, from the centre to the surface, positive on the particle side
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit, from the surface towards the centre
};

[[nodiscard]] WallProximity wall_proximity(const WallShape& shape, const Eigen::Vector3d& centre);

/// Throws InputError (naming the wall) for a non-unit or non-finite normal/axis, radius <= 0, or empty range.
void validate_wall(const Wall& wall);

/// The six inward planes of the axis-aligned box [low, high], named "<name>.x-", "<name>.x+", ...
[[nodiscard]] std::array<Wall, 6> make_box(const Eigen::Vector3d& low, const Eigen::Vector3d& high,
                                           std::size_t material, const std::string& name = "box");

}  // namespace clumpflow::dem
