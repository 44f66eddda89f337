// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/dem_run/summary.hpp"

#include <cmath>

#include "clumpflow/core/run_summary.hpp"
#include "clumpflow/dem_run/snapshot.hpp"

namespace clumpflow::dem_run {
namespace {

nlohmann::json vector_json(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

nlohmann::json energy_json(const dem::EnergyReport& e) {
  return {{"translational", e.translational}, {"rotational", e.rotational}, {"gravitational", e.gravitational},
          {"elastic", e.elastic}, {"total", e.total()}};
}

}  // namespace

nlohmann::json make_summary(const SummaryInput& input) {
  const dem_scene::RunControl& run = input.scene.run;
  const dem::Engine& engine = input.engine;
  const dem::TimeStepReport& report = run.time_step_report;
  const std::string status = input.finished ? "finished" : input.failure ? "diverged" : "incomplete";
  nlohmann::json summary = run_summary_keys({"dem", input.version, input.scene.file, input.scene.file_text, input.output_directory, input.command_line},
                                            status, input.resumed, input.wall_seconds);
  summary["scene"] = input.scene.file.string();
  summary["output_directory"] = input.output_directory.string();
  summary["inputs"] = input.scene.echo;
  nlohmann::json parts = {"materials", "templates"};
  if (!engine.walls().empty()) parts.push_back("walls");
  parts.push_back("particles");
  summary["parts_built"] = parts;  // a DEM-only scene: no fluid grid, no body
  nlohmann::json templates = nlohmann::json::array();
  for (std::size_t t = 0; t < engine.templates().size(); ++t) {
    const dem::ClumpTemplate& shape = engine.templates()[t];
    templates.push_back({{"name", shape.name}, {"source", input.scene.template_sources.at(t)},
                         {"sphere_count", shape.sphere_count()}, {"mass", shape.mass}, {"volume", shape.volume},
                         {"principal_inertia", vector_json(shape.principal_inertia)},
                         {"bounding_radius", shape.bounding_radius}});
  }
  summary["templates"] = templates;
  summary["wall_count"] = engine.walls().size();
  summary["particle_count"] = engine.particles().size();
  summary["sphere_count"] = engine.spheres().size();
  summary["time_step"] = {{"value", run.time_step},
                          {"rayleigh_fraction_requested", run.rayleigh_fraction ? nlohmann::json(*run.rayleigh_fraction) : nlohmann::json()},
                          {"rayleigh_time", report.rayleigh_time},
                          {"rayleigh_fraction", report.rayleigh_fraction},
                          {"rayleigh_limited_by", report.rayleigh_limited_by},
                          {"hertz_time", report.hertz_time},
                          {"hertz_fraction", report.hertz_fraction},
                          {"hertz_limited_by", report.hertz_limited_by},
                          {"impact_velocity", report.impact_velocity},
                          {"within_limits", run.within_time_step_limits},
                          {"forced", run.force}};
  summary["neighbour_skin"] = engine.settings().neighbour_skin > 0.0 ? engine.settings().neighbour_skin
                                                                      : engine.neighbour_list().skin();
  summary["steps"] = {{"total", run.total_steps}, {"done", engine.step_count()}, {"per_output", run.steps_per_output},
                      {"per_checkpoint", run.steps_per_checkpoint}};
  summary["end_time"] = static_cast<double>(run.total_steps) * run.time_step;
  summary["simulated_time"] = engine.time();
  summary["energy"] = {{"initial", energy_json(input.record.initial_energy)}};
  if (!input.failure) {
    summary["energy"]["final"] = energy_json(engine.energy());
    summary["momentum"] = {{"linear", vector_json(engine.linear_momentum())},
                           {"angular_about_origin", vector_json(engine.angular_momentum())}};
    summary["contacts"] = {{"sphere_sphere", engine.sphere_contact_count()}, {"sphere_wall", engine.wall_contact_count()}};
  }
  nlohmann::json rate_insertions = nlohmann::json::array();
  for (std::size_t k = 0; input.rate_insertions && k < input.rate_insertions->size(); ++k) {
    const dem::RateInsertion& insertion = (*input.rate_insertions)[k];
    const dem_scene::RateInsertionEntry& entry = input.scene.rate_insertions.at(k);
    const double end = insertion.settings().end_time;
    rate_insertions.push_back({{"insertion", entry.index}, {"templates", entry.template_name},
                               {"rate", insertion.settings().rate}, {"interval", insertion.settings().interval},
                               {"start", insertion.settings().start_time},
                               {"end", std::isfinite(end) ? nlohmann::json(end) : nlohmann::json()},
                               {"batches", insertion.batches()}, {"requested", insertion.requested()},
                               {"placed", insertion.placed()}, {"missed", insertion.missed()},
                               {"next_batch_time", insertion.next_batch_time()}});
  }
  summary["rate_insertions"] = rate_insertions;
  summary["snapshot_count"] = input.record.snapshots.size();
  summary["last_snapshot"] = input.record.snapshots.empty() ? nlohmann::json()
                                                            : nlohmann::json(snapshot_file_name(input.record.snapshots.size() - 1));
  summary["checkpoint"] = input.checkpoint_step ? nlohmann::json{{"file", "checkpoint.h5"}, {"step", *input.checkpoint_step}}
                                                : nlohmann::json();
  summary["wall_time_seconds"] = input.wall_seconds;
  summary["finished"] = input.finished;
  summary["failure"] = input.failure ? nlohmann::json(*input.failure) : nlohmann::json();
  return summary;
}

}  // namespace clumpflow::dem_run
