#pragma once
// Particle state as plain structure-of-arrays. Wall particles live in the same
// arrays (kind != Free) so that one neighbour list and one force loop serve
// every contact; the integrator simply never moves them as free bodies.
#include <cstdint>
#include <vector>

namespace gr::dem {

enum ParticleKind : std::uint8_t { Free = 0, BottomWall = 1, TopWall = 2 };

struct ParticleState {
  std::vector<double> x, y, z;        // position
  std::vector<double> vx, vy, vz;     // velocity
  std::vector<double> wx, wy, wz;     // angular velocity
  std::vector<double> fx, fy, fz;     // force of the last evaluation
  std::vector<double> tx, ty, tz;     // torque of the last evaluation
  std::vector<double> radius;         // current contact radius
  std::vector<double> final_radius;   // radius after preparation (>= radius)
  std::vector<double> inv_mass;       // 0 for wall particles
  std::vector<double> inv_inertia;    // 0 for wall particles
  std::vector<double> mass;           // physical mass (walls too: used by dumps)
  std::vector<std::int64_t> id;       // stable identity, 0..n-1
  std::vector<std::uint8_t> kind;     // ParticleKind

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  // Reorders every array: new[k] = old[order[k]].
  void permute(const std::vector<std::uint32_t>& order);
  // Index of each id: index_of_id[id[k]] = k.
  std::vector<std::uint32_t> index_of_id() const;
};

}  // namespace gr::dem
