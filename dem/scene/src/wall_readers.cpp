// One reader per wall type (wall_readers.hpp). Directions are normalised; a zero vector is refused.
#include "clumpflow/dem_scene/wall_readers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

namespace clumpflow::dem_scene {
namespace {

Eigen::Vector3d read_direction(const SceneNode& node) {
  const Eigen::Vector3d v = node.as_vector3();
  if (v.norm() == 0.0) node.fail("a non-zero direction [x, y, z]");
  return v.normalized();
}

}  // namespace

std::vector<dem::Wall> read_plane_wall(const WallContext& wall) {
  wall.node.allow_only({"type", "material", "point", "normal"});
  dem::PlaneWall plane;
  plane.point = wall.node.required("point").as_vector3();
  plane.normal = read_direction(wall.node.required("normal"));
  return {dem::Wall{wall.name, plane, wall.material}};
}

std::vector<dem::Wall> read_box_wall(const WallContext& wall) {
  wall.node.allow_only({"type", "material", "low", "high", "open"});
  const Eigen::Vector3d low = wall.node.required("low").as_vector3();
  const SceneNode high_node = wall.node.required("high");
  const Eigen::Vector3d high = high_node.as_vector3();
  if (!(low.array() < high.array()).all()) high_node.fail("corners with low < high on every axis");
  std::vector<std::string> open;
  if (const auto faces = wall.node.optional("open")) {
    for (const SceneNode& face : faces->elements()) {
      const std::string name = face.as_choice({"x-", "x+", "y-", "y+", "z-", "z+"});
      if (std::find(open.begin(), open.end(), name) != open.end()) face.fail("each face once");
      open.push_back(name);
    }
  }
  std::vector<dem::Wall> walls;
  for (dem::Wall& face : dem::make_box(low, high, wall.material, wall.name)) {
    const std::string suffix = face.name.substr(face.name.size() - 2);  // make_box names faces "<name>.x-" ...
    if (std::find(open.begin(), open.end(), suffix) == open.end()) walls.push_back(std::move(face));
  }
  return walls;
}

std::vector<dem::Wall> read_cylinder_wall(const WallContext& wall) {
  wall.node.allow_only({"type", "material", "axis_point", "axis_direction", "radius", "particles", "axial_range"});
  dem::CylinderWall cylinder;
  cylinder.axis_point = wall.node.required("axis_point").as_vector3();
  cylinder.axis_direction = read_direction(wall.node.required("axis_direction"));
  cylinder.radius = wall.node.required("radius").as_positive();
  if (const auto side = wall.node.optional("particles")) cylinder.particles_inside = side->as_choice({"inside", "outside"}) == "inside";
  if (const auto range = wall.node.optional("axial_range")) {
    const auto values = range->as_numbers(2);
    if (values.size() != 2 || !(values[0] < values[1])) range->fail("[min, max] with min < max (m along the axis)");
    cylinder.axial_min = values[0];
    cylinder.axial_max = values[1];
  }
  return {dem::Wall{wall.name, cylinder, wall.material}};
}

const std::vector<WallType>& wall_readers() {
  static const std::vector<WallType> types = {
      {"plane", read_plane_wall},
      {"box", read_box_wall},
      {"cylinder", read_cylinder_wall},
  };
  return types;
}

}  // namespace clumpflow::dem_scene
