#pragma once
// Random sequential addition (RSA): candidates drawn uniformly in a region are
// kept if they overlap nothing placed before. Used to lay the rough walls and
// to insert the free particles at a loose packing that compaction then
// densifies. Fully determined by the random stream it is given.
#include <cstdint>
#include <vector>

#include "common/rng.hpp"

namespace gr::dem {

struct Placed {
  double x, y, z, r;
};

class RsaPacker {
 public:
  // Region: x in [0, Lx) periodic, y in [0, Ly) periodic (3D), z in [z_lo, z_hi]
  // (periodic with period z_hi - z_lo if periodic_z). max_radius bounds every r.
  RsaPacker(int dimension, double Lx, double Ly, double z_lo, double z_hi, bool periodic_z, double max_radius);
  // Also blocks space for particles already present (not re-emitted).
  void add_obstacle(const Placed& p);
  // Tries up to `attempts` positions for radius r with centres in [zc_lo, zc_hi].
  bool try_insert(Rng& rng, double r, double zc_lo, double zc_hi, int attempts, Placed* out);

 private:
  bool overlaps(const Placed& p) const;
  long cell_index(double x, double y, double z) const;
  int dim_;
  double Lx_, Ly_, z_lo_, z_hi_;
  bool periodic_z_;
  double cs_;
  long nx_, ny_, nz_;
  std::vector<std::vector<Placed>> cells_;
};

}  // namespace gr::dem
