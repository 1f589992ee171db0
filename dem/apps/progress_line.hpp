#pragma once
// The progress line on stderr: step, simulated time, particle-steps/s, ETA.
// Redrawn in place on a terminal; a plain log line every `log_interval`
// seconds otherwise (CI logs, nohup).
#include <chrono>
#include <cstdint>

#include "dem/run_driver.hpp"

namespace gr::dem {

class ProgressLine {
 public:
  ProgressLine(bool terminal, double log_interval_seconds);
  void update(const Progress& p);
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  bool terminal_;
  double interval_;
  Clock::time_point start_, last_;
  std::int64_t start_step_ = -1;
  bool drawn_ = false;
};

}  // namespace gr::dem
