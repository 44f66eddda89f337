// SPDX-License-Identifier: BSD-3-Clause
// The DEM run loop (run.hpp): set-up, then step / snapshot / checkpoint until the end time.
#include "clumpflow/dem_run/run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <optional>

#include "clumpflow/core/atomic_file.hpp"
#include "clumpflow/core/input_error.hpp"
#include "clumpflow/core/progress.hpp"
#include "clumpflow/core/xdmf.hpp"
#include "clumpflow/dem_run/checkpoint.hpp"
#include "clumpflow/dem_run/output_directory.hpp"
#include "clumpflow/dem_run/snapshot.hpp"
#include "clumpflow/dem_run/summary.hpp"
#include "clumpflow/dem_scene/scene.hpp"

namespace clumpflow::dem_run {
namespace {

using Clock = std::chrono::steady_clock;

/// The first top-level scene key whose value differs between two fingerprints (for the resume refusal).
std::string first_difference(const std::string& old_fingerprint, const std::string& new_fingerprint) {
  const auto old_json = nlohmann::json::parse(old_fingerprint, nullptr, false);
  const auto new_json = nlohmann::json::parse(new_fingerprint);
  if (old_json.is_discarded() || !old_json.is_object()) return "the whole scene";
  for (const auto& [key, value] : new_json.items())
    if (!old_json.contains(key) || old_json[key] != value) return key == "resolved_templates" ? "a clump file" : key;
  for (const auto& [key, value] : old_json.items())
    if (!new_json.contains(key)) return key;
  return "?";
}

/// Runs `action`; an InputError from the engine is re-thrown naming the checkpoint file.
void located_in(const std::filesystem::path& file, const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& error) {
    throw InputError(fmt::format("{}: {}", file.string(), error.what()));
  }
}

class Session {
 public:
  Session(const RunOptions& options, std::ostream& out, std::ostream& log)
      : options_(options),
        out_(out),
        log_(log),
        scene_(dem_scene::read_scene(options.scene_file)),
        directory_(options.output_directory.value_or(default_output_directory(options.scene_file))),
        rate_insertions_(dem_scene::make_rate_insertions(scene_)),
        engine_(set_up()) {}

  int run() {
    announce();
    if (!options_.resume) {
      write_snapshot_now();
      write_summary(false, std::nullopt);  // a run in progress has a summary from the start
    }
    ProgressReporter progress(log_, "dem", options_.progress_interval, engine_.step_count(), scene_.run.total_steps);
    const std::uint64_t total = scene_.run.total_steps;
    std::optional<std::string> failure;
    while (engine_.step_count() < total) {
      try {
        engine_.run(steps_to_next_event(total));
      } catch (const dem::NonFiniteStateError& error) {
        failure = error.what();
        break;
      }
      insert_due(engine_);
      const std::uint64_t step = engine_.step_count();
      if (step % scene_.run.steps_per_output == 0 || step == total) write_snapshot_now();
      if (step % scene_.run.steps_per_checkpoint == 0 || step == total) write_checkpoint_now();
      progress.update(step, engine_.time());
    }
    if (failure) return stop_on_failure(*failure);
    if (!checkpoint_step_ || *checkpoint_step_ != engine_.step_count()) write_checkpoint_now();  // resumed at the end
    write_summary(true, std::nullopt);
    report_result();
    return 0;
  }

 private:
  dem::Engine set_up() {
    if (options_.resume && options_.overwrite)
      throw_input_error("--resume", "", "--overwrite", "one of --resume (continue) and --overwrite (start again)");
    if (!options_.resume) {
      dem::Engine engine = dem_scene::build_engine(scene_);  // all input checked before anything is written
      insert_due(engine);  // the rate insertions' batches due at t = 0
      prepare_new_run_directory(directory_, options_.overwrite);
      record_.scene_fingerprint = dem_scene::physics_fingerprint(scene_);
      record_.initial_energy = engine.energy();
      return engine;
    }
    const auto path = directory_ / "checkpoint.h5";
    if (!std::filesystem::exists(path))
      throw_input_error("--resume", "", directory_.string(), "an output directory holding checkpoint.h5 of an earlier run");
    Checkpoint checkpoint = read_checkpoint(path);
    const std::string fingerprint = dem_scene::physics_fingerprint(scene_);
    if (checkpoint.run.scene_fingerprint != fingerprint)
      throw_input_error(scene_.file.string(), first_difference(checkpoint.run.scene_fingerprint, fingerprint),
                        "changed since the checkpoint",
                        "the scene of the checkpointed run (only time.end, time.output_interval and "
                        "time.checkpoint_interval may change on --resume)");
    dem::Engine engine = dem_scene::build_empty_engine(scene_);
    engine.restore_state(checkpoint.state);
    if (checkpoint.run.rate_insertions.size() != rate_insertions_.size())
      throw_input_error(path.string(), "run/rate_insertion_counters",
                        fmt::format("{} rate insertions", checkpoint.run.rate_insertions.size()),
                        fmt::format("the {} of the scene", rate_insertions_.size()));
    for (std::size_t k = 0; k < rate_insertions_.size(); ++k)
      located_in(path, [&] { rate_insertions_[k].restore(checkpoint.run.rate_insertions[k]); });
    record_ = std::move(checkpoint.run);
    checkpoint_step_ = checkpoint.state.step_count;
    clean_for_resume(directory_, record_.snapshots.size());
    return engine;
  }

  // Steps the engine may take in one run() (bit for bit single steps, one kick pass fewer per step): up to the next
  // snapshot, checkpoint or end, at most kStepsPerRun (progress stays fresh), and stopping a step short of a rate
  // insertion's next batch so that insert_due sees every step where one can fall due.
  std::uint64_t steps_to_next_event(std::uint64_t total) const {
    constexpr std::uint64_t kStepsPerRun = 100;
    const std::uint64_t step = engine_.step_count();
    const auto to_multiple = [step](std::uint64_t every) { return every - step % every; };
    std::uint64_t steps = std::min({kStepsPerRun, total - step, to_multiple(scene_.run.steps_per_output),
                                    to_multiple(scene_.run.steps_per_checkpoint)});
    const double h = engine_.settings().time_step;
    for (const dem::RateInsertion& insertion : rate_insertions_) {
      if (insertion.next_batch_time() > insertion.settings().end_time + insertion.settings().interval) continue;  // done
      const double ahead = std::floor((insertion.next_batch_time() - engine_.time()) / h) - 1.0;
      steps = std::min(steps, ahead >= 1.0 ? static_cast<std::uint64_t>(std::min(ahead, 1e18)) : std::uint64_t{1});
    }
    return std::max<std::uint64_t>(steps, 1);
  }

  /// Every rate insertion's batches due now; then the engine is prepared (sphere arrays, lists and the forces of
  /// the state with the new clumps), so that snapshots and checkpoints see the state the next step starts from.
  void insert_due(dem::Engine& engine) {
    bool placed = false;
    for (std::size_t k = 0; k < rate_insertions_.size(); ++k) {
      dem::RateInsertion& insertion = rate_insertions_[k];
      const std::size_t missed = insertion.missed();
      placed = !insertion.insert_due(engine).ids.empty() || placed;
      if (insertion.missed() > missed)
        log_ << fmt::format("clumpflow: warning: insertion[{}] at t = {:.6g} s: {} clumps found no place in the region "
                            "({} missed so far)\n",
                            scene_.rate_insertions[k].index, engine.time(), insertion.missed() - missed, insertion.missed());
    }
    if (placed) engine.prepare();
  }

  double wall_seconds() const {
    return record_.wall_seconds + std::chrono::duration<double>(Clock::now() - start_).count();
  }

  void announce() {
    const auto& run = scene_.run;
    log_ << fmt::format("clumpflow dem: scene {}, output {}\n", scene_.file.string(), directory_.string());
    if (options_.resume)
      log_ << fmt::format("  resumed from checkpoint.h5 at step {} (t = {:.6g} s)\n", engine_.step_count(), engine_.time());
    log_ << fmt::format("  built: {} materials, {} templates, {} walls, {} particles with {} spheres (no fluid)\n",
                        scene_.materials.size(), engine_.templates().size(), engine_.walls().size(),
                        engine_.particles().size(), engine_.spheres().size());
    for (std::size_t k = 0; k < rate_insertions_.size(); ++k) {
      const dem::RateInsertionSettings& r = rate_insertions_[k].settings();
      log_ << fmt::format("  insertion[{}] ({}): {:.6g} clumps/s, a batch every {:.6g} s from t = {:.6g} s{}; {} batches "
                          "done ({} of {} clumps placed)\n",
                          scene_.rate_insertions[k].index, scene_.rate_insertions[k].template_name, r.rate, r.interval,
                          r.start_time, std::isfinite(r.end_time) ? fmt::format(" to {:.6g} s", r.end_time) : "",
                          rate_insertions_[k].batches(), rate_insertions_[k].placed(), rate_insertions_[k].requested());
    }
    log_ << "  " << dem::describe(run.time_step_report) << '\n';
    if (!run.within_time_step_limits)
      log_ << "clumpflow: warning: the time step is above the limits; running because time.force is true\n";
    log_ << fmt::format("  {} steps to t = {:.6g} s; a snapshot every {} steps, a checkpoint every {} steps; "
                        "Verlet skin {:.4g} m\n",
                        run.total_steps, static_cast<double>(run.total_steps) * run.time_step, run.steps_per_output,
                        run.steps_per_checkpoint, engine_.neighbour_list().skin());
  }

  void write_snapshot_now() {
    const std::size_t index = record_.snapshots.size();
    write_snapshot(engine_, directory_ / snapshot_file_name(index));
    record_.snapshots.push_back({engine_.step_count(), engine_.time(), engine_.spheres().size()});
    std::vector<xdmf::PolyvertexGrid> grids;
    for (std::size_t k = 0; k < record_.snapshots.size(); ++k)
      grids.push_back(snapshot_grid(snapshot_file_name(k), k, record_.snapshots[k].time, record_.snapshots[k].sphere_count));
    write_text_atomically(directory_ / "particles.xdmf", xdmf::temporal_polyvertex_collection("spheres", grids));
  }

  void write_checkpoint_now() {
    RunRecord record = record_;
    record.wall_seconds = wall_seconds();
    record.rate_insertions.clear();
    for (const dem::RateInsertion& insertion : rate_insertions_) record.rate_insertions.push_back(insertion.counters());
    write_checkpoint(directory_ / "checkpoint.h5", engine_.export_state(), record);
    checkpoint_step_ = engine_.step_count();
    write_summary(engine_.step_count() >= scene_.run.total_steps, std::nullopt);
  }

  void write_summary(bool finished, const std::optional<std::string>& failure) {
    const SummaryInput input{scene_,   engine_, record_, directory_, options_.version, wall_seconds(), checkpoint_step_,
                             finished, failure, &rate_insertions_, options_.command_line, options_.resume};
    write_text_atomically(directory_ / "summary.json", make_summary(input).dump(2) + "\n");
  }

  int stop_on_failure(const std::string& failure) {
    write_summary(false, failure);
    log_ << "clumpflow: " << failure << "; stopped.\n";
    if (checkpoint_step_)
      log_ << fmt::format("clumpflow: the last good checkpoint is {} (step {}); the last snapshot is {}\n",
                          (directory_ / "checkpoint.h5").string(), *checkpoint_step_,
                          snapshot_file_name(record_.snapshots.size() - 1));
    else
      log_ << fmt::format("clumpflow: no checkpoint was written yet; the last snapshot is {}\n",
                          snapshot_file_name(record_.snapshots.size() - 1));
    return 1;
  }

  void report_result() {
    const dem::EnergyReport energy = engine_.energy();
    out_ << fmt::format("dem: {} particles ({} spheres), {} steps, t = {:.6g} s, wall time {:.3g} s\n",
                        engine_.particles().size(), engine_.spheres().size(), engine_.step_count(), engine_.time(),
                        wall_seconds());
    out_ << fmt::format("  energy: kinetic {:.6g} J (rotational {:.6g} J), gravitational {:.6g} J, elastic {:.6g} J\n",
                        energy.translational + energy.rotational, energy.rotational, energy.gravitational,
                        energy.elastic);
    out_ << fmt::format("  output: {} ({} snapshots, particles.xdmf, checkpoint.h5, summary.json)\n",
                        directory_.string(), record_.snapshots.size());
  }

  const RunOptions& options_;
  std::ostream& out_;
  std::ostream& log_;
  dem_scene::Scene scene_;
  std::filesystem::path directory_;
  std::vector<dem::RateInsertion> rate_insertions_;  // before engine_: set_up() uses them
  RunRecord record_;
  std::optional<std::uint64_t> checkpoint_step_;
  Clock::time_point start_ = Clock::now();
  dem::Engine engine_;
};

}  // namespace

int run_dem(const RunOptions& options, std::ostream& out, std::ostream& log) {
  Session session(options, out, log);
  return session.run();
}

}  // namespace clumpflow::dem_run
