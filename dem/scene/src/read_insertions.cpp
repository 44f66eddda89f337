// insertion: a list of random insertions into regions (box or cylinder) at t = 0 (dem/insertion.hpp).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "readers.hpp"

namespace clumpflow::dem_scene::detail {

void read_insertions(const SceneNode& insertions, Scene& scene) {
  const auto entries = insertions.elements();
  if (entries.empty()) insertions.fail("a list of insertions ([{template, count, region}, ...])");
  for (const SceneNode& node : entries) {
    node.allow_only({"template", "count", "region", "seed", "random_orientation", "velocity", "minimum_gap",
                     "attempts_per_clump"});
    Insertion insertion;
    const SceneNode template_node = node.required("template");
    insertion.template_name = template_node.as_string();
    std::vector<std::string> names;
    for (const auto& t : scene.templates) names.push_back(t.name);
    const auto found = std::find(names.begin(), names.end(), insertion.template_name);
    if (found == names.end()) template_node.fail(fmt::format("a template defined under templates: ({})", fmt::join(names, ", ")));
    dem::InsertionRequest& request = insertion.request;
    request.template_index = static_cast<std::size_t>(found - names.begin());
    const SceneNode count = node.required("count");
    request.count = static_cast<std::size_t>(count.as_integer_at_least(1));
    insertion.count_location = fmt::format("{}:{}", count.source(), count.location());
    request.region = read_region(node.required("region"), {&scene.templates[request.template_index]});
    if (const auto seed = node.optional("seed")) request.seed = static_cast<std::uint64_t>(seed->as_integer_at_least(0));
    request.random_orientation = node.bool_or("random_orientation", true);
    if (const auto velocity = node.optional("velocity")) request.velocity = velocity->as_vector3();
    if (const auto gap = node.optional("minimum_gap")) request.minimum_gap = gap->as_non_negative();
    if (const auto attempts = node.optional("attempts_per_clump"))
      request.attempts_per_clump = static_cast<std::size_t>(attempts->as_integer_at_least(1));
    scene.insertions.push_back(std::move(insertion));
  }
}

}  // namespace clumpflow::dem_scene::detail
