#include "progress_line.hpp"

#include <fmt/core.h>

#include <cstdio>

namespace gr::dem {

ProgressLine::ProgressLine(bool terminal, double log_interval_seconds)
    : terminal_(terminal), interval_(terminal ? 0.25 : log_interval_seconds), start_(Clock::now()), last_(start_) {}

void ProgressLine::update(const Progress& p) {
  const auto now = Clock::now();
  if (start_step_ < 0) start_step_ = p.step;
  const double since_last = std::chrono::duration<double>(now - last_).count();
  if (since_last < interval_ && p.step < p.total_steps) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double steps_done = static_cast<double>(p.step - start_step_);
  const double rate = elapsed > 0 ? steps_done / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(p.total_steps - p.step) / rate : 0.0;
  const std::string line = fmt::format(
      "{} step {}/{} ({:.1f}%)  t = {:.3f} t0  {:.3g} particle-steps/s  ETA {:.0f} s",
      p.phase == Phase::Compaction ? "compaction" : "production", p.step, p.total_steps,
      100.0 * static_cast<double>(p.step) / static_cast<double>(std::max<std::int64_t>(1, p.total_steps)),
      p.production_time, rate * static_cast<double>(p.particles), eta);
  if (terminal_) {
    std::fprintf(stderr, "\r%-100s", line.c_str());
    drawn_ = true;
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (terminal_ && drawn_) std::fprintf(stderr, "\n");
}

}  // namespace gr::dem
