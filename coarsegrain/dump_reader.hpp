#pragma once
// Reads particle frames back from an H5MD dump written by dem-run, one frame
// at a time (dumps can be far larger than memory), as ParticleFrames.
#include <cstdint>
#include <string>
#include <vector>

#include "coarsegrain/particle_frame.hpp"
#include "common/hdf5_file.hpp"

namespace gr::cg {

class DumpReader {
 public:
  explicit DumpReader(const std::string& path);
  std::size_t frames() const { return frames_; }
  // Loads frame k; the returned frame points into this reader's buffers and
  // stays valid until the next call.
  const ParticleFrame& frame(std::size_t k);

 private:
  h5::File file_;
  std::size_t frames_ = 0, n_ = 0;
  ParticleFrame frame_;
  std::vector<double> pos_, vel_, stress_, radius_, time_;
  std::vector<double> x_, y_, z_, vx_, vy_, vz_;
  std::vector<std::uint8_t> kind_;
};

}  // namespace gr::cg
