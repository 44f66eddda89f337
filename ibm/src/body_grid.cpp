// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/ibm/body_grid.hpp"

#include <fmt/format.h>

#include <cmath>

#include "clumpflow/core/input_error.hpp"

namespace clumpflow::ibm {

BodyGrid make_body_grid(const IbmScene& scene, const PlacedBody& body) {
  BodyGrid grid;
  grid.spacing = 1.0 / scene.resolution;
  const double h = grid.spacing;
  const double margin = std::max(scene.domain.margin, 4.0 * h);
  grid.margin = margin;
  const auto& domain = scene.domain;
  const std::array<std::array<double, 2>, 3> ends = {{{-domain.upstream, domain.downstream},
                                                      {-domain.lateral, domain.lateral},
                                                      {-domain.lateral, domain.lateral}}};
  const char* names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const auto ua = static_cast<std::size_t>(a);
    // the stream runs along +x in the solver frame: the wake block extends the uniform box downstream only
    const double low = body.extent_low[a] - margin, high = body.extent_high[a] + margin + (a == 0 ? domain.wake : 0.0);
    const double cells = std::ceil((high - low) / h - 1e-9);  // whole cells, so h is the same on every axis
    const double middle = 0.5 * (low + high);
    const double begin = middle - 0.5 * cells * h, end = middle + 0.5 * cells * h;
    if (begin <= ends[ua][0] || end >= ends[ua][1]) {
      throw_input_error(scene.source.string(), a == 0 ? "domain.upstream/downstream" : "domain.lateral",
                        fmt::format("[{}, {}] along {}", ends[ua][0], ends[ua][1], names[a]),
                        fmt::format("a domain enclosing the body and its uniform box [{:.3f}, {:.3f}] (d_V units)", begin, end));
    }
    grid.axes[ua] = flow::make_stretched_axis({ends[ua][0], ends[ua][1], begin, end, h, domain.stretch_ratio},
                                        fmt::format("{}:domain ({})", scene.source.string(), names[a]));
  }
  grid.body_in_uniform_cells = true;
  grid.cell_count = 1;
  for (int a = 0; a < 3; ++a) {
    const auto ua = static_cast<std::size_t>(a);
    grid.body_in_uniform_cells = grid.body_in_uniform_cells && flow::is_uniform_over(grid.axes[ua], body.extent_low[a], body.extent_high[a]);
    grid.cell_count *= grid.axes[ua].cell_count();
  }
  grid.blockage_ratio = body.projected_area / ((ends[1][1] - ends[1][0]) * (ends[2][1] - ends[2][0]));
  return grid;
}

}  // namespace clumpflow::ibm
