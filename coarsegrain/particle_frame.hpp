#pragma once
// What the coarse-grainer sees of a simulation at one instant: plain arrays,
// no dependence on the DEM's internals (dem/ builds a frame from its state; an
// offline reader builds one from an H5MD dump). Units as everywhere: d = 1,
// rho_s = 1, P0 = 1.
#include <cstddef>
#include <cstdint>

namespace gr::coarsegrain {

// The kinds of ParticleFrame::kind: the numbers of dem's ParticleKind and of
// the dump's /particles/all/species (docs/file-formats.md).
enum FrameParticleKind : std::uint8_t { kFreeParticle = 0, kBottomWallParticle = 1, kTopWallParticle = 2 };

struct ParticleFrame {
  int dimension = 3;
  double Lx = 0, Ly = 0;          // periodic lengths (Ly unused in 2D)
  bool periodic_z = false;        // Lees-Edwards box: z periodic over Lz
  double Lz = 0;
  double le_velocity = 0;         // x velocity of the image above (z + Lz) relative to the box
  std::size_t n = 0;
  const double* x = nullptr;      // positions (any periodic image)
  const double* y = nullptr;
  const double* z = nullptr;
  const double* vx = nullptr;     // velocities
  const double* vy = nullptr;
  const double* vz = nullptr;
  const double* radius = nullptr;
  const std::uint8_t* kind = nullptr;   // FrameParticleKind: free, or a frozen wall particle
  const double* contact_stress = nullptr;  // sigma_i, 3x3 row-major per particle (tension positive)
  double time = 0;
};

}  // namespace gr::coarsegrain
