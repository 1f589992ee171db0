#pragma once
// Cross-section weights of the coarse-graining (docs/coarse-graining.md): exact
// intersections of a particle with a plane (planar flows) or a line (the
// inclined chute's two-dimensional fields). Pure functions.
#include <cmath>
#include <numbers>

namespace gr::coarsegrain {

// Area of the disk cut from a sphere of radius r by a plane at distance dz
// from its centre: pi (r^2 - dz^2), zero outside.
inline double sphere_slice_area(double r, double dz) {
  const double h2 = r * r - dz * dz;
  return h2 > 0.0 ? std::numbers::pi * h2 : 0.0;
}

// Length of the chord cut from a disk of radius r by a line at distance dz
// from its centre: 2 sqrt(r^2 - dz^2), zero outside.
inline double disk_chord(double r, double dz) {
  const double h2 = r * r - dz * dz;
  return h2 > 0.0 ? 2.0 * std::sqrt(h2) : 0.0;
}

// The planar weight A_ki in either dimension.
inline double plane_weight(int dimension, double r, double dz) {
  return dimension == 3 ? sphere_slice_area(r, dz) : disk_chord(r, dz);
}

// Length of a line parallel to x that passes at (dy, dz) from a sphere's
// centre, inside the sphere: 2 sqrt(r^2 - dy^2 - dz^2).
inline double line_overlap_length(double r, double dy, double dz) {
  const double h2 = r * r - dy * dy - dz * dz;
  return h2 > 0.0 ? 2.0 * std::sqrt(h2) : 0.0;
}

}  // namespace gr::coarsegrain
