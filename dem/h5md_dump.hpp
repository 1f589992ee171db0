#pragma once
// Particle dumps in H5MD 1.1 (de Buyl, Colberg & Hoefling, Comput. Phys.
// Commun. 185, 1546 (2014)): /h5md metadata, /particles/all/<element>/{step,
// time,value}, and the box. Particles are stored in id order, so frames line
// up although the engine re-sorts its arrays. Elements: position, velocity,
// angular_velocity, contact_stress (sigma_i, 3x3, tension positive); fixed:
// radius, species (0 free, 1 bottom wall, 2 top wall), id.
// An XDMF sidecar (<file>.xdmf) lets ParaView open the frames directly.
#include <cstdint>
#include <string>
#include <vector>

#include "dem/simulation.hpp"

namespace gr::dem {

class H5mdDump {
 public:
  // Opens <path>.part: creates it, or (restart) reopens it and drops frames
  // beyond keep_frames, which the checkpoint does not know of.
  // lees_edwards_velocity: production shear rate times Lz (0 without LE).
  H5mdDump(const std::string& path, const SimulationState& s, bool restart, std::int64_t keep_frames,
           double lees_edwards_velocity);
  void append(const SimulationState& s, double time, const std::vector<double>& contact_stress);
  std::int64_t frames() const { return frames_; }
  void flush();
  // Renames <path>.part to <path> and writes the XDMF sidecar.
  void finish();
  const std::string& path() const { return path_; }

 private:
  void write_xdmf() const;
  std::string path_;
  std::int64_t frames_ = 0;
  std::size_t n_ = 0;
  int dimension_ = 3;
};

}  // namespace gr::dem
