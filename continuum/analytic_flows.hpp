#pragma once
// Exact solutions used to verify the solver.
#include <cmath>
#include <numbers>

namespace gr::continuum {

// Newtonian flow -eta lap v = f in the chute cross-section [0, W] x [0, H]
// with v = 0 on y = 0, W and z = 0 and dv/dz = 0 at z = H (half of a closed
// duct of height 2H): v = (f/eta) sum_{n odd} 4 W^2/(n^3 pi^3) sin(n pi y/W)
// (1 - cosh(n pi (z - H)/W) / cosh(n pi H/W)).
inline double newtonian_chute(double y, double z, double W, double H, double f_over_eta, int terms = 400) {
  const double pi = std::numbers::pi;
  double v = 0;
  for (int n = 1; n <= 2 * terms; n += 2) {
    const double k = n * pi / W;
    // cosh ratio written with exponentials that cannot overflow.
    const double ratio = (std::exp(-k * (H - (H - z))) + std::exp(-k * (H + (H - z)))) / (1.0 + std::exp(-2.0 * k * H));
    // = cosh(k (z - H)) / cosh(k H) for 0 <= z <= H
    v += 4.0 * W * W / (n * n * n * pi * pi * pi) * std::sin(k * y) * (1.0 - ratio);
  }
  return f_over_eta * v;
}

}  // namespace gr::continuum
