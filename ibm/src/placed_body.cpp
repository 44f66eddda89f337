#include "clumpflow/ibm/placed_body.hpp"

#include "clumpflow/geometry/mass_properties.hpp"
#include "clumpflow/geometry/projection.hpp"

namespace clumpflow::ibm {

Eigen::Quaterniond rotation_for_stream(const Eigen::Vector3d& body_flow_direction) {
  const Eigen::Vector3d e = body_flow_direction.normalized();
  if (e.x() < -1.0 + 1e-12) return Eigen::Quaterniond(Eigen::AngleAxisd(3.141592653589793, Eigen::Vector3d::UnitZ()));  // e = -x: half turn about z
  return Eigen::Quaterniond::FromTwoVectors(e, Eigen::Vector3d::UnitX());
}

PlacedBody place_body(const geometry::Clump& clump, const Eigen::Vector3d& body_flow_direction, double spacing, double retraction) {
  PlacedBody body;
  const auto mass = geometry::compute_mass_properties(clump);
  body.volume_equivalent_diameter = mass.volume_equivalent_diameter;
  body.centre_of_mass = mass.centre_of_mass;
  body.rotation = rotation_for_stream(body_flow_direction);
  const double scale = 1.0 / body.volume_equivalent_diameter;
  body.clump.name = clump.name;
  body.extent_low = Eigen::Vector3d::Constant(1e300);
  body.extent_high = Eigen::Vector3d::Constant(-1e300);
  for (const auto& sphere : clump.spheres) {
    const Eigen::Vector3d centre = body.rotation * ((sphere.centre - body.centre_of_mass) * scale);
    const double radius = sphere.radius * scale;
    body.clump.spheres.push_back({centre, radius});
    body.extent_low = body.extent_low.cwiseMin(centre - Eigen::Vector3d::Constant(radius));
    body.extent_high = body.extent_high.cwiseMax(centre + Eigen::Vector3d::Constant(radius));
  }
  body.markers = geometry::exposed_surface_markers(body.clump, spacing, retraction);
  for (const auto& marker : body.markers) body.surface_area += marker.area;
  body.projected_area = geometry::projected_area(body.clump, Eigen::Vector3d::UnitX());
  return body;
}

}  // namespace clumpflow::ibm
