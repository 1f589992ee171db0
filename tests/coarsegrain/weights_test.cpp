// coarsegrain/weights.hpp (docs/coarse-graining.md): the exact cross-sections of a
// particle with a plane (sphere: disk area; disk: chord) and with a line
// (sphere: chord along x), their values inside, on the rim and outside, and
// their integrals, which must give back the particle's volume (area).
#include "coarsegrain/weights.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using gr::coarsegrain::disk_chord;
using gr::coarsegrain::line_overlap_length;
using gr::coarsegrain::plane_weight;
using gr::coarsegrain::sphere_slice_area;

constexpr double kPi = std::numbers::pi;

TEST(Weights, SphereSliceAreaExactValuesAndZeroOutside) {
  // pi (r^2 - dz^2): 1e-15 relative is a few ulps of the one multiply-subtract.
  EXPECT_NEAR(sphere_slice_area(0.5, 0.0), kPi / 4.0, 1e-15);
  EXPECT_NEAR(sphere_slice_area(0.5, 0.3), kPi * 0.16, 1e-15);
  EXPECT_NEAR(sphere_slice_area(0.5, -0.3), kPi * 0.16, 1e-15);  // even in dz
  EXPECT_NEAR(sphere_slice_area(0.6, 0.2), kPi * 0.32, 1e-15);
  // On the rim and outside: exactly zero (never negative).
  EXPECT_EQ(sphere_slice_area(0.5, 0.5), 0.0);
  EXPECT_EQ(sphere_slice_area(0.5, -0.5), 0.0);
  EXPECT_EQ(sphere_slice_area(0.5, 0.5000001), 0.0);
  EXPECT_EQ(sphere_slice_area(0.5, 3.0), 0.0);
  EXPECT_GT(sphere_slice_area(0.5, 0.4999999), 0.0);
}

TEST(Weights, DiskChordExactValuesAndZeroOutside) {
  // 2 sqrt(r^2 - dz^2); the 3-4-5 triangle makes the values exact decimals.
  EXPECT_NEAR(disk_chord(0.5, 0.0), 1.0, 1e-15);
  EXPECT_NEAR(disk_chord(0.5, 0.3), 0.8, 1e-15);
  EXPECT_NEAR(disk_chord(0.5, -0.4), 0.6, 1e-15);
  EXPECT_NEAR(disk_chord(0.6, 0.0), 1.2, 1e-15);
  EXPECT_EQ(disk_chord(0.5, 0.5), 0.0);
  EXPECT_EQ(disk_chord(0.5, -0.7), 0.0);
  EXPECT_EQ(disk_chord(0.5, 1e300), 0.0);
}

TEST(Weights, PlaneWeightPicksTheDimension) {
  EXPECT_EQ(plane_weight(3, 0.5, 0.3), sphere_slice_area(0.5, 0.3));
  EXPECT_EQ(plane_weight(2, 0.5, 0.3), disk_chord(0.5, 0.3));
  EXPECT_NE(plane_weight(3, 0.5, 0.3), plane_weight(2, 0.5, 0.3));
}

TEST(Weights, LineOverlapLengthExactValuesAndZeroOutside) {
  EXPECT_NEAR(line_overlap_length(0.5, 0.3, 0.0), 0.8, 1e-15);
  EXPECT_NEAR(line_overlap_length(0.5, 0.0, 0.3), 0.8, 1e-15);
  // dy^2 + dz^2 = 0.09 + 0.0576 = 0.1476: 2 sqrt(0.25 - 0.1476).
  EXPECT_NEAR(line_overlap_length(0.5, 0.3, 0.24), 2.0 * std::sqrt(0.1024), 1e-15);
  EXPECT_EQ(line_overlap_length(0.5, 0.3, 0.4), 0.0);  // on the rim
  EXPECT_EQ(line_overlap_length(0.5, 0.4, 0.4), 0.0);  // outside, though each offset < r
}

// Midpoint rule with n cells over [-r, r].
template <class F>
double integrate(F f, double r, long n) {
  const double h = 2.0 * r / static_cast<double>(n);
  double sum = 0;
  for (long k = 0; k < n; ++k) sum += f(-r + (static_cast<double>(k) + 0.5) * h);
  return sum * h;
}

TEST(Weights, SliceAreaIntegratesToTheSphereVolume) {
  for (double r : {0.4, 0.5, 0.6}) {
    // The integrand is a parabola: the midpoint error is (2r)^3 h^2 pi / 12,
    // ~1e-12 relative with 1e6 cells; 1e-6 is the required accuracy.
    const double v = integrate([&](double dz) { return sphere_slice_area(r, dz); }, r, 1000000);
    EXPECT_NEAR(v / (4.0 / 3.0 * kPi * r * r * r), 1.0, 1e-6) << r;
  }
}

TEST(Weights, ChordIntegratesToTheDiskArea) {
  for (double r : {0.4, 0.5, 0.6}) {
    // Square-root end singularities: the midpoint error scales as h^1.5,
    // ~1e-9 relative with 1e6 cells; 1e-6 is the required accuracy.
    const double a = integrate([&](double dz) { return disk_chord(r, dz); }, r, 1000000);
    EXPECT_NEAR(a / (kPi * r * r), 1.0, 1e-6) << r;
  }
}

TEST(Weights, LineOverlapIntegratesOverTheCrossSectionToTheSphereVolume) {
  const double r = 0.5;
  // Summing the chord lengths of the lines along x over the cross-section
  // (dy, dz) gives the volume: int int 2 sqrt(r^2 - dy^2 - dz^2) = 4/3 pi r^3.
  // The inner integrals have square-root end singularities; 4000 x 4000
  // midpoint cells leave ~1e-6 relative (h^1.5, h = 2.5e-4), so 1e-5.
  const long n = 4000;
  const double v = integrate(
      [&](double dy) { return integrate([&](double dz) { return line_overlap_length(r, dy, dz); }, r, n); }, r, n);
  EXPECT_NEAR(v / (4.0 / 3.0 * kPi * r * r * r), 1.0, 1e-5);
}

}  // namespace
