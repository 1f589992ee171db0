#pragma once
// Checkpoints: the complete SimulationState (particles in their current memory
// order, forces of the last step, the pair list with its contact histories,
// box, wall and phase counters) plus the run's outputs so far. Restarting from
// one continues bit for bit as if the run had never stopped.
#include <cstdint>
#include <functional>
#include <string>

#include "dem/run_series.hpp"
#include "dem/simulation.hpp"

namespace gr::dem {

struct CheckpointData {
  SimulationState state;
  RunSeries series;
  std::int64_t dump_frames = 0;
  std::uint64_t seed = 0;
  std::string case_effective;
};

// Written as <path>.part; once it is closed without error and synced, the
// existing <path> is renamed to previous_checkpoint_name(path) and the .part
// renamed to <path>. On any failure the .part is removed and the existing
// checkpoints are untouched.
void write_checkpoint(const std::string& path, const SimulationState& state, const RunSeries& series,
                      std::int64_t dump_frames, std::uint64_t seed, const std::string& case_effective,
                      const std::function<void(h5::Location root)>& extra = {});
// The whole-file seal (a checksum in the HDF5 user block, written after the
// file is complete): write_checkpoint seals; read_checkpoint verifies first
// (IoError on any altered or missing byte; unsealed older files pass).
void seal_checkpoint(const std::string& path);
void verify_checkpoint_seal(const std::string& path);
// Reads and validates (every length, index, enum, count and finite value; the
// checksum of every dataset): a damaged file is an IoError naming the file,
// the dataset and what is wrong.
CheckpointData read_checkpoint(const std::string& path);
// The checkpoint before the newest: PREFIX.ckpt.h5 -> PREFIX.ckpt.prev.h5.
std::string previous_checkpoint_name(const std::string& path);
// The checkpoint's box, dimension and particle count against the case it is
// restarted with (IoError: the file is damaged, since the case text matched).
void check_matches_case(const CheckpointData& cp, const DemConfig& config, const std::string& path);

}  // namespace gr::dem
