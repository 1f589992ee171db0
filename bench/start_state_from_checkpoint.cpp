// start_state_from_checkpoint IN.ckpt.h5 OUT.ckpt.h5 [--without-dump]: the
// start state of bench/vs_lammps.py: the same checkpoint with every
// tangential contact history set to zero (a LAMMPS data file cannot carry
// contact histories, so both codes start without them) and no dump frames
// (the physics run restarts with an empty dump). With --without-dump, the
// case it records has output.dump_every = 0: the timed runs restart from it
// with that case and write no particle frames, as LAMMPS's timed runs write
// thermo lines only. Nothing else of the case can change: the state is the
// same state.
// Read and written through the checkpoint code itself, so the copy is
// validated, checksummed and sealed like any checkpoint dem-run writes.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>

#include "dem/checkpoint.hpp"

int main(int argc, char** argv) {
  const bool without_dump = argc == 4 && std::strcmp(argv[3], "--without-dump") == 0;
  if (argc != 3 && !without_dump) {
    std::fprintf(stderr, "usage: start_state_from_checkpoint IN.ckpt.h5 OUT.ckpt.h5 [--without-dump]\n");
    return 2;
  }
  try {
    gr::dem::CheckpointData cp = gr::dem::read_checkpoint(argv[1]);
    gr::dem::PairList& pairs = cp.state.pairs;
    for (auto* xi : {&pairs.xi_x, &pairs.xi_y, &pairs.xi_z}) std::fill(xi->begin(), xi->end(), 0.0);
    if (without_dump) {
      // The effective case is one "key = value" line per key.
      const std::string key = "\noutput.dump_every = ";
      const std::size_t at = cp.case_effective.find(key);
      if (at == std::string::npos) throw std::runtime_error("the case has no output.dump_every line");
      const std::size_t value = at + key.size(), end = cp.case_effective.find('\n', value);
      const std::string rest = end == std::string::npos ? std::string() : cp.case_effective.substr(end);
      cp.case_effective = cp.case_effective.substr(0, value) + "0" + rest;
    }
    gr::dem::write_checkpoint(argv[2], cp.state, cp.series, /*dump_frames=*/0, cp.seed, cp.case_effective);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "start_state_from_checkpoint: %s\n", e.what());
    return 4;
  }
  return 0;
}
