#pragma once
// Particle dumps in H5MD 1.1 (de Buyl, Colberg & Hoefling, Comput. Phys.
// Commun. 185, 1546 (2014)) with its units module, in the layout of
// tests/clients/LAYOUT.md (documented in docs/file-formats.md), so that
// MDAnalysis (workflow/granular_h5md.py) and ParaView (the XDMF sidecar) open
// the frames directly:
//   /h5md (version, author, creator, modules/units)
//   /particles/all/{position,velocity,angular_velocity,contact_stress}/{step,time,value}
//     (one step and one time dataset, hard-linked into every element and box/edges)
//   /particles/all/box (dimension, boundary, edges/value [T][D][D])
//   /particles/all/{species,radius,id}, /parameters/lees_edwards_velocity
//   /xdmf/<element>/%06d: one HDF5 virtual dataset per element and frame (a
//     view of value[k], no copy) for the sidecar <file>.xdmf.
// Particles are stored in id order, so frames line up although the engine
// re-sorts its arrays. 2D runs (the x-z plane) are stored as 2D: positions and
// velocities (x, z), angular velocity omega_y, contact stress (xx xz zx zz).
#include <cstdint>
#include <string>
#include <vector>

#include "dem/simulation.hpp"

namespace gr::dem {

class H5mdDump {
 public:
  // Opens <path>.part: creates it, or (restart) reopens it and drops frames
  // beyond keep_frames, which the checkpoint does not know of (their rows and
  // their /xdmf views); appending then continues after them.
  // lees_edwards_velocity: production shear rate times Lz (0 without LE).
  H5mdDump(const std::string& path, const SimulationState& s, bool restart, std::int64_t keep_frames,
           double lees_edwards_velocity);
  // time: the physical time of the frame in t0 (production time).
  void append(const SimulationState& s, double time, const std::vector<double>& contact_stress);
  std::int64_t frames() const { return frames_; }
  void flush();
  // Renames <path>.part to <path> and writes the XDMF sidecar <path>.xdmf.
  // The .part is a live file for the whole run and is never removed on an
  // error (a crash, a full disk): --restart reopens it and drops the frames
  // after its checkpoint (docs/file-formats.md, "Failures and recovery").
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
