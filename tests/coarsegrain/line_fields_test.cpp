// coarsegrain/line_fields (docs/coarse-graining.md, "Inclined chute: lines"):
// time averages and the shearing-plane basis on lattices whose answers are
// known exactly: a uniform flow, a shear along z and a shear along y.
#include "coarsegrain/line_fields.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "frame_builder.hpp"

namespace {

using namespace gr::coarsegrain;
using gr::coarsegrain::testing::Particles;

// Spheres of radius 1/2 in columns at (x, y) = (i + 1/2, j + 1/2), layers at
// z = m/2 (m = 0 .. 12), each with contact stress -1 (an isotropic pressure
// of 1 per particle) and velocity v(y, z). A line at y_j = j + 1/2 passes
// through column j only; the lines sit at the mid-heights -1/4 + k/2, each
// cutting two layers at distance 1/4 (one at the ends), with equal weights.
constexpr int kNx = 3, kNy = 6, kLayers = 13;
constexpr std::size_t kNz = kLayers + 3;  // dz = 8 / 16 = 1/2 (see snapshot_accumulator_test)

Particles lattice(const std::function<std::array<double, 3>(double y, double z)>& v) {
  Particles p;
  p.Lx = kNx;
  p.Ly = kNy;
  for (int m = 0; m < kLayers; ++m)
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i)
        p.add(i + 0.5, j + 0.5, 0.5 * m, 0.5, v(j + 0.5, 0.5 * m), kFreeParticle, {-1, 0, 0, 0, -1, 0, 0, 0, -1});
  return p;
}

LineFields fields_of(const Particles& p) {
  LineSeries s = make_line_series(p.frame(), kNy, kNz);
  for (int t = 0; t < 4; ++t) add_line_snapshot(s, p.frame(true, t));
  ProfileOptions o;
  o.start = 0;
  return line_fields(s, o);
}

// Two layers (n_x spheres each) cut at distance 1/4 by a line of length Lx.
const double kPhiInterior = 2.0 * kNx * 2.0 * std::sqrt(0.25 - 0.0625) / kNx;

// Interior lines: two layers cut, both neighbours in z and y within the material.
bool interior(const LineFields& f, std::size_t k) { return f.grid.z(k) > 0.5 && f.grid.z(k) < 5.5; }

TEST(LineFields, UniformFlowHasThatVelocityNoShearAndNoTemperature) {
  const LineFields f = fields_of(lattice([](double, double) { return std::array<double, 3>{0.4, 0, -0.1}; }));
  EXPECT_EQ(f.snapshots_used, 4u);
  EXPECT_EQ(f.averaging_time, 4.0);  // t_last - t_start plus one interval
  std::size_t checked = 0;
  for (std::size_t j = 0; j < f.grid.ny; ++j)
    for (std::size_t k = 0; k < f.grid.nz; ++k) {
      if (!interior(f, k)) continue;
      const std::size_t l = j * f.grid.nz + k;
      ++checked;
      EXPECT_NEAR(f.field("vx").value[l], 0.4, 1e-15);
      EXPECT_LE(f.field("gamma_dot").value[l], 1e-14);
      EXPECT_LE(f.field("Txx").value[l], 1e-28);
      EXPECT_LE(f.field("Theta").value[l], 1e-28);
      EXPECT_LE(f.field("mu").value[l], 1e-28);
      // Isotropic contact stress -1 per particle: P = phi whatever the basis.
      EXPECT_NEAR(f.field("phi").value[l], kPhiInterior, 1e-14);
      EXPECT_NEAR(f.field("P").value[l], kPhiInterior, 1e-14);
      // Identical snapshots: nothing varies between jackknife blocks.
      EXPECT_LE(f.field("vx").error[l], 1e-14);
      // No shear at all: the total-shear cut applies everywhere.
      EXPECT_TRUE(f.cut[l] & kCutLowShear);
    }
  EXPECT_EQ(checked, kNy * 10u);
}

TEST(LineFields, ShearAlongZGivesTheRateTheBasisAndTheta) {
  const double g = 0.3;
  const LineFields f = fields_of(lattice([&](double, double z) { return std::array<double, 3>{g * z, 0, 0}; }));
  std::size_t checked = 0;
  for (std::size_t j = 0; j < f.grid.ny; ++j)
    for (std::size_t k = 0; k < f.grid.nz; ++k) {
      if (!interior(f, k)) continue;
      const std::size_t l = j * f.grid.nz + k;
      ++checked;
      // Equal weights on layers at z_k +- 1/4: the line's mean is g z_k, its
      // fluctuation (g / 4)^2.
      EXPECT_NEAR(f.field("vx").value[l], g * f.grid.z(k), 1e-14);
      EXPECT_NEAR(f.field("gamma_dot").value[l], g, 1e-13);
      EXPECT_NEAR(f.field("n_y").value[l], 0.0, 1e-13);
      EXPECT_NEAR(f.field("n_z").value[l], 1.0, 1e-13);
      EXPECT_NEAR(f.field("Txx").value[l], g * g / 16, 1e-15);
      EXPECT_NEAR(f.field("P").value[l], kPhiInterior, 1e-14);
      EXPECT_NEAR(f.field("tau").value[l], 0.0, 1e-15);  // v_z = 0: no kinetic shear stress, contact isotropic
      EXPECT_NEAR(f.field("Theta").value[l], g * g / 16 / kPhiInterior, 1e-14);
      EXPECT_NEAR(f.field("I").value[l], g / std::sqrt(kPhiInterior), 1e-13);
    }
  EXPECT_EQ(checked, kNy * 10u);
}

TEST(LineFields, ShearAlongYTurnsTheBasis) {
  // v_x = g y: every line moves with its column, so no temperature; away from
  // the periodic seam (j = 0 and ny - 1 see the jump from g Ly to 0) the
  // gradient is g along y, n = y and P = -sigma_yy.
  const double g = 0.2;
  const LineFields f = fields_of(lattice([&](double y, double) { return std::array<double, 3>{g * y, 0, 0}; }));
  std::size_t checked = 0;
  for (std::size_t j = 1; j + 1 < f.grid.ny; ++j)
    for (std::size_t k = 0; k < f.grid.nz; ++k) {
      if (!interior(f, k)) continue;
      const std::size_t l = j * f.grid.nz + k;
      ++checked;
      EXPECT_NEAR(f.field("vx").value[l], g * f.grid.y(j), 1e-14);
      EXPECT_NEAR(f.field("gamma_dot").value[l], g, 1e-13);
      EXPECT_NEAR(f.field("n_y").value[l], 1.0, 1e-13);
      EXPECT_NEAR(f.field("n_z").value[l], 0.0, 1e-13);
      EXPECT_NEAR(f.field("P").value[l], kPhiInterior, 1e-13);
      EXPECT_LE(f.field("Theta").value[l], 1e-28);
      EXPECT_LE(f.field("tau").value[l], 1e-15);
      EXPECT_FALSE(f.cut[l] & kCutNoPressure);
    }
  EXPECT_EQ(checked, (kNy - 2) * 10u);
}

}  // namespace
