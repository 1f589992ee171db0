#pragma once
// The run driver: steps a Simulation through compaction and production,
// records the time series at every output, calls the per-output observers,
// writes dumps, checkpoints and the run file. It owns all of a run's file I/O
// so that the physics stays free of it; it never prints (progress is a callback).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/hdf5_file.hpp"
#include "dem/case_config.hpp"
#include "dem/simulation.hpp"

namespace gr::dem {

// What an observer sees at each output of the production phase.
struct OutputContext {
  const Simulation& sim;
  std::int64_t index;                        // 1-based output number
  const std::vector<double>& contact_stress; // sigma_i, 3x3 row-major per particle (memory order)
};

// In-situ consumers (the coarse-grainer): called at every output, asked to
// write their products into the run file, and to save and restore their own
// state in checkpoints so that a restarted run is bitwise the same.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_output(const OutputContext& ctx) = 0;
  virtual void write_results(h5::Location run_file) const = 0;
  virtual void save(h5::Location checkpoint_group) const = 0;
  virtual void restore(h5::Location checkpoint_group) = 0;
};

struct RunPaths {
  std::string run_file;
  std::string dump_file;
  std::string checkpoint_file;
};

struct Progress {
  std::int64_t step = 0;        // steps done, all phases
  std::int64_t total_steps = 0; // compaction + production
  Phase phase = Phase::Compaction;
  double production_time = 0;
  std::int64_t particles = 0;
};

struct RunRequest {
  DemCase dem_case;
  std::uint64_t seed = 1;
  RunPaths paths;
  bool restart = false;
  // Stop after this many steps in this invocation (0: run to the end), leaving
  // a checkpoint that --restart continues from: long runs in chunks.
  std::int64_t max_steps = 0;
  std::function<void(const Progress&)> progress;  // called every few hundred steps
  std::vector<RunObserver*> observers;
};

struct RunResult {
  std::string fingerprint;
  std::int64_t steps = 0;
  std::int64_t outputs = 0;
  bool resumed_from_checkpoint = false;
  std::int64_t resumed_at_step = 0;
  bool finished = false;        // false when stopped by max_steps
};

RunResult run_case(const RunRequest& request);

}  // namespace gr::dem
