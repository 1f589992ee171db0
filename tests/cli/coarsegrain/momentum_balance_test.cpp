// Momentum balance on real data (docs/coarse-graining.md: "a free check"): dem-run's
// in-situ planar fields of a 2D shear flow under gravity and of a 2D vertical
// chute must satisfy the steady planar momentum balance in the bulk, and the
// coarse-grained pressure near the top wall must match the wall's measured
// stress, which must match the imposed P_wall.
//
// The balance. Steady, x-periodic flow whose fields depend on z only: the
// divergence of the momentum flux vanishes, so div sigma + rho_s phi G = 0
// with sigma the total stress (contact + kinetic, tension positive) and G the
// gravity vector, z up:
//   d sigma_zz/dz = -rho_s phi G_z,   d sigma_xz/dz = -rho_s phi G_x.
// Gravity G(sin(theta) x - cos(theta) z):
//   shear_gravity (theta = 0, G_z = -G): d sigma_zz/dz = +rho_s phi G, i.e.
//     P = -sigma_zz grows downwards by the weight of the layer (the written-up
//     "d sigma_zz/dz = rho_s phi G_z" is this with G_z meaning +G);
//   vertical chute (theta = 90, G_x = +G): d sigma_xz/dz = -rho_s phi G, and
//     sigma_zz is uniform (G_z = -G cos(90 deg) ~ 1e-17 G).
// Integrated from the top wall (which pushes down with P_wall):
//   -sigma_zz(z) = P_wall - G_z int_z^inf rho_s phi dz'.
// Units: rho_s = 1, G = G_over_G0 * G0 with G0 = P0/(75 rho_s d) in 2D.
//
// The pointwise derivative of noisy, layered profiles is useless; the test
// compares least-squares slopes over the bulk: the slope of sigma(z) against
// -G_i times the slope of Phi(z) = int_{z1}^{z} phi dz' (trapezoid over the
// planes), which also accounts for phi varying across the bulk. Both are
// linear in the snapshot series, so their difference per snapshot is a time
// series whose mean is the imbalance of the time-averaged profiles. Its
// standard error comes from 10 contiguous blocks: the per-snapshot imbalance
// is mostly the acceleration of the planes' momentum (a time derivative), so
// it is anticorrelated, g < 1, and mean_with_error (which clamps g at 1 to
// stay conservative) would overstate the error by 2-3x.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "cli_support.hpp"
#include "coarsegrain/planar_profiles.hpp"
#include "coarsegrain/time_statistics.hpp"

namespace {

using namespace gr::testing;
using namespace gr::testing::cg;
using gr::coarsegrain::mean_with_error;
using gr::coarsegrain::MeanWithError;

struct Flow {
  std::string name, geometry, load;
  double P_wall, G_over_G0, theta_deg;
};

struct Measured {
  double rel_error = 0, rel_se = 0;        // slope of sigma vs slope of the body force (block error)
  double rel_se_clamped = 0;               // the same from mean_with_error (g clamped at 1)
  double slope_sigma = 0, slope_weight = 0;
  double bulk_lo = 0, bulk_hi = 0;
  MeanWithError wall, top;                 // wall stress series; coarse-grained P near the top
  double zz_slope = 0, zz_slope_se = 0;    // chute: d sigma_zz/dz in the bulk (block error)
};

// Mean and standard error of a series from `blocks` contiguous block means.
MeanWithError block_mean(const std::vector<double>& x, std::size_t blocks = 10) {
  MeanWithError r;
  const std::size_t n = x.size();
  std::vector<double> means;
  for (std::size_t b = 0; b < blocks; ++b) {
    double s = 0;
    const std::size_t b0 = n * b / blocks, b1 = n * (b + 1) / blocks;
    for (std::size_t t = b0; t < b1; ++t) s += x[t];
    means.push_back(s / static_cast<double>(b1 - b0));
  }
  for (double m : means) r.mean += m / static_cast<double>(blocks);
  double ss = 0;
  for (double m : means) ss += (m - r.mean) * (m - r.mean);
  r.error = std::sqrt(ss / static_cast<double>(blocks - 1) / static_cast<double>(blocks));
  return r;
}

double slope(const std::vector<double>& z, const std::vector<double>& y) {
  double mz = 0, my = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    mz += z[i];
    my += y[i];
  }
  mz /= static_cast<double>(z.size());
  my /= static_cast<double>(z.size());
  double num = 0, den = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    num += (z[i] - mz) * (y[i] - my);
    den += (z[i] - mz) * (z[i] - mz);
  }
  return num / den;
}

// The bulk: every cut flag clear except low shear (the slowly sheared
// bottom of the shear cell, the plug in the middle of the chute: the balance
// holds with or without shear), which includes "at least 3 d from each wall".
std::vector<std::size_t> bulk_planes(const PlanarGroup& g) {
  std::vector<std::size_t> bulk;
  for (std::size_t k = 0; k < g.profiles.at("z").size(); ++k)
    if ((g.cut[k] & ~gr::coarsegrain::kCutLowShear) == 0) bulk.push_back(k);
  return bulk;
}

// Per steady snapshot: the slopes of the two sides of the momentum balance
// over the bulk, of sigma_zz, and the top planes' estimate of P_wall; and the
// sum of the sigma_zz profiles over the snapshots.
struct SnapshotMeasures {
  std::vector<double> mismatch, sigma_slope, weight_slope, top, zz_slope;
  std::vector<double> szz_sum;
};

SnapshotMeasures measure_snapshots(const PlanarGroup& g, const std::vector<std::size_t>& bulk, std::size_t start,
                                   double Gx, double Gz) {
  const bool shear_balance = Gx != 0;  // chute: test the x balance; else the z balance
  const auto& z = g.profiles.at("z");
  const std::size_t nk = z.size(), nc = gr::coarsegrain::kPlanarComponents, ns = g.series_time.size();
  const double h = z[1] - z[0];
  auto at = [&](std::size_t t, std::size_t k, std::size_t comp) { return g.series_values[(t * nk + k) * nc + comp]; };
  std::vector<double> zb;
  for (std::size_t k : bulk) zb.push_back(z[k]);
  SnapshotMeasures r;
  r.szz_sum.assign(nk, 0.0);
  const std::size_t top_planes = 4;  // the top 1 d of the bulk
  for (std::size_t t = start; t < ns; ++t) {
    std::vector<double> sig, Phi, szz;
    double cumulative = 0;
    for (std::size_t i = 0; i < bulk.size(); ++i) {
      const std::size_t k = bulk[i];
      if (i > 0) cumulative += 0.5 * h * (at(t, k - 1, gr::coarsegrain::kPhi) + at(t, k, gr::coarsegrain::kPhi));
      Phi.push_back(cumulative);
      szz.push_back(at(t, k, gr::coarsegrain::kSzz));
      sig.push_back(shear_balance ? at(t, k, gr::coarsegrain::kSxz) : at(t, k, gr::coarsegrain::kSzz));
    }
    const double bs = slope(zb, sig);
    const double bw = -(shear_balance ? Gx : Gz) * slope(zb, Phi);  // rho_s = 1
    r.sigma_slope.push_back(bs);
    r.weight_slope.push_back(bw);
    r.mismatch.push_back(bs - bw);
    r.zz_slope.push_back(slope(zb, szz));
    // -sigma_zz(z) + G_z int_z^inf phi dz' over the top planes of the bulk:
    // an estimate of P_wall per plane, averaged over the top 1 d.
    double q = 0;
    for (std::size_t i = bulk.size() - top_planes; i < bulk.size(); ++i) {
      const std::size_t k0 = bulk[i];
      double above = 0;
      for (std::size_t k = k0; k + 1 < nk; ++k)
        above += 0.5 * h * (at(t, k, gr::coarsegrain::kPhi) + at(t, k + 1, gr::coarsegrain::kPhi));
      q += -at(t, k0, gr::coarsegrain::kSzz) + Gz * above;
    }
    r.top.push_back(q / static_cast<double>(top_planes));
    for (std::size_t k = 0; k < nk; ++k) r.szz_sum[k] += at(t, k, gr::coarsegrain::kSzz);
  }
  return r;
}

// The stored profile is the time average of the steady snapshots (stresses
// are plain means; 1e-12 relative is round-off of two summation orders).
void expect_profile_is_the_average(const PlanarGroup& g, const std::vector<double>& szz_sum, std::size_t snapshots) {
  const auto& szz_profile = g.profiles.at("sigma_zz");
  double scale = 0;
  for (double v : szz_profile) scale = std::max(scale, std::fabs(v));
  for (std::size_t k = 0; k < szz_sum.size(); ++k)
    EXPECT_NEAR(szz_sum[k] / static_cast<double>(snapshots), szz_profile[k], 1e-12 * scale) << k;
}

void print_and_record(const Flow& flow, const Measured& m, const PlanarGroup& g, std::size_t start, std::size_t ns) {
  std::printf(
      "[ %s ] bulk z in [%.2f, %.2f] (walls %.2f, %.2f), steady from snapshot %zu of %zu\n"
      "  momentum balance: slope of sigma %.5f, of the body-force term %.5f: relative error %+.4f +- %.4f "
      "(mean_with_error: +- %.4f)\n"
      "  sigma_zz slope %.5f +- %.5f\n"
      "  wall normal stress %.4f +- %.4f (P_wall %.4g); coarse-grained P at the top %.4f +- %.4f\n",
      flow.name.c_str(), m.bulk_lo, m.bulk_hi, g.wall_bottom, g.wall_top, start, ns, m.slope_sigma,
      m.slope_weight, m.rel_error, m.rel_se, m.rel_se_clamped, m.zz_slope, m.zz_slope_se, m.wall.mean,
      m.wall.error, flow.P_wall, m.top.mean, m.top.error);
  ::testing::Test::RecordProperty("relative_error", std::to_string(m.rel_error));
  ::testing::Test::RecordProperty("relative_error_se", std::to_string(m.rel_se));
  ::testing::Test::RecordProperty("wall_stress", std::to_string(m.wall.mean));
  ::testing::Test::RecordProperty("coarse_grained_top_P", std::to_string(m.top.mean));
}

Measured run_and_measure(const Flow& flow) {
  ScratchDir dir("momentum-" + flow.name);
  // delta_n = 100 steps (0.13 t0), 2000 outputs (260 t0 of production after
  // the automatic compaction): ~20 s on one core per run. The imbalance
  // decorrelates within an output interval, so frequent outputs buy
  // statistics at no extra stepping. No checkpoints (a 21 MB series each);
  // every snapshot kept (no bins), since the balance is tested per snapshot.
  const std::string c = write_case(
      dir, flow.name + ".ini",
      case_2d(flow.geometry, flow.load, 100, 2000, "checkpoint_every = 1000000000\n[coarsegrain]\nseries_bins = 2000\n"));
  const auto run = dem_run(dir, c, "r");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  if (run.exit_code != 0) return {};
  const std::string run_file = (dir / "r.run.h5").string();
  const PlanarGroup g = read_planar_group(run_file, "fields/planar");

  const double G = flow.G_over_G0 / 75.0;
  const double th = flow.theta_deg * std::numbers::pi / 180.0;
  const double Gx = G * std::sin(th), Gz = -G * std::cos(th);
  const auto& z = g.profiles.at("z");
  const std::size_t ns = g.series_time.size();
  const std::vector<std::size_t> bulk = bulk_planes(g);
  EXPECT_GE(bulk.size(), 40u) << "the bulk should span at least 10 d";
  if (bulk.size() < 2) return {};
  EXPECT_EQ(bulk.back() - bulk.front() + 1, bulk.size()) << "one contiguous bulk";
  Measured m;
  m.bulk_lo = z[bulk.front()];
  m.bulk_hi = z[bulk.back()];
  EXPECT_GE(m.bulk_lo - g.wall_bottom, 3.0);
  EXPECT_GE(g.wall_top - m.bulk_hi, 3.0);
  const std::size_t start = static_cast<std::size_t>(g.start);
  // Enough of the run must be steady (the detection searches up to 3/4):
  // at least a third, for the block means below. Where the detection
  // settles varies with the trajectory, not with the physics: of 1500
  // outputs, the shear-with-gravity run was found steady from snapshot
  // 840 on one trajectory and below 750 on others, the vertical chute from
  // 1110 on another (balanced within its error there too), hence 2000.
  EXPECT_LE(start, 2 * ns / 3) << "steady for less than a third of the run";

  const SnapshotMeasures s = measure_snapshots(g, bulk, start, Gx, Gz);
  expect_profile_is_the_average(g, s.szz_sum, ns - start);
  const MeanWithError mm = block_mean(s.mismatch);
  const MeanWithError ms = block_mean(s.sigma_slope), mw = block_mean(s.weight_slope);
  m.slope_sigma = ms.mean;
  m.slope_weight = mw.mean;
  m.rel_error = ms.mean / mw.mean - 1.0;
  m.rel_se = mm.error / std::fabs(mw.mean);
  m.rel_se_clamped = mean_with_error(s.mismatch).error / std::fabs(mw.mean);
  const MeanWithError zz = block_mean(s.zz_slope);
  m.zz_slope = zz.mean;
  m.zz_slope_se = zz.error;
  m.top = mean_with_error(s.top);

  // The wall's own stress over the same steady outputs (the time series has
  // one row per output, as the snapshot series).
  const auto wall_series = read_timeseries(run_file, "wall_normal_stress");
  EXPECT_EQ(wall_series.size(), ns);
  m.wall = mean_with_error(std::vector<double>(wall_series.begin() + static_cast<long>(start), wall_series.end()));
  print_and_record(flow, m, g, start, ns);
  return m;
}

void expect_balanced(const Flow& flow, const Measured& m) {
  // Required: within 2% in the bulk, and consistent with zero within 3
  // standard errors. The error must be small enough for the 2% to mean
  // something: below 1.5% (three seeds gave 0.7-1.8% for these runs).
  EXPECT_LT(std::fabs(m.rel_error), 0.02) << "+- " << m.rel_se;
  EXPECT_LT(std::fabs(m.rel_error), 3 * m.rel_se);
  EXPECT_LT(m.rel_se, 0.015);
  // The feedback holds the wall at P_wall: within 3 standard errors.
  EXPECT_LT(std::fabs(m.wall.mean - flow.P_wall), 3 * m.wall.error)
      << m.wall.mean << " +- " << m.wall.error << " vs " << flow.P_wall;
  EXPECT_GT(m.wall.error, 0.0);
  // The coarse-grained stress near the wall carries the wall's load: within
  // 3 combined standard errors (conservative: the two are correlated).
  const double e = std::hypot(m.top.error, m.wall.error);
  EXPECT_LT(std::fabs(m.top.mean - m.wall.mean), 3 * e) << m.top.mean << " +- " << m.top.error;
}

TEST(MomentumBalance, ShearUnderGravityHoldsTheWeightOfTheLayer) {
  const Flow flow{"shear_gravity", "shear_gravity", "P_wall_over_P0 = 1\nG_over_G0 = 8\nV_wall_over_V0 = 0.2\n",
                  1.0, 8.0, 0.0};
  const Measured m = run_and_measure(flow);
  if (HasFailure()) return;
  expect_balanced(flow, m);
}

TEST(MomentumBalance, VerticalChuteShearStressCarriesTheWeight) {
  const Flow flow{"chute", "chute", "P_wall_over_P0 = 4\nG_over_G0 = 18\ntheta_deg = 90\n", 4.0, 18.0, 90.0};
  const Measured m = run_and_measure(flow);
  if (HasFailure()) return;
  expect_balanced(flow, m);
  // No body force along z: sigma_zz uniform across the bulk, to 3 standard
  // errors of its slope.
  EXPECT_LT(std::fabs(m.zz_slope), 3 * m.zz_slope_se) << m.zz_slope << " +- " << m.zz_slope_se;
}

}  // namespace
