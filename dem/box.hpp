#pragma once
// The simulation box: periodic in x (and y in 3D); in z either bounded by
// walls (open, no wrap) or, for Lees-Edwards shear, periodic with sliding
// images. Convention: the image of the box above (z + Lz) is displaced by
// +le_shift in x and moves with +shear_rate*Lz in x.
#include <cmath>

namespace gr::dem {

struct Box {
  int dimension = 3;
  double Lx = 0, Ly = 0;        // periodic lengths (Ly unused in 2D)
  bool periodic_z = false;      // Lees-Edwards
  double Lz = 0;                // periodic height (Lees-Edwards only)
  double shear_rate = 0;        // Lees-Edwards dv_x/dz
  double le_shift = 0;          // current x offset of the upper image, in [0, Lx) after a rebuild
  double area() const { return dimension == 3 ? Lx * Ly : Lx; }
  double le_velocity() const { return shear_rate * Lz; }
};

// x mod L into [0, L).
inline double wrap(double x, double L) {
  double r = x - L * std::floor(x / L);
  if (r >= L) r -= L;  // guards the rounding case floor(x/L) one too small
  return r;
}

}  // namespace gr::dem
