// coarsegrain/snapshot_accumulator (docs/coarse-graining.md): planes and lines
// compute their instantaneous fields by one definition. On a frame where the
// two must agree, they do: every line sees, with equal weights, the same
// particles' values as the plane at its height, so the weighted means (v),
// the fluctuations about them (T, the paper's definition) and the stress per
// packing fraction (the symmetrised contact stress plus -phi T) are equal,
// although the weights themselves (slice areas, overlap lengths) differ.
#include "coarsegrain/snapshot_accumulator.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "coarsegrain/line_series.hpp"
#include "coarsegrain/planar_series.hpp"
#include "common/rng.hpp"
#include "frame_builder.hpp"

namespace {

using namespace gr::coarsegrain;
using gr::coarsegrain::testing::Particles;

// Spheres of radius 1/2 in columns at (x, y) = (i + 1/2, j + 1/2) and layers
// z = m/2. The values of a particle depend on (i, m) only, the same for
// every column j, with random velocities and random, non-symmetric contact
// stresses. A line at y_j = j + 1/2 passes through column j only (the next
// columns are tangent); a mid-height z = m/2 + 1/4 cuts the layers m and m + 1
// at the same distance 1/4, so a plane and a line there weight the two alike.
Particles y_uniform_lattice(int nx, int ny, int layers, std::uint64_t seed) {
  gr::Rng rng(seed, gr::RngStream::TestData);
  std::vector<std::array<double, 3>> v(static_cast<std::size_t>(nx * layers));
  std::vector<std::array<double, 9>> sigma(v.size());
  for (std::size_t c = 0; c < v.size(); ++c) {
    for (double& x : v[c]) x = rng.uniform(-1, 1);
    for (double& x : sigma[c]) x = rng.uniform(-1, 1);
  }
  Particles p;
  p.Lx = nx;
  p.Ly = ny;
  for (int m = 0; m < layers; ++m)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t c = static_cast<std::size_t>(m * nx + i);
        p.add(i + 0.5, j + 0.5, 0.5 * m, 0.5, v[c], kFreeParticle, sigma[c]);
      }
  return p;
}

TEST(SnapshotAccumulator, PlanesAndLinesAgreeWhereTheyMust) {
  const int layers = 13;
  const Particles p = y_uniform_lattice(3, 4, layers, 41);
  const ParticleFrame f = p.frame();
  PlanarSeries planes = make_planar_series(f, 0.25);
  add_planar_snapshot(planes, f);
  // z0 = the lowest bottom, -1/2; dz = (6.5 + 1 + 1/2) / 16 = 1/2: lines at
  // the mid-heights -1/4 + k/2, which are planes -1 + (3 + 2k)/4.
  LineSeries lines = make_line_series(f, 4, layers + 3);
  add_line_snapshot(lines, f);
  ASSERT_EQ(lines.grid.dz, 0.5);
  ASSERT_EQ(planes.grid.z0, -1.0);
  const std::size_t v_c[] = {kVx, kVy, kVz}, v_l[] = {kLVx, kLVy, kLVz};
  const std::size_t t_c[] = {kTxx, kTyy, kTzz, kTxy, kTxz, kTyz}, t_l[] = {kLTxx, kLTyy, kLTzz, kLTxy, kLTxz, kLTyz};
  const std::size_t s_c[] = {kSxx, kSyy, kSzz, kSxy, kSxz, kSyz}, s_l[] = {kLSxx, kLSyy, kLSzz, kLSxy, kLSxz, kLSyz};
  std::size_t compared = 0;
  double asymmetry = 0;  // of the contact stress: what an unsymmetrised sigma_xz would have shown
  for (std::size_t k = 0; k < lines.grid.nz; ++k) {
    const std::size_t kp = 3 + 2 * k;
    for (std::size_t j = 0; j < lines.grid.ny; ++j) {
      const double* line = &lines.bins.means[(j * lines.grid.nz + k) * kLineComponents];
      if (kp >= planes.grid.count) {  // the lines' padding reaches further up
        EXPECT_EQ(line[kLWeight], 0.0);
        continue;
      }
      ASSERT_EQ(planes.grid.z(kp), lines.grid.z(k));
      ASSERT_EQ(line[kLWeight] > 0, planes.at(0, kp, kWeight) > 0) << "z = " << lines.grid.z(k);
      if (line[kLWeight] == 0) continue;
      ++compared;
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(line[v_l[c]], planes.at(0, kp, v_c[c]), 1e-14) << c;
      // Values of order 1 over ~10 terms: a few ulps each.
      for (int c = 0; c < 6; ++c) EXPECT_NEAR(line[t_l[c]], planes.at(0, kp, t_c[c]), 1e-13) << planar_component_name(t_c[c]);
      for (int c = 0; c < 6; ++c)
        EXPECT_NEAR(line[s_l[c]] / line[kLPhi], planes.at(0, kp, s_c[c]) / planes.at(0, kp, kPhi), 1e-13)
            << planar_component_name(s_c[c]);
    }
  }
  for (std::size_t i = 0; i < p.x.size(); ++i) asymmetry = std::max(asymmetry, std::fabs(p.stress[9 * i + 2] - p.stress[9 * i + 6]));
  EXPECT_EQ(compared, 4u * (layers + 1));  // every mid-height between and just outside the layers
  EXPECT_GT(asymmetry, 0.5);
}

// A geometry of two bins to check the accumulator itself against a hand
// computation: particle 0 in bin 0 with weight 2, particle 1 in both bins
// with weight 1 each (showing x velocity +1 more in bin 1, like an image).
struct TwoBins {
  std::size_t bins() const { return 2; }
  double measure() const { return 4.0; }
  template <class Fn>
  void for_bins(const ParticleFrame& f, std::size_t i, Fn&& fn) const {
    if (i == 0) fn(0, 2.0, f.vx[i]);
    if (i == 1) {
      fn(0, 1.0, f.vx[i]);
      fn(1, 1.0, f.vx[i] + 1.0);
    }
  }
};

TEST(SnapshotAccumulator, HandComputedTwoBins) {
  Particles p;
  p.Lx = 4;
  p.add(0, 0, 0, 0.5, {1.0, 0.5, 0}, kFreeParticle, {-4, 1, 0, 3, -2, 0, 0, 0, -1});
  p.add(0, 0, 0, 0.5, {-2.0, 0, 0}, kFreeParticle, {-1, 0, 0, 0, -1, 0, 0, 0, -1});
  p.add(0, 0, 0, 0.5, {9, 9, 9}, kBottomWallParticle, {9, 9, 9, 9, 9, 9, 9, 9, 9});  // never a bin's
  const SnapshotLayout L{kLineComponents, kLWeight, kLPhi, kLVx, kLTxx, kLSxx};
  const std::vector<double> row = accumulate_snapshot(TwoBins{}, p.frame(), L);
  const double* b0 = &row[0];
  const double* b1 = &row[kLineComponents];
  EXPECT_EQ(b0[kLWeight], 3.0);
  EXPECT_EQ(b0[kLPhi], 0.75);
  // v_x = (2 * 1 + 1 * -2) / 3 = 0; v_y = (2 * 0.5) / 3.
  EXPECT_EQ(b0[kLVx], 0.0);
  EXPECT_DOUBLE_EQ(b0[kLVy], 1.0 / 3.0);
  // T_xx = (2 * 1 + 1 * 4) / 3 = 2; T_yy = (2 (1/6)^2 + (1/3)^2) / 3 = 1/18;
  // T_xy = (2 * 1 * 1/6 + (-2)(-1/3)) / 3 = 1/3.
  EXPECT_DOUBLE_EQ(b0[kLTxx], 2.0);
  EXPECT_DOUBLE_EQ(b0[kLTyy], 1.0 / 18.0);
  EXPECT_DOUBLE_EQ(b0[kLTxy], 1.0 / 3.0);
  // sigma_xy = (2 * (1 + 3)/2 + 0) / 4 - phi T_xy = 1 - 0.75 / 3;
  // sigma_xx = (2 * -4 + 1 * -1) / 4 - 0.75 * 2.
  EXPECT_DOUBLE_EQ(b0[kLSxy], 1.0 - 0.25);
  EXPECT_DOUBLE_EQ(b0[kLSxx], -9.0 / 4.0 - 1.5);
  EXPECT_EQ(b0[kLSzz], -3.0 / 4.0);
  // Bin 1: particle 1 alone, seen at v_x = -1: no fluctuation.
  EXPECT_EQ(b1[kLWeight], 1.0);
  EXPECT_EQ(b1[kLVx], -1.0);
  EXPECT_EQ(b1[kLTxx], 0.0);
  EXPECT_EQ(b1[kLSyy], -0.25);
  // About a given reference: particle 0 off by 1, particle 1 by -1 (its own velocity, both bins).
  const std::vector<double> t = txx_about(TwoBins{}, p.frame(), {0.0, -1.0, 0.0});
  EXPECT_DOUBLE_EQ(t[0], (2.0 * 1.0 + 1.0 * 1.0) / 3.0);
  EXPECT_EQ(t[1], 1.0);
  EXPECT_THROW(txx_about(TwoBins{}, p.frame(), {0.0}), std::invalid_argument);
}

}  // namespace
