// coarsegrain/line_series (docs/coarse-graining.md, "Inclined chute: lines"):
// instantaneous line fields of hand-made frames: the overlap lengths of a few
// particles against a brute-force sum over every line and periodic image,
// the mirror symmetry in y, and a uniform flow.
#include "coarsegrain/line_series.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "coarsegrain/weights.hpp"
#include "common/rng.hpp"
#include "frame_builder.hpp"

namespace {

using namespace gr::coarsegrain;
using gr::coarsegrain::testing::Particles;

double at(const LineSeries& s, std::size_t snapshot, std::size_t line, std::size_t c) {
  return s.bins.means[(snapshot * s.grid.lines() + line) * kLineComponents + c];
}

LineSeries one_snapshot(const Particles& p, std::size_t ny, std::size_t nz, bool with_stress = true) {
  const ParticleFrame f = p.frame(with_stress);
  LineSeries s = make_line_series(f, ny, nz);
  add_line_snapshot(s, f);
  return s;
}

// Three free spheres and a floor particle in a 4 x 2 box. C straddles y = 0:
// it is cut by the line at y = 0.5 and, through its image, by the line at
// y = 1.5 (dy = 0.55 < r = 0.6).
Particles three_spheres() {
  Particles p;
  p.Lx = 4;
  p.Ly = 2;
  p.add(2.0, 1.0, -0.5, 0.5, {7, 7, 7}, kBottomWallParticle);  // floor surface at z = 0
  p.add(1.0, 0.7, 1.25, 0.5, {0.2, 0.1, -0.05}, kFreeParticle, {-1, 0.2, 0.1, 0.3, -2, 0, 0.4, 0, -3});
  p.add(3.0, 1.6, 1.0, 0.6, {-0.1, 0.0, 0.3}, kFreeParticle, {-2, 0, 0, 0, -1, 0.5, 0, 0.1, -1});
  p.add(0.5, 0.05, 0.8, 0.6, {0.4, -0.2, 0.0}, kFreeParticle, {-1, 0, 0, 0, -1, 0, 0, 0, -1});
  return p;
}

TEST(LineSeries, GridStartsAtTheFloorAndEndsOneDiameterAboveTheHighestTop) {
  const Particles p = three_spheres();
  const LineGrid g = line_grid_for(p.frame(), 2, 11);
  EXPECT_EQ(g.z0, 0.0);  // the floor particle's top
  // Highest free top 1.75, plus one diameter: 2.75 over 11 lines, dz = 1/4 exactly.
  EXPECT_EQ(g.dz, 0.25);
  EXPECT_EQ(g.z(0), 0.125);
  EXPECT_EQ(g.y(0), 0.5);
  EXPECT_EQ(g.y(1), 1.5);
  Particles two_d = p;
  two_d.dimension = 2;
  EXPECT_THROW(line_grid_for(two_d.frame(), 2, 11), std::invalid_argument);
  EXPECT_THROW(line_grid_for(p.frame(), 1, 11), std::invalid_argument);
}

TEST(LineSeries, EveryLineHoldsTheExactOverlapLengthsOfThreeSpheres) {
  const Particles p = three_spheres();
  const LineSeries s = one_snapshot(p, 2, 11);
  ASSERT_EQ(s.snapshots(), 1u);
  const LineGrid& g = s.grid;
  // By hand for one line: A at dy = 0.2, dz = 0.125 from (y, z) = (0.5, 1.125):
  // 2 sqrt(1/4 - 0.04 - 1/64); C (from the same line, dy = 0.45, dz = 0.325).
  const std::size_t l = 0 * g.nz + 4;
  ASSERT_EQ(g.z(4), 1.125);
  const double wa = 2 * std::sqrt(0.25 - 0.04 - 0.015625), wc = 2 * std::sqrt(0.36 - 0.2025 - 0.105625);
  EXPECT_NEAR(at(s, 0, l, kLWeight), wa + wc, 1e-15);
  EXPECT_NEAR(at(s, 0, l, kLPhi), (wa + wc) / 4.0, 1e-15);
  EXPECT_NEAR(at(s, 0, l, kLVx), (wa * 0.2 + wc * 0.4) / (wa + wc), 1e-15);
  // Every line: a brute-force sum over the free particles and their images
  // one period either side in y (the floor particle never counts).
  std::size_t lit = 0;
  for (std::size_t j = 0; j < g.ny; ++j) {
    for (std::size_t k = 0; k < g.nz; ++k) {
      double w = 0, wvx = 0, wvz = 0, wsxz = 0;
      std::vector<double> wi(p.x.size(), 0.0);
      for (std::size_t i = 0; i < p.x.size(); ++i) {
        if (p.kind[i] != kFreeParticle) continue;
        for (int m = -1; m <= 1; ++m) wi[i] += line_overlap_length(p.radius[i], p.y[i] + m * p.Ly - g.y(j), p.z[i] - g.z(k));
        w += wi[i];
        wvx += wi[i] * p.vx[i];
        wvz += wi[i] * p.vz[i];
        wsxz += wi[i] * 0.5 * (p.stress[9 * i + 2] + p.stress[9 * i + 6]);
      }
      const std::size_t line = j * g.nz + k;
      // The line positions and offsets are rounded differently here (dy of an
      // image, y - (y_j + Ly)); near tangency the square root magnifies that: 1e-14.
      EXPECT_NEAR(at(s, 0, line, kLWeight), w, 1e-14) << j << " " << k;
      if (w == 0) {
        for (std::size_t c = 0; c < kLineComponents; ++c) EXPECT_EQ(at(s, 0, line, c), 0.0) << line_component_name(c);
        continue;
      }
      ++lit;
      const double vx = wvx / w, vz = wvz / w;
      EXPECT_NEAR(at(s, 0, line, kLVx), vx, 1e-14);
      EXPECT_NEAR(at(s, 0, line, kLVz), vz, 1e-14);
      double txz = 0;
      for (std::size_t i = 0; i < p.x.size(); ++i) txz += wi[i] * (p.vx[i] - vx) * (p.vz[i] - vz);
      txz /= w;
      EXPECT_NEAR(at(s, 0, line, kLTxz), txz, 1e-14);
      // Symmetrised contact stress per Lx plus the kinetic part -phi T.
      EXPECT_NEAR(at(s, 0, line, kLSxz), wsxz / 4.0 - (w / 4.0) * txz, 1e-14);
    }
  }
  EXPECT_GT(lit, 8u);  // the brute force checked lines that hold material
  // C's image: the line at y = 1.5 sees C at dy = 0.55 on the row through its centre.
  EXPECT_GT(at(s, 0, 1 * g.nz + 2, kLWeight), 0.0);
  EXPECT_NEAR(at(s, 0, 1 * g.nz + 3, kLWeight),
              line_overlap_length(0.6, 0.55, 0.875 - 0.8) + line_overlap_length(0.6, 0.1, 0.875 - 1.0), 1e-15);
}

// Components that change sign under y -> -y (an odd number of y indices).
bool odd_in_y(std::size_t c) { return c == kLVy || c == kLTxy || c == kLTyz || c == kLSxy || c == kLSyz; }

TEST(LineSeries, MirroringTheFrameInYMirrorsTheLines) {
  gr::Rng rng(31, gr::RngStream::TestData);
  Particles p, q;
  p.Lx = q.Lx = 5;
  p.Ly = q.Ly = 4;
  for (int i = 0; i < 120; ++i) {
    const double x = rng.uniform(0, 5), y = rng.uniform(0, 4), z = rng.uniform(0, 6), r = rng.uniform(0.4, 0.6);
    const std::array<double, 3> v = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    std::array<double, 9> sig{};
    for (double& c : sig) c = rng.uniform(-1, 1);
    p.add(x, y, z, r, v, kFreeParticle, sig);
    // The mirror image: y -> Ly - y, v_y and the y rows and columns of sigma negated.
    std::array<double, 9> m = sig;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) m[3 * a + b] *= ((a == 1) != (b == 1)) ? -1.0 : 1.0;
    q.add(x, 4.0 - y, z, r, {v[0], -v[1], v[2]}, kFreeParticle, m);
  }
  const LineSeries s = one_snapshot(p, 8, 10), t = one_snapshot(q, 8, 10);
  ASSERT_EQ(s.grid.z0, t.grid.z0);
  ASSERT_EQ(s.grid.dz, t.grid.dz);
  const std::size_t ny = s.grid.ny, nz = s.grid.nz;
  std::size_t lit = 0;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t k = 0; k < nz; ++k) {
      const std::size_t l = j * nz + k, lm = (ny - 1 - j) * nz + k;
      lit += at(s, 0, l, kLWeight) > 0;
      // Same overlaps up to the round-off of Ly - y (1e-15 relative).
      for (std::size_t c = 0; c < kLineComponents; ++c)
        EXPECT_NEAR(at(t, 0, lm, c), (odd_in_y(c) ? -1.0 : 1.0) * at(s, 0, l, c),
                    1e-12 * (1.0 + std::fabs(at(s, 0, l, c))))
            << line_component_name(c) << " j " << j << " k " << k;
    }
  EXPECT_GT(lit, 60u);
}

TEST(LineSeries, UniformFlowGivesThatVelocityAndNoTemperature) {
  gr::Rng rng(37, gr::RngStream::TestData);
  Particles p;
  p.Lx = 5;
  p.Ly = 4;
  const std::array<double, 3> v = {0.6, -0.3, 0.15};
  for (int i = 0; i < 150; ++i)
    p.add(rng.uniform(0, 5), rng.uniform(0, 4), rng.uniform(0, 6), rng.uniform(0.4, 0.6), v);
  const LineSeries s = one_snapshot(p, 8, 10, /*with_stress=*/false);
  std::size_t lit = 0;
  for (std::size_t l = 0; l < s.grid.lines(); ++l) {
    if (at(s, 0, l, kLWeight) == 0) continue;
    ++lit;
    // A weighted mean of equal values: a few ulps.
    EXPECT_NEAR(at(s, 0, l, kLVx), v[0], 1e-15);
    EXPECT_NEAR(at(s, 0, l, kLVy), v[1], 1e-15);
    EXPECT_NEAR(at(s, 0, l, kLVz), v[2], 1e-15);
    // Deviations of round-off (1e-16): T and the kinetic stress are 1e-32.
    for (std::size_t c = kLTxx; c <= kLSyz; ++c) EXPECT_LE(std::fabs(at(s, 0, l, c)), 1e-28) << line_component_name(c);
  }
  EXPECT_GT(lit, 60u);
}

}  // namespace
