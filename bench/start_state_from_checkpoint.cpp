// start_state_from_checkpoint IN.ckpt.h5 OUT.ckpt.h5: the start state of
// bench/vs_lammps.py: the same checkpoint with every tangential contact
// history set to zero (a LAMMPS data file cannot carry contact histories, so
// both codes start without them) and no dump frames (the timed runs restart
// with an empty dump).
// Read and written through the checkpoint code itself, so the copy is
// validated, checksummed and sealed like any checkpoint dem-run writes.
#include <algorithm>
#include <cstdio>
#include <exception>

#include "dem/checkpoint.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: start_state_from_checkpoint IN.ckpt.h5 OUT.ckpt.h5\n");
    return 2;
  }
  try {
    gr::dem::CheckpointData cp = gr::dem::read_checkpoint(argv[1]);
    gr::dem::PairList& pairs = cp.state.pairs;
    for (auto* xi : {&pairs.xi_x, &pairs.xi_y, &pairs.xi_z}) std::fill(xi->begin(), xi->end(), 0.0);
    gr::dem::write_checkpoint(argv[2], cp.state, cp.series, /*dump_frames=*/0, cp.seed, cp.case_effective);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "start_state_from_checkpoint: %s\n", e.what());
    return 4;
  }
  return 0;
}
