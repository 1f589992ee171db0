#pragma once
// Reads particle frames back from an H5MD dump written by dem-run (layout:
// docs/file-formats.md), one frame at a time (dumps can be far larger than
// memory), as ParticleFrames. 2D dumps store (x, z); they come back in the
// frame's 3D form (x, y = 0, z), with the 3x3 contact stress rebuilt from its
// xx xz zx zz components (the y row and column are zero in 2D runs).
#include <cstdint>
#include <string>
#include <vector>

#include "coarsegrain/particle_frame.hpp"
#include "common/hdf5_file.hpp"

namespace gr::coarsegrain {

class DumpReader {
 public:
  explicit DumpReader(const std::string& path);
  std::size_t frames() const { return frames_; }
  // Loads frame k; the returned frame points into this reader's buffers and
  // stays valid until the next call.
  const ParticleFrame& frame(std::size_t k);

 private:
  void check_geometry(std::size_t k) const;  // IoError for a box or position no case has
  h5::File file_;
  std::size_t frames_ = 0, n_ = 0;
  int dimension_ = 3;
  ParticleFrame frame_;
  std::vector<double> pos_, vel_, sig_, stress_, radius_, time_;
  std::vector<double> x_, y_, z_, vx_, vy_, vz_;
  std::vector<std::uint8_t> kind_;
};

}  // namespace gr::coarsegrain
