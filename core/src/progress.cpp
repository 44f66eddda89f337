// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/core/progress.hpp"

#include <fmt/format.h>

#include <cmath>

namespace clumpflow {

ProgressReporter::ProgressReporter(std::ostream& out, std::string label, double interval_seconds,
                                   std::uint64_t first_step, std::uint64_t last_step, std::uint64_t clock_stride)
    : out_(out),
      label_(std::move(label)),
      interval_(interval_seconds),
      first_step_(first_step),
      last_step_(last_step),
      clock_stride_(clock_stride > 0 ? clock_stride : 1),
      start_(Clock::now()),
      last_print_(start_) {}

void ProgressReporter::update(std::uint64_t step, double simulated_time, const std::string& extra) {
  if (!(interval_ > 0.0)) return;
  if (step % clock_stride_ != 0 && step != last_step_) return;  // read the clock every clock_stride steps only
  const auto now = Clock::now();
  if (std::chrono::duration<double>(now - last_print_).count() < interval_) return;
  last_print_ = now;
  out_ << line(step, simulated_time, std::chrono::duration<double>(now - start_).count(), extra) << '\n' << std::flush;
}

std::string ProgressReporter::line(std::uint64_t step, double simulated_time, double elapsed_seconds, const std::string& extra) const {
  const double done = static_cast<double>(step - first_step_);
  const double rate = elapsed_seconds > 0.0 ? done / elapsed_seconds : 0.0;
  const double left = static_cast<double>(last_step_ > step ? last_step_ - step : 0);
  const std::string eta = rate > 0.0 ? format_duration(left / rate) : std::string("?");
  const double percent = last_step_ > 0 ? 100.0 * static_cast<double>(step) / static_cast<double>(last_step_) : 100.0;
  return fmt::format("{}: step {}/{} ({:.1f} %), t = {:.6g} s, {:.4g} steps/s, ETA {}{}{}", label_, step, last_step_, percent,
                     simulated_time, rate, eta, extra.empty() ? "" : ", ", extra);
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  if (seconds < 60.0) return fmt::format("{:.1f} s", seconds);
  const auto total = static_cast<long long>(std::llround(seconds));
  if (total < 3600) return fmt::format("{} min {:02d} s", total / 60, total % 60);
  return fmt::format("{} h {:02d} min", total / 3600, (total % 3600) / 60);
}

}  // namespace clumpflow
