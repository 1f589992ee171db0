// coarsegrain/planar_series (docs/coarse-graining.md): instantaneous plane fields from
// hand-built particle frames whose answers are known exactly: lattices of
// known packing fraction, uniform translation, an imposed linear velocity
// profile on a plane-symmetric lattice, hand-computed contact stresses, wall
// surfaces, and the Lees-Edwards images of a periodic box.
#include "coarsegrain/planar_series.hpp"

#include <gtest/gtest.h>

#include <array>
#include <tuple>
#include <cmath>
#include <numbers>
#include <vector>

#include "coarsegrain/imposed_shear.hpp"
#include "coarsegrain/planar_profiles.hpp"
#include "coarsegrain/weights.hpp"
#include "common/rng.hpp"
#include "frame_builder.hpp"

namespace {

using namespace gr::coarsegrain;
using gr::coarsegrain::testing::Particles;

constexpr double kPi = std::numbers::pi;

PlanarSeries one_snapshot(const Particles& p, double spacing, bool with_stress = true) {
  const ParticleFrame f = p.frame(with_stress);
  PlanarSeries s = make_planar_series(f, spacing);
  add_planar_snapshot(s, f);
  return s;
}

// Touching spheres of radius 1/2 on the unit simple-cubic lattice, nz layers
// with centres at z = m + 1/2 (or the 2D square lattice of disks).
Particles lattice(int dimension, int n_side, int nz) {
  Particles p;
  p.dimension = dimension;
  p.Lx = n_side;
  p.Ly = dimension == 3 ? n_side : 0.0;
  for (int m = 0; m < nz; ++m)
    for (int i = 0; i < n_side; ++i)
      for (int j = 0; j < (dimension == 3 ? n_side : 1); ++j)
        p.add(i + 0.5, dimension == 3 ? j + 0.5 : 0.0, m + 0.5, 0.5);
  return p;
}

TEST(PlanarSeries, GridCoversTheFreeParticlesPaddedByOneDiameter) {
  const Particles p = lattice(3, 2, 5);  // centres 0.5 ... 4.5
  const PlanarGrid g = planar_grid_for(p.frame(), 0.25);
  EXPECT_EQ(g.spacing, 0.25);
  EXPECT_LE(g.z(0), 0.5 - 1.0);
  EXPECT_GT(g.z(0), 0.5 - 1.0 - 0.25);
  EXPECT_GE(g.z(g.count - 1), 4.5 + 1.0);
  EXPECT_LT(g.z(g.count - 1), 4.5 + 1.0 + 2 * 0.25);
  EXPECT_THROW(planar_grid_for(p.frame(), 0.6), std::invalid_argument);  // docs/coarse-graining.md: at most 0.5 d
  EXPECT_THROW(planar_grid_for(p.frame(), 0.0), std::invalid_argument);
}

TEST(PlanarSeries, EveryPlaneOfACubicLatticeHasItsExactCrossSection) {
  const Particles p = lattice(3, 4, 6);
  const PlanarSeries s = one_snapshot(p, 0.25);
  ASSERT_EQ(s.snapshots(), 1u);
  EXPECT_EQ(s.area, 16.0);
  for (std::size_t k = 0; k < s.grid.count; ++k) {
    // One unit cell per unit area: phi is the cut of the layers within r.
    double expected = 0;
    for (int m = 0; m < 6; ++m) expected += sphere_slice_area(0.5, s.grid.z(k) - (m + 0.5));
    EXPECT_NEAR(s.at(0, k, kPhi), expected, 1e-13) << "z = " << s.grid.z(k);
    EXPECT_NEAR(s.at(0, k, kWeight), 16.0 * expected, 1e-12) << "z = " << s.grid.z(k);
  }
}

TEST(PlanarSeries, PhiOverOneLatticePeriodIsPiOverSixForACubicLattice) {
  const Particles p = lattice(3, 4, 8);
  // A power-of-two spacing puts the planes exactly at z = -1/2 + k h.
  const double h = 1.0 / 256.0;
  const PlanarSeries s = one_snapshot(p, h);
  ASSERT_EQ(s.grid.z(0), -0.5);
  // The period [3, 4) (the layer centred at 3.5), deep inside.
  const std::size_t k0 = static_cast<std::size_t>(std::llround((3.0 - s.grid.z0) / h));
  ASSERT_EQ(s.grid.z(k0), 3.0);
  double sum = 0;
  for (std::size_t k = k0; k < k0 + 256; ++k) sum += s.at(0, k, kPhi);
  const double mean = sum / 256.0;
  // Planes at dz = -1/2 + m h sample pi (1/4 - dz^2); their mean of dz^2 is
  // 1/12 + h^2/6 exactly, so the plane average is pi/6 - pi h^2/6 (round-off:
  // 1e-12), within the sampling error pi h^2/6 = 8e-6 of the lattice's pi/6.
  EXPECT_NEAR(mean, kPi / 6.0 - kPi * h * h / 6.0, 1e-12);
  EXPECT_NEAR(mean, kPi / 6.0, 1e-5);
}

TEST(PlanarSeries, PhiOverOneLatticePeriodIsPiOverFourForASquareLattice) {
  const Particles p = lattice(2, 8, 8);
  const double h = 1.0 / 1024.0;
  const PlanarSeries s = one_snapshot(p, h);
  EXPECT_EQ(s.area, 8.0);  // A = Lx in 2D
  const std::size_t k0 = static_cast<std::size_t>(std::llround((3.0 - s.grid.z0) / h));
  ASSERT_EQ(s.grid.z(k0), 3.0);
  double sum = 0;
  for (std::size_t k = k0; k < k0 + 1024; ++k) sum += s.at(0, k, kPhi);
  // The chord 2 sqrt(1/4 - dz^2) has square-root zeros at the layer edges:
  // equally spaced sampling errs by ~0.83 h^1.5 (2.5e-5 at h = 2^-10, checked
  // numerically); bound it by h^1.5 = 3.1e-5 (0.004% of pi/4).
  EXPECT_NEAR(sum / 1024.0, kPi / 4.0, std::pow(h, 1.5));
}

Particles random_cloud(int dimension, std::size_t n, std::uint64_t seed) {
  gr::Rng rng(seed, gr::RngStream::TestData);
  Particles p;
  p.dimension = dimension;
  p.Lx = 5;
  p.Ly = dimension == 3 ? 5 : 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::array<double, 9> sig{};
    for (double& c : sig) c = rng.uniform(-1, 1);
    p.add(rng.uniform(0, 5), dimension == 3 ? rng.uniform(0, 5) : 0.0, rng.uniform(0, 10), rng.uniform(0.4, 0.6),
          {0, 0, 0}, 0, sig);
  }
  return p;
}

TEST(PlanarSeries, UniformTranslationGivesThatVelocityNoTemperatureNoStress) {
  for (int dim : {3, 2}) {
    SCOPED_TRACE(dim);
    Particles p = random_cloud(dim, 300, 7);
    const std::array<double, 3> v = {0.3, dim == 3 ? -0.2 : 0.0, 0.7};
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      p.vx[i] = v[0];
      p.vy[i] = v[1];
      p.vz[i] = v[2];
    }
    const PlanarSeries s = one_snapshot(p, 0.25, /*with_stress=*/false);
    std::size_t covered = 0;
    for (std::size_t k = 0; k < s.grid.count; ++k) {
      if (s.at(0, k, kWeight) == 0) continue;
      ++covered;
      // A weighted mean of equal values: a few ulps (1e-15 relative).
      EXPECT_NEAR(s.at(0, k, kVx), v[0], 1e-15);
      EXPECT_NEAR(s.at(0, k, kVy), v[1], 1e-15);
      EXPECT_NEAR(s.at(0, k, kVz), v[2], 1e-15);
      // Deviations are round-off (1e-16), so T and the kinetic stress are 1e-32.
      for (std::size_t c : {kTxx, kTyy, kTzz, kTxy, kTxz, kTyz, kTxxCentre, kSxx, kSyy, kSzz, kSxy, kSxz, kSyz})
        EXPECT_LE(std::fabs(s.at(0, k, c)), 1e-28) << planar_component_name(c) << " at z = " << s.grid.z(k);
    }
    EXPECT_GT(covered, 30u);
    // Averaged over snapshots: no shear rate, no shear stress.
    PlanarSeries two = s;
    add_planar_snapshot(two, p.frame(false, 1.0));
    ProfileOptions o;
    o.start = 0;
    const PlanarProfiles prof = planar_profiles(two, o);
    const auto& phi = prof.field("phi").value;
    for (std::size_t k = 1; k + 1 < prof.z.size(); ++k) {
      EXPECT_LE(prof.field("tau").value[k], 1e-28);
      // Empty planes (the grid's padding) report v = 0; central differences
      // are only meaningful between covered planes. Round-off / h: 1e-14.
      if (phi[k - 1] > 0 && phi[k + 1] > 0) {
        EXPECT_LE(prof.field("gamma_dot").value[k], 1e-14) << prof.z[k];
      }
    }
  }
}

TEST(PlanarSeries, LinearVelocityProfileOnAPlaneSymmetricLattice) {
  // Layers every 1/2 d (overlapping spheres: the coarse-grainer does not care)
  // and planes every 1/4 d from z = -1: every plane is a layer plane or a
  // mid-plane, a mirror plane of the lattice, so the weighted mean height of
  // the particles it cuts is the plane's own: v_x(z_k) = gdot z_k exactly.
  const double gdot = 0.7;
  Particles p;
  p.Lx = p.Ly = 3;
  for (int m = 0; m <= 20; ++m)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) p.add(i + 0.5, j + 0.5, 0.5 * m, 0.5, {gdot * 0.5 * m, 0, 0});
  const ParticleFrame f = p.frame(false);
  PlanarSeries s = make_planar_series(f, 0.25);
  ASSERT_EQ(s.grid.z(0), -1.0);
  for (int t = 0; t < 4; ++t) add_planar_snapshot(s, p.frame(false, t));
  std::size_t interior = 0;
  for (std::size_t k = 0; k < s.grid.count; ++k) {
    const double z = s.grid.z(k);
    if (z < 0.5 || z > 9.5) continue;  // planes whose cut layers all exist
    ++interior;
    EXPECT_NEAR(s.at(0, k, kVx), gdot * z, 1e-14 * std::max(1.0, z)) << z;
    // Temperature about the local field: on a layer plane only that layer is
    // cut (its neighbours are tangent), T_xx = 0; on a mid-plane two layers at
    // dz = +-1/4 with equal weights, T_xx = gdot^2/16.
    const bool layer_plane = std::fmod(z, 0.5) == 0.0;
    EXPECT_NEAR(s.at(0, k, kTxx), layer_plane ? 0.0 : gdot * gdot / 16.0, 1e-14) << z;
    EXPECT_NEAR(s.at(0, k, kSxx), -s.at(0, k, kPhi) * s.at(0, k, kTxx), 1e-14) << z;
    EXPECT_NEAR(s.at(0, k, kTxz), 0.0, 1e-15) << z;
    // About the flow at each particle's centre: the interpolated plane means
    // are gdot z_i exactly, so no fluctuation is left on any plane.
    EXPECT_NEAR(s.at(0, k, kTxxCentre), 0.0, 1e-26) << z;
  }
  EXPECT_EQ(interior, 37u);
  ProfileOptions o;
  o.start = 0;
  const PlanarProfiles prof = planar_profiles(s, o);
  for (std::size_t k = 0; k < prof.z.size(); ++k) {
    if (prof.z[k] < 0.75 || prof.z[k] > 9.25) continue;  // central differences of interior planes
    EXPECT_NEAR(prof.field("gamma_dot").value[k], gdot, 1e-13) << prof.z[k];
    EXPECT_NEAR(prof.field("vx").value[k], gdot * prof.z[k], 1e-13) << prof.z[k];
  }
}

TEST(PlanarSeries, TwoTouchingSpheresGiveTheirHandComputedContactStress) {
  // Spheres of radius 1/2 at z = 2 and 2.98 (overlap 0.02; normal e_z from 1
  // to 2); the force on 1 from 2 is f = (0.3, -0.2, -20) (repulsive normal
  // part kn delta = 1000 * 0.02 and a tangential part). Contact point in the
  // middle of the overlap: l_1 = 0.49 e_z, l_2 = -0.49 e_z, f_2 = -f_1, so
  // sigma_1 = sigma_2 = f (x) l / V, nonzero only in the column b = z:
  //   sigma_xz = 0.3*0.49/V, sigma_yz = -0.2*0.49/V, sigma_zz = -20*0.49/V,
  // and sigma_zx = sigma_zy = 0: the stored (symmetrised) xz and yz are half.
  const double V = 4.0 / 3.0 * kPi * 0.125;
  const double f[3] = {0.3, -0.2, -20.0};
  std::array<double, 9> sig{};
  for (int a = 0; a < 3; ++a) sig[3 * a + 2] = f[a] * 0.49 / V;
  Particles p;
  p.Lx = p.Ly = 2;
  p.add(1, 1, 2.0, 0.5, {0, 0, 0}, 0, sig);
  p.add(1, 1, 2.98, 0.5, {0, 0, 0}, 0, sig);
  const PlanarSeries s = one_snapshot(p, 0.125);
  std::size_t cut = 0;
  for (std::size_t k = 0; k < s.grid.count; ++k) {
    const double z = s.grid.z(k);
    const double a = sphere_slice_area(0.5, z - 2.0) + sphere_slice_area(0.5, z - 2.98);
    cut += a > 0;
    // sum_i A_ki sigma_i / A with A = Lx Ly = 4; a few ulps of the sums.
    EXPECT_NEAR(s.at(0, k, kSzz), a * (-20.0 * 0.49 / V) / 4.0, 1e-14) << z;
    EXPECT_NEAR(s.at(0, k, kSxz), a * (0.5 * 0.3 * 0.49 / V) / 4.0, 1e-15) << z;
    EXPECT_NEAR(s.at(0, k, kSyz), a * (0.5 * -0.2 * 0.49 / V) / 4.0, 1e-15) << z;
    for (std::size_t c : {kSxx, kSyy, kSxy}) EXPECT_EQ(s.at(0, k, c), 0.0) << planar_component_name(c);
  }
  EXPECT_EQ(cut, 15u);  // planes within 1/2 of either centre: z in (1.5, 3.48)
}

TEST(PlanarSeries, EveryStressComponentIsTheCrossSectionWeightedSum) {
  // Random sigma_i (all nine entries distinct), static particles: each plane
  // component is sum_i A_ki sym(sigma_i)[ab] / A, the symmetric part of the
  // row-major tensor (xx=0, yy=4, zz=8; xy = (1+3)/2, xz = (2+6)/2, yz = (5+7)/2),
  // the one definition the lines use too (coarsegrain/contact_stress.hpp).
  for (int dim : {3, 2}) {
    SCOPED_TRACE(dim);
    const Particles p = random_cloud(dim, 200, 11);
    const PlanarSeries s = one_snapshot(p, 0.25);
    const double area = dim == 3 ? 25.0 : 5.0;
    const std::tuple<std::size_t, int, int> map[] = {{kSxx, 0, 0}, {kSxy, 1, 3}, {kSxz, 2, 6},
                                                     {kSyy, 4, 4}, {kSyz, 5, 7}, {kSzz, 8, 8}};
    for (std::size_t k = 0; k < s.grid.count; ++k) {
      double w = 0;
      for (std::size_t i = 0; i < p.x.size(); ++i) w += plane_weight(dim, p.radius[i], s.grid.z(k) - p.z[i]);
      EXPECT_NEAR(s.at(0, k, kWeight), w, 1e-12);
      EXPECT_NEAR(s.at(0, k, kPhi), w / area, 1e-13);
      for (const auto& [c, e1, e2] : map) {
        double sum = 0;
        for (std::size_t i = 0; i < p.x.size(); ++i)
          sum += plane_weight(dim, p.radius[i], s.grid.z(k) - p.z[i]) * 0.5 *
                 (p.stress[9 * i + e1] + p.stress[9 * i + e2]);
        // Sums of ~20 terms of order 1: 1e-13 absolute is a few ulps each.
        EXPECT_NEAR(s.at(0, k, c), sum / area, 1e-13) << planar_component_name(c) << " z = " << s.grid.z(k);
      }
    }
  }
}

TEST(PlanarSeries, WallParticlesSetTheSurfacesAndDoNotContribute) {
  Particles p;
  p.dimension = 2;
  p.Lx = 4;
  p.add(0.5, 0, 0.0, 0.45, {0, 0, 0}, 1);   // bottom wall: top at 0.45
  p.add(1.5, 0, 0.2, 0.55, {0, 0, 0}, 1);   // bottom wall: top at 0.75 (highest)
  p.add(0.5, 0, 6.0, 0.5, {9, 9, 9}, 2);    // top wall: bottom at 5.5
  p.add(2.5, 0, 5.9, 0.5, {9, 9, 9}, 2);    // top wall: bottom at 5.4 (lowest)
  p.add(1.0, 0, 3.0, 0.5, {0.25, 0, 0}, 0, {1, 0, 0, 0, 0, 0, 0, 0, 0});
  const PlanarSeries s = one_snapshot(p, 0.25);
  // The grid follows the free particle only.
  EXPECT_LE(s.grid.z(0), 2.0);
  EXPECT_GT(s.grid.z(0), 1.75);
  for (std::size_t k = 0; k < s.grid.count; ++k) {
    EXPECT_NEAR(s.at(0, k, kWallBottom), 0.75, 1e-15);
    EXPECT_NEAR(s.at(0, k, kWallTop), 5.4, 1e-15);
    EXPECT_NEAR(s.at(0, k, kWeight), disk_chord(0.5, s.grid.z(k) - 3.0), 1e-15);
    if (s.at(0, k, kWeight) > 0) {
      EXPECT_EQ(s.at(0, k, kVx), 0.25);  // the walls' 9s never enter
    }
    EXPECT_EQ(s.at(0, k, kTxx), 0.0);
  }
}

TEST(PlanarSeries, LeesEdwardsImagesCrossThePeriodicBoundary) {
  // Periodic z over Lz = 10; the image above moves at +2 in x. A (z = 0.1,
  // vx = 0.3) is seen near Lz through its image at 10.1 moving at 2.3; B
  // (z = 9.9, vx = -0.1) is seen near 0 through its image at -0.1 moving at
  // -2.1.
  Particles p;
  p.Lx = p.Ly = 2;
  p.periodic_z = true;
  p.Lz = 10;
  p.le_velocity = 2.0;
  p.add(1, 1, 0.1, 0.5, {0.3, 0, 0}, 0, {0, 0, 1.5, 0, 0, 0, 0, 0, 0});  // sigma_xz = 1.5
  p.add(1, 1, 9.9, 0.5, {-0.1, 0, 0});
  const PlanarSeries s = one_snapshot(p, 0.25);
  EXPECT_TRUE(s.periodic_z);
  ASSERT_EQ(s.grid.count, 40u);  // planes tile [0, Lz)
  EXPECT_EQ(s.grid.z(0), 0.0);
  EXPECT_EQ(s.grid.spacing, 0.25);
  auto w = [](double dz) { return sphere_slice_area(0.5, dz); };
  // Plane z = 0: A at dz = 0.1, B's image at dz = 0.1: equal weights.
  EXPECT_NEAR(s.at(0, 0, kWeight), 2 * w(0.1), 1e-15);
  EXPECT_NEAR(s.at(0, 0, kVx), 0.5 * (0.3 - 2.1), 1e-15);
  EXPECT_NEAR(s.at(0, 0, kTxx), 1.2 * 1.2, 1e-14);
  // Plane z = 9.75: B at dz = 0.15, A's image at dz = 0.35 moving at 2.3.
  const double wb = w(0.15), wa = w(0.35);
  EXPECT_NEAR(s.at(0, 39, kWeight), wa + wb, 1e-15);
  const double v39 = (wb * -0.1 + wa * 2.3) / (wa + wb);
  EXPECT_NEAR(s.at(0, 39, kVx), v39, 1e-14);  // 10.1 - 9.75 is 0.35 to round-off only
  EXPECT_NEAR(s.at(0, 39, kTxx), (wb * (-0.1 - v39) * (-0.1 - v39) + wa * (2.3 - v39) * (2.3 - v39)) / (wa + wb),
              1e-14);
  // A's contact stress is carried by its image too (kinetic part: T_xz = 0);
  // symmetrised, sigma_zx = 0 halves it.
  EXPECT_NEAR(s.at(0, 39, kSxz), wa * 0.75 / 4.0, 1e-15);
  // Plane z = 0.25: A at 0.15, B's image at 0.35.
  EXPECT_NEAR(s.at(0, 1, kVx), (wb * 0.3 + wa * -2.1) / (wa + wb), 1e-14);
  // z = 0.5 and 9.5 see one particle only; the middle of the box nothing.
  EXPECT_NEAR(s.at(0, 2, kVx), 0.3, 1e-15);
  EXPECT_NEAR(s.at(0, 38, kVx), -0.1, 1e-15);
  for (std::size_t k = 3; k <= 37; ++k) EXPECT_EQ(s.at(0, k, kWeight), 0.0) << k;
  // The box has no walls: the surfaces are the grid's ends.
  EXPECT_EQ(s.at(0, 0, kWallBottom), s.grid.z(0));
  EXPECT_EQ(s.at(0, 0, kWallTop), s.grid.z(39));
}

// --- The temperature about the mean flow at each particle's centre ---

TEST(CentreTemperature, TwoParticlesAtOneHeightGiveTheSameTemperatureBothWays) {
  // Disks at one height moving at +-0.4: the mean flow is 0 at that height and
  // on every plane either cuts, so both definitions give 0.4^2.
  Particles p;
  p.dimension = 2;
  p.Lx = 4;
  p.add(1, 0, 3.0, 0.5, {0.4, 0, 0});
  p.add(3, 0, 3.0, 0.5, {-0.4, 0, 0});
  const PlanarSeries s = one_snapshot(p, 0.25, false);
  std::size_t cut = 0;
  for (std::size_t k = 0; k < s.grid.count; ++k) {
    if (s.at(0, k, kWeight) == 0) continue;
    ++cut;
    EXPECT_NEAR(s.at(0, k, kTxx), 0.16, 1e-15) << s.grid.z(k);
    EXPECT_NEAR(s.at(0, k, kTxxCentre), 0.16, 1e-15) << s.grid.z(k);
  }
  EXPECT_EQ(cut, 3u);  // z = 2.75, 3, 3.25 (2.5 and 3.5 are tangent)
}

TEST(CentreTemperature, APeriodicLatticeInLinearShearHasNoCentreFluctuationAcrossTheBoundary) {
  // Lees-Edwards box Lz = 10, layers every 1/2 d moving at gdot z, the image
  // above at gdot Lz: every plane is a mirror plane, so the plane means are
  // gdot z_k, across z = 0 and Lz too. The paper's T_xx is gdot^2/16 on the
  // mid-planes (two layers at +-1/4); about the centre there is nothing left,
  // also for the planes that interpolate between plane 39 and plane 0's image,
  // and for layer 0 stored as its image at z = Lz (moving at gdot Lz).
  const double gdot = 0.3, Lz = 10;
  Particles p;
  p.dimension = 2;
  p.Lx = 3;
  p.periodic_z = true;
  p.Lz = Lz;
  p.le_velocity = gdot * Lz;
  for (int m = 0; m < 20; ++m)
    for (int i = 0; i < 3; ++i) {
      const double z = m == 0 ? Lz : 0.5 * m;
      p.add(i + 0.5, 0, z, 0.5, {gdot * z, 0, 0});
    }
  const PlanarSeries s = one_snapshot(p, 0.25, false);
  ASSERT_EQ(s.grid.count, 40u);
  const std::vector<double> imposed = planar_txx_about(s, p.frame(false), imposed_profile_velocity(p.frame(false), gdot));
  for (std::size_t k = 0; k < s.grid.count; ++k) {
    const double z = s.grid.z(k);
    EXPECT_NEAR(s.at(0, k, kVx), gdot * z, 1e-14) << z;
    const bool layer_plane = std::fmod(z, 0.5) == 0.0;
    EXPECT_NEAR(s.at(0, k, kTxx), layer_plane ? 0.0 : gdot * gdot / 16.0, 1e-14) << z;
    EXPECT_NEAR(s.at(0, k, kTxxCentre), 0.0, 1e-26) << z;
    EXPECT_NEAR(imposed[k], 0.0, 1e-26) << z;
  }
}

TEST(CentreTemperature, ARandomCloudInLinearShearChargesThePaperDefinitionWithTheSpread) {
  // Overlapping disks of radius 0.4-0.6 moving exactly with v_x = gdot z_i: no
  // fluctuation at all. The paper's T_xx on a plane is then the spread of
  // gdot z_i over the disks it cuts, gdot^2 <dz^2> (r^2/4 for a disk), the
  // bias the centre definition removes; the centre definition keeps only the
  // error of interpolating the (noisy) plane means, an order smaller.
  const double gdot = 0.5;
  Particles p = random_cloud(2, 400, 21);
  for (std::size_t i = 0; i < p.x.size(); ++i) p.vx[i] = gdot * p.z[i];
  const PlanarSeries s = one_snapshot(p, 0.25, false);
  double w = 0, paper = 0, centre = 0;
  for (std::size_t k = 0; k < s.grid.count; ++k) {
    if (s.grid.z(k) < 2 || s.grid.z(k) > 8) continue;  // away from the cloud's edges
    const double a = s.at(0, k, kWeight);
    w += a;
    paper += a * s.at(0, k, kTxx);
    centre += a * s.at(0, k, kTxxCentre);
  }
  paper /= w;
  centre /= w;
  const double expected = gdot * gdot * mean_square_plane_offset(p.frame(false));
  EXPECT_NEAR(paper / expected, 1.0, 0.15) << paper << " vs " << expected;
  EXPECT_LT(centre, 0.2 * paper) << centre << " vs " << paper;
  EXPECT_GT(centre, 0.0);  // the plane means of a random cloud are not exactly linear
}

TEST(CentreTemperature, ImposedProfileTakesTheMassWeightedOffset) {
  // v_x = gdot z + 0.2 for every particle: the profile's constant is found.
  Particles p = random_cloud(3, 50, 5);
  for (std::size_t i = 0; i < p.x.size(); ++i) p.vx[i] = 0.7 * p.z[i] + 0.2;
  const std::vector<double> v = imposed_profile_velocity(p.frame(false), 0.7);
  for (std::size_t i = 0; i < p.x.size(); ++i) EXPECT_NEAR(v[i], p.vx[i], 1e-14);
  EXPECT_THROW(planar_txx_about(one_snapshot(p, 0.25, false), p.frame(false), {1.0}), std::invalid_argument);
}

}  // namespace
