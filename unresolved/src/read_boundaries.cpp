// SPDX-License-Identifier: BSD-3-Clause
// boundaries: one entry per side of the box, `x-` ... `z+` (none on a periodic axis), mapped to flow::FaceBoundary and
// checked with FlowBoundaries::validate, whose refusals are placed at the face they name.
#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "scene_readers.hpp"

namespace clumpflow::unresolved::detail {
namespace {

constexpr std::array<std::array<const char*, 2>, 3> kFaceKeys = {{{"x-", "x+"}, {"y-", "y+"}, {"z-", "z+"}}};

/// Where on a face normal to `axis` a patch may lie: the grid's extent along its two tangential axes.
struct FaceExtent {
  std::array<int, 2> axes{};
  std::array<double, 2> low{}, high{};
  [[nodiscard]] std::string text() const {
    return fmt::format("{} in [{}, {}] m, {} in [{}, {}] m", axis_letter(axes[0]), low[0], high[0], axis_letter(axes[1]), low[1],
                       high[1]);
  }
};

FaceExtent face_extent(const UnresolvedScene& scene, int axis) {
  FaceExtent extent;
  extent.axes = flow::tangential_axes(axis);
  for (std::size_t k = 0; k < 2; ++k) {
    const flow::StretchedAxis& tangential = scene.axes[static_cast<std::size_t>(extent.axes[k])];
    extent.low[k] = tangential.faces.front();
    extent.high[k] = tangential.faces.back();
  }
  return extent;
}

std::array<double, 2> read_pair(const SceneNode& node, std::string_view what) {
  const auto values = node.as_numbers(2);
  if (values.size() != 2) node.fail(fmt::format("{} [a, b] (the face's tangential coordinates, m)", what));
  return {values[0], values[1]};
}

/// An inlet velocity must point into the box: its normal component > 0 on a low side, < 0 on a high side.
Eigen::Vector3d read_inflow_velocity(const SceneNode& node, int axis, int side) {
  const Eigen::Vector3d velocity = node.as_vector3();
  const double inward = side == 0 ? velocity[axis] : -velocity[axis];
  if (!(inward > 0.0))
    node.fail(fmt::format("a velocity into the box (its {} component {} 0 on {})", axis_letter(axis), side == 0 ? ">" : "<",
                          kFaceKeys[static_cast<std::size_t>(axis)][static_cast<std::size_t>(side)]));
  return velocity;
}

flow::InletPatch read_patch(const SceneNode& node, int axis, int side, const FaceExtent& face) {
  node.require_map("patch keys, {shape: rectangle, low, high, velocity, ramp_time} or {shape: disc, centre, radius, velocity, ramp_time}");
  flow::InletPatch patch;
  const std::string shape = node.required("shape").as_choice({"rectangle", "disc"});
  const auto inside = [&](const std::array<double, 2>& point, double margin) {
    return point[0] - margin >= face.low[0] && point[0] + margin <= face.high[0] && point[1] - margin >= face.low[1] &&
           point[1] + margin <= face.high[1];
  };
  if (shape == "rectangle") {
    node.allow_only({"shape", "low", "high", "velocity", "ramp_time"});
    patch.shape = flow::InletPatch::Shape::rectangle;
    const SceneNode low = node.required("low");
    patch.low = read_pair(low, "a corner");
    if (!inside(patch.low, 0.0)) low.fail(fmt::format("a corner on the face ({})", face.text()));
    const SceneNode high = node.required("high");
    patch.high = read_pair(high, "a corner");
    if (!(patch.high[0] > patch.low[0] && patch.high[1] > patch.low[1])) high.fail("a corner above 'low' in both coordinates");
    if (!inside(patch.high, 0.0)) high.fail(fmt::format("a corner on the face ({})", face.text()));
  } else {
    node.allow_only({"shape", "centre", "radius", "velocity", "ramp_time"});
    patch.shape = flow::InletPatch::Shape::disc;
    const SceneNode centre = node.required("centre");
    patch.centre = read_pair(centre, "a centre");
    if (!inside(patch.centre, 0.0)) centre.fail(fmt::format("a centre on the face ({})", face.text()));
    const SceneNode radius = node.required("radius");
    patch.radius = radius.as_positive();
    if (!inside(patch.centre, patch.radius)) radius.fail(fmt::format("a disc that lies on the face ({})", face.text()));
  }
  patch.velocity = read_inflow_velocity(node.required("velocity"), axis, side);
  if (const auto ramp = node.optional("ramp_time")) patch.ramp_time = ramp->as_non_negative();
  return patch;
}

flow::FaceBoundary read_face(const SceneNode& node, int axis, int side, const UnresolvedScene& scene) {
  node.require_map("boundary keys, {type: wall | free_slip | velocity_inlet | pressure_outlet | convective_outflow, ...}");
  const std::string type =
      node.required("type").as_choice({"wall", "free_slip", "velocity_inlet", "pressure_outlet", "convective_outflow"});
  flow::FaceBoundary face;
  if (type == "wall") {
    node.allow_only({"type", "velocity"});
    face.kind = flow::FlowBoundary::no_slip_wall;
    if (const auto velocity = node.optional("velocity")) {
      face.velocity = velocity->as_vector3();
      if (face.velocity[axis] != 0.0)
        velocity->fail(fmt::format("a velocity along the wall (a moving wall: its {} component 0)", axis_letter(axis)));
    }
  } else if (type == "free_slip") {
    node.allow_only({"type"});
    face.kind = flow::FlowBoundary::free_slip_wall;
  } else if (type == "pressure_outlet") {
    node.allow_only({"type"});
    face.kind = flow::FlowBoundary::pressure_outlet;
  } else if (type == "convective_outflow") {
    node.allow_only({"type", "speed"});
    face.kind = flow::FlowBoundary::convective_outflow;
    face.convection_speed = node.required("speed").as_positive();
  } else {
    node.allow_only({"type", "velocity", "ramp_time", "patches"});
    face.kind = flow::FlowBoundary::velocity_inlet;
    if (node.has("velocity") == node.has("patches"))
      node.fail("exactly one of 'velocity' (uniform over the face) and 'patches' (the rest of the face a wall at rest)");
    if (const auto velocity = node.optional("velocity")) {
      face.velocity = read_inflow_velocity(*velocity, axis, side);
      if (const auto ramp = node.optional("ramp_time")) face.ramp_time = ramp->as_non_negative();
    } else {
      if (const auto ramp = node.optional("ramp_time")) ramp->fail("no 'ramp_time' beside 'patches' (each patch has its own)");
      const SceneNode patches = node.required("patches");
      const auto items = patches.elements();
      if (items.empty()) patches.fail("a list of at least one patch");
      const FaceExtent extent = face_extent(scene, axis);
      for (const SceneNode& item : items) face.patches.push_back(read_patch(item, axis, side, extent));
    }
  }
  return face;
}

}  // namespace

void read_boundaries(const std::optional<SceneNode>& boundaries, const SceneNode& scene_root, UnresolvedScene& scene) {
  std::array<std::array<std::optional<SceneNode>, 2>, 3> face_nodes;
  if (boundaries) {
    boundaries->allow_only({"x-", "x+", "y-", "y+", "z-", "z+"});
    for (const auto& [key, node] : boundaries->entries()) {
      const auto axis = static_cast<std::size_t>(key[0] - 'x');
      if (scene.periodic[axis])
        node.fail(key, fmt::format("no boundary on a side of {} (grid.{} is periodic)", axis_letter(static_cast<int>(axis)),
                                   axis_letter(static_cast<int>(axis))));
    }
  }
  for (int axis = 0; axis < 3; ++axis) {
    const auto a = static_cast<std::size_t>(axis);
    if (scene.periodic[a]) {
      scene.boundaries.set_axis(axis, flow::FlowBoundary::periodic);
      continue;
    }
    const SceneNode block = boundaries ? *boundaries : scene_root.required("boundaries");
    for (int side = 0; side < 2; ++side) {
      const SceneNode node = block.required(kFaceKeys[a][static_cast<std::size_t>(side)]);
      scene.boundaries.face[a][static_cast<std::size_t>(side)] = read_face(node, axis, side, scene);
      face_nodes[a][static_cast<std::size_t>(side)] = node;
    }
  }
  const flow::FlowBoundaries& b = scene.boundaries;
  if (b.has(flow::FlowBoundary::velocity_inlet) && !b.has(flow::FlowBoundary::convective_outflow) &&
      !b.has(flow::FlowBoundary::pressure_outlet)) {
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side)
        if (b.at(axis, side) == flow::FlowBoundary::velocity_inlet)
          face_nodes[static_cast<std::size_t>(axis)][static_cast<std::size_t>(side)]->required("type").fail(
              "an inlet with a convective_outflow or a pressure_outlet on another side (the inflow must leave the box)");
  }
  // The checks above leave validate() nothing to refuse; should it, its message is placed at the face it names.
  try {
    b.validate();
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    for (int axis = 0; axis < 3; ++axis) {
      for (int side = 0; side < 2; ++side) {
        const auto& node = face_nodes[static_cast<std::size_t>(axis)][static_cast<std::size_t>(side)];
        const std::string name = std::string(flow::side_name(axis, side)) + ": ";
        if (node && message.rfind(name, 0) == 0) node->fail(message.substr(name.size()));
      }
    }
    (boundaries ? *boundaries : scene_root).fail(message);
  }
}

}  // namespace clumpflow::unresolved::detail
