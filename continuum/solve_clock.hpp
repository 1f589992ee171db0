#pragma once
// The clocks of the continuum solvers, in one place: process CPU time for
// SolveTiming (so that a solve's parts add up however many threads CHOLMOD
// uses), and the wall-clock time limit of an iteration (the user waits in
// wall-clock time). Neither changes what a solver computes, only when it stops.
#include <time.h>

#include <chrono>

namespace gr::continuum {

// Process CPU seconds (user + system).
inline double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Adds the CPU time of its scope to a counter.
class CpuTimer {
 public:
  explicit CpuTimer(double& sum) : sum_(sum), start_(cpu_seconds()) {}
  ~CpuTimer() { sum_ += cpu_seconds() - start_; }
  CpuTimer(const CpuTimer&) = delete;
  CpuTimer& operator=(const CpuTimer&) = delete;

 private:
  double& sum_;
  double start_;
};

// A wall-clock budget from its construction on; 0 seconds: no limit.
class WallClockLimit {
 public:
  explicit WallClockLimit(double seconds) : seconds_(seconds), started_(std::chrono::steady_clock::now()) {}
  bool exceeded() const {
    return seconds_ > 0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() > seconds_;
  }

 private:
  double seconds_;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace gr::continuum
