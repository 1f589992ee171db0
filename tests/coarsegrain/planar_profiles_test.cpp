// coarsegrain/planar_profiles (docs/coarse-graining.md): time averages of a synthetic
// snapshot series, the derived quantities (P, tau, gamma_dot, mu, I, Theta),
// the cut flags (kept as flags, set exactly where the rules say), and the
// block-jackknife errors (zero for a constant series, ~1/sqrt(n) for white
// noise).
#include "coarsegrain/planar_profiles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/rng.hpp"

namespace {

using namespace gr::coarsegrain;

// A synthetic series written snapshot by snapshot: the grid, and the raw rows.
struct Rows {
  PlanarSeries meta;            // grid, dimension, area; no snapshots
  std::size_t snapshots = 0;
  std::vector<double> values;   // [snapshot][plane][component]
};

Rows empty_series(int dimension, std::size_t planes, std::size_t snapshots) {
  Rows r;
  r.meta.grid.z0 = 0;
  r.meta.grid.spacing = 0.25;
  r.meta.grid.count = planes;
  r.meta.dimension = dimension;
  r.meta.area = 10;
  r.snapshots = snapshots;
  r.values.assign(snapshots * planes * kPlanarComponents, 0.0);
  return r;
}

double& value(Rows& r, std::size_t t, std::size_t k, std::size_t c) {
  return r.values[(t * r.meta.grid.count + k) * kPlanarComponents + c];
}

// The series of these rows at dt = 1, in bins of `bin_length` snapshots.
PlanarSeries series_of(const Rows& r, std::size_t bin_length = 1) {
  PlanarSeries s = r.meta;
  s.bins.row_size = s.grid.count * kPlanarComponents;
  s.bins.bin_length = bin_length;
  for (std::size_t t = 0; t < r.snapshots; ++t) {
    const auto first = r.values.begin() + static_cast<long>(t * s.bins.row_size);
    add_planar_row(s, static_cast<double>(t), std::vector<double>(first, first + static_cast<long>(s.bins.row_size)));
  }
  return s;
}

// 81 planes over z = 0..20, 8 identical snapshots (averaging time 8), walls
// at 1 and 19 (flag below z = 4 and above z = 16). Regions, all binary-exact
// numbers so that time means are exact:
//   phi = 0.25 (dilute) on z in [5, 6], 0.625 elsewhere;
//   v_x = z/2 up to z = 10, then 5 + (z - 10)/128: gamma_dot 1/2 (total shear
//     4), 0.2539 at z = 10 (2.03), 1/128 above (0.0625 < 1: low shear);
//   sigma_zz = +1/2 (P < 0) on z in [12, 13], 0 at z = 14, -1 elsewhere.
PlanarSeries flagged_series(int dimension) {
  Rows s = empty_series(dimension, 81, 8);
  for (std::size_t t = 0; t < 8; ++t) {
    for (std::size_t k = 0; k < 81; ++k) {
      const double z = s.meta.grid.z(k);
      value(s, t, k, kWeight) = 1;
      value(s, t, k, kPhi) = (z >= 5 && z <= 6) ? 0.25 : 0.625;
      value(s, t, k, kVx) = z <= 10 ? 0.5 * z : 5 + (z - 10) / 128.0;
      value(s, t, k, kTxx) = 0.015625;
      value(s, t, k, kSzz) = (z >= 12 && z <= 13) ? 0.5 : (z == 14 ? 0.0 : -1.0);
      value(s, t, k, kSxz) = 0.3125;  // the series holds the symmetrised stress
      value(s, t, k, kWallBottom) = 1;
      value(s, t, k, kWallTop) = 19;
    }
  }
  return series_of(s);
}

ProfileOptions all_snapshots() {
  ProfileOptions o;
  o.start = 0;
  return o;
}

TEST(PlanarProfiles, ATimeConstantSeriesIsSteadyFromTheStart) {
  // Nothing changes in time, so there is no transient to discard. Fails with
  // start = 3 of 8: the indicators are constant, but their means are not
  // bit-exact, and autocorrelation() then reports g = n (time_statistics_test,
  // ConstantSeriesWhoseMeanIsInexactIsStillConstant).
  const PlanarProfiles p = planar_profiles(flagged_series(2));
  EXPECT_EQ(p.start, 0u);
  EXPECT_EQ(p.snapshots_used, 8u);
}

TEST(PlanarProfiles, CutFlagsAreSetExactlyWhereTheRulesSay) {
  const PlanarProfiles p = planar_profiles(flagged_series(2), all_snapshots());
  EXPECT_EQ(p.snapshots_used, 8u);
  EXPECT_DOUBLE_EQ(p.averaging_time, 8.0);
  EXPECT_EQ(p.wall_bottom, 1.0);
  EXPECT_EQ(p.wall_top, 19.0);
  ASSERT_EQ(p.cut.size(), 81u);
  std::size_t kept = 0;
  for (std::size_t k = 0; k < 81; ++k) {
    const double z = p.z[k];
    std::uint8_t expected = 0;
    if (z > 10) expected |= kCutLowShear;
    if (z >= 5 && z <= 6) expected |= kCutDilute;
    if (z < 4 || z > 16) expected |= kCutNearWall;  // exactly 3 d away is kept
    if ((z >= 12 && z <= 13) || z == 14) expected |= kCutNoPressure;
    EXPECT_EQ(static_cast<int>(p.cut[k]), static_cast<int>(expected)) << "z = " << z;
    kept += p.cut[k] == 0;
  }
  EXPECT_EQ(kept, 25u - 5u);  // z in [4, 10] without [5, 6]
}

TEST(PlanarProfiles, ThresholdsComeFromTheOptions) {
  ProfileOptions o = all_snapshots();
  o.min_total_shear = 0;
  o.min_phi = 0.25;      // phi = 0.25 is not below it
  o.wall_distance = 0.5;
  const PlanarProfiles p = planar_profiles(flagged_series(2), o);
  for (std::size_t k = 0; k < 81; ++k) {
    const double z = p.z[k];
    std::uint8_t expected = 0;
    if (z < 1.5 || z > 18.5) expected |= kCutNearWall;
    if ((z >= 12 && z <= 13) || z == 14) expected |= kCutNoPressure;
    EXPECT_EQ(static_cast<int>(p.cut[k]), static_cast<int>(expected)) << "z = " << z;
  }
  // A periodic (Lees-Edwards) series has no walls to stay away from.
  PlanarSeries periodic = flagged_series(2);
  periodic.periodic_z = true;
  for (std::uint8_t c : planar_profiles(periodic, all_snapshots()).cut) EXPECT_EQ(c & kCutNearWall, 0);
}

TEST(PlanarProfiles, DerivedQuantitiesFollowTheirDefinitions) {
  for (int dim : {2, 3}) {
    SCOPED_TRACE(dim);
    const PlanarProfiles p = planar_profiles(flagged_series(dim), all_snapshots());
    const std::size_t k = 32;  // z = 8: kept
    ASSERT_EQ(p.z[k], 8.0);
    ASSERT_EQ(p.cut[k], 0);
    auto at = [&](const char* name) { return p.field(name).value[k]; };
    EXPECT_EQ(at("phi"), 0.625);
    EXPECT_EQ(at("vx"), 4.0);
    EXPECT_EQ(at("sigma_zz"), -1.0);
    EXPECT_EQ(at("P"), 1.0);
    EXPECT_EQ(at("sigma_xz"), 0.3125);
    EXPECT_EQ(at("tau"), 0.3125);
    EXPECT_DOUBLE_EQ(at("gamma_dot"), 0.5);
    EXPECT_DOUBLE_EQ(at("mu"), 0.3125);
    EXPECT_DOUBLE_EQ(at("Theta"), 0.015625);  // rho_s T_xx / P
    // 3D: gamma_dot d / sqrt(P/rho_s); 2D: gamma_dot / sqrt(P/m), m = pi/4.
    EXPECT_DOUBLE_EQ(at("I"), dim == 3 ? 0.5 : 0.5 * std::sqrt(std::numbers::pi / 4.0));
    // Where P <= 0 the ratios are undefined and reported as 0.
    for (std::size_t q : {48u, 56u}) {
      EXPECT_EQ(p.field("mu").value[q], 0.0);
      EXPECT_EQ(p.field("I").value[q], 0.0);
      EXPECT_EQ(p.field("Theta").value[q], 0.0);
    }
    EXPECT_THROW(p.field("no such field"), std::out_of_range);
  }
}

TEST(PlanarProfiles, JackknifeErrorsOfAConstantSeriesAreZero) {
  const PlanarProfiles p = planar_profiles(flagged_series(2), all_snapshots());
  EXPECT_GE(p.blocks, 2u);
  for (const Profile& f : p.fields) {
    ASSERT_EQ(f.error.size(), 81u);
    // Leave-one-block-out means of equal numbers differ by round-off only.
    for (std::size_t k = 0; k < 81; ++k)
      EXPECT_LE(f.error[k], 1e-14 * std::max(1.0, std::fabs(f.value[k]))) << f.name << " z = " << p.z[k];
  }
}

TEST(PlanarProfiles, NeedsTwoSnapshots) {
  EXPECT_THROW(planar_profiles(series_of(empty_series(2, 5, 1))), std::invalid_argument);
}

// White noise around fixed profiles: phi = 0.6 + 0.01 e, sigma_zz = -1 + 0.05 e.
Rows noisy_rows(std::size_t snapshots, std::uint64_t seed) {
  gr::Rng rng(seed, gr::RngStream::TestData);
  auto normal = [&]() {  // Box-Muller, one deviate per call
    const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  };
  Rows s = empty_series(2, 5, snapshots);
  for (std::size_t t = 0; t < snapshots; ++t) {
    for (std::size_t k = 0; k < 5; ++k) {
      value(s, t, k, kPhi) = 0.6 + 0.01 * normal();
      value(s, t, k, kSzz) = -1.0 + 0.05 * normal();
      value(s, t, k, kVx) = s.meta.grid.z(k) + 0.1 * normal();
      value(s, t, k, kWallTop) = 1;
      value(s, t, k, kTxx) = 0.01 * (1.0 + 0.1 * normal());
      value(s, t, k, kTxxCentre) = 0.008 * (1.0 + 0.1 * normal());
      value(s, t, k, kSxz) = 0.3 + 0.05 * normal();
    }
  }
  return s;
}

PlanarSeries noisy_series(std::size_t snapshots, std::uint64_t seed) { return series_of(noisy_rows(snapshots, seed)); }

TEST(PlanarProfiles, JackknifeErrorsShrinkAsOneOverRootNForWhiteNoise) {
  ProfileOptions o;
  o.start = 0;  // fix n: the transient detection is tested elsewhere
  double ratio_phi[2], ratio_P[2], err_phi[2];
  const std::size_t n[2] = {400, 6400};
  for (int r = 0; r < 2; ++r) {
    const PlanarProfiles p = planar_profiles(noisy_series(n[r], 20 + r), o);
    EXPECT_EQ(p.snapshots_used, n[r]);
    EXPECT_EQ(p.blocks, 20u);  // uncorrelated: g ~ 1, so the 20-block cap
    double sp = 0, sP = 0, e = 0;
    for (std::size_t k = 0; k < 5; ++k) {
      sp += p.field("phi").error[k] / (0.01 / std::sqrt(static_cast<double>(n[r])));
      sP += p.field("P").error[k] / (0.05 / std::sqrt(static_cast<double>(n[r])));
      e += p.field("phi").error[k];
    }
    ratio_phi[r] = sp / 5;
    ratio_P[r] = sP / 5;
    err_phi[r] = e / 5;
  }
  for (int r = 0; r < 2; ++r) {
    // A 20-block jackknife error is known to 1/sqrt(2*19) = 16%; the mean of
    // 5 independent planes to 7%: 25% is 3.5 sigma.
    EXPECT_NEAR(ratio_phi[r], 1.0, 0.25) << n[r];
    EXPECT_NEAR(ratio_P[r], 1.0, 0.25) << n[r];
  }
  // 16 times the snapshots: a quarter of the error (two 7% estimates: 25%).
  EXPECT_NEAR(err_phi[0] / err_phi[1], 4.0, 1.0);
}

TEST(PlanarProfiles, BinsOfSnapshotsGiveTheSnapshotSeriesAverages) {
  // 400 snapshots kept one by one, or in 40 bins of 10: the means are the
  // same numbers (to round-off), the variance over snapshots of the plane
  // velocity (a nonlinear statistic, carried by the within-bin variance)
  // included; 20 jackknife blocks of 20 snapshots are the same blocks, so the
  // errors agree too. Fails if a bin's velocity is a plain mean, if the bins'
  // own scatter is dropped from vx_variance, or if the bins are not weighted
  // by their snapshot counts.
  const Rows rows = noisy_rows(400, 7);
  ProfileOptions o;
  o.start = 0;
  const PlanarProfiles one = planar_profiles(series_of(rows, 1), o);
  const PlanarProfiles ten = planar_profiles(series_of(rows, 10), o);
  ASSERT_EQ(one.blocks, 20u);
  ASSERT_EQ(ten.blocks, 20u);
  for (const Profile& f : one.fields) {
    const Profile& g = ten.field(f.name);
    for (std::size_t k = 0; k < f.value.size(); ++k) {
      const double scale = std::max(std::fabs(f.value[k]), 1e-12);
      EXPECT_NEAR(g.value[k], f.value[k], 1e-12 * scale) << f.name << " plane " << k;
      EXPECT_NEAR(g.error[k], f.error[k], 1e-9 * std::max(f.error[k], 1e-12)) << f.name << " error, plane " << k;
    }
  }
  EXPECT_GT(one.field("vx_variance").value[2], 0.005);  // 0.1^2 = 0.01, phi-weighted
  // 403 snapshots in bins of 10: the last, open bin of 3 counts with weight 3.
  Rows longer = noisy_rows(403, 7);
  const PlanarProfiles a = planar_profiles(series_of(longer, 1), o), b = planar_profiles(series_of(longer, 10), o);
  EXPECT_EQ(b.snapshots_used, 403u);
  EXPECT_NEAR(b.field("phi").value[1], a.field("phi").value[1], 1e-13);
  EXPECT_NEAR(b.field("vx_variance").value[1], a.field("vx_variance").value[1], 1e-13);
}

TEST(PlanarProfiles, AStartInsideABinMovesToTheNextBin) {
  const Rows rows = noisy_rows(100, 8);
  ProfileOptions o;
  o.start = 23;
  EXPECT_EQ(planar_profiles(series_of(rows, 1), o).start, 23u);
  const PlanarProfiles p = planar_profiles(series_of(rows, 10), o);
  EXPECT_EQ(p.start, 30u);
  EXPECT_EQ(p.snapshots_used, 70u);
  o.start = 95;  // two bins are kept at least
  EXPECT_EQ(planar_profiles(series_of(rows, 10), o).start, 80u);
}

}  // namespace
