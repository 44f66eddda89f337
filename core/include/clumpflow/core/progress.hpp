// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Progress of a long run on a stream (stderr): step, simulated time, steps per second and the
/// estimated time left, printed at most once per `interval` of wall time (architecture: long runs).
#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace clumpflow {

class ProgressReporter {
 public:
  /// `interval_seconds` <= 0 turns the reporter off. `label` starts every line ("dem"). The clock is read every
  /// `clock_stride` steps (64 for short DEM steps, 1 for long fluid steps).
  ProgressReporter(std::ostream& out, std::string label, double interval_seconds, std::uint64_t first_step,
                   std::uint64_t last_step, std::uint64_t clock_stride = 64);
  /// Call after each step; prints when the interval has passed since the last line. `extra` ends the line
  /// (a command's own figures, e.g. "c_D = 1.0873").
  void update(std::uint64_t step, double simulated_time, const std::string& extra = {});
  /// The line printed by update() for these numbers (elapsed: wall seconds since the reporter started).
  [[nodiscard]] std::string line(std::uint64_t step, double simulated_time, double elapsed_seconds, const std::string& extra = {}) const;

 private:
  using Clock = std::chrono::steady_clock;
  std::ostream& out_;
  std::string label_;
  double interval_;
  std::uint64_t first_step_;
  std::uint64_t last_step_;
  std::uint64_t clock_stride_;
  Clock::time_point start_;
  Clock::time_point last_print_;
};

/// "1 h 02 min", "3 min 05 s", "12.3 s".
[[nodiscard]] std::string format_duration(double seconds);

}  // namespace clumpflow
