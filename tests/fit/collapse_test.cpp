// fit/collapse.hpp: on synthetic data drawn from the paper's 3D, mu_p = 0.4
// law mu Theta^(1/6) = 0.20 I^0.24 + 0.32 I^0.72, with ten runs whose Theta(I)
// differ (so that mu against I does not collapse), the analysis recovers p,
// f(I) within its errors, a fit-free minimum at the true p, a bootstrap error
// of the right size, and scores the rejected alternative (rescaling I) worse.
// Degenerate input is a gr::InputError.
#include "fit/collapse.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "fit/curve_models.hpp"
#include "fit/gaussian.hpp"

namespace {

using gr::fit::CollapseOptions;
using gr::fit::CollapseResult;
using gr::fit::RheologyPoint;
using gr::fit::testing::expect_input_error;
using gr::fit::testing::gaussian;

constexpr double kP = 1.0 / 6.0;
const std::vector<double> kTrueF = {0.20, 0.24, 0.32, 0.72};
constexpr std::size_t kRuns = 10, kPerRun = 15;

double true_f(double I) { return gr::fit::master_curve(I, kTrueF[0], kTrueF[1], kTrueF[2], kTrueF[3]); }

// Ten runs of fifteen points each, I log-spread (jittered per run) over
// [1e-3, 0.3]. Run r has its own Theta(I) = c_r 1e-3 (I/0.01)^s_r, with c_r
// log-spaced over 0.1..10 and s_r in [0.25, 0.5] (Theta increases with I, as in
// the DEM), so Theta spans about three decades overall and mu = f(I) Theta^-p
// differs between runs by up to 100^(1/6) = 2.2 at the same I.
// Noise: mu carries 2% Gaussian noise (mu_err = 2% mu), the reported Theta
// 1% (Theta_err = 1% Theta); I is exact (I_err = 0.1% I is reported but the
// fit ignores x errors; its effect, 0.4 x 0.1%, is negligible).
std::vector<RheologyPoint> synthetic_runs(std::uint64_t seed) {
  gr::Rng rng(seed, gr::RngStream::TestData);
  std::vector<RheologyPoint> pts;
  for (std::size_t r = 0; r < kRuns; ++r) {
    const double c = std::pow(10.0, -1.0 + 2.0 * static_cast<double>(r) / (kRuns - 1));
    const double s = 0.25 + 0.25 * static_cast<double>((r * 7) % kRuns) / (kRuns - 1);
    for (std::size_t k = 0; k < kPerRun; ++k) {
      const double u = (static_cast<double>(k) + rng.uniform()) / kPerRun;
      const double I = std::pow(10.0, -3.0 + 2.5 * u);
      const double theta = c * 1e-3 * std::pow(I / 0.01, s);
      const double mu = true_f(I) * std::pow(theta, -kP) * (1.0 + 0.02 * gaussian(rng));
      RheologyPoint q;
      q.run = r;
      q.I = I;
      q.mu = mu;
      q.theta = theta * (1.0 + 0.01 * gaussian(rng));
      q.phi = 0.6;
      q.I_err = 1e-3 * I;
      q.mu_err = 0.02 * mu;
      q.theta_err = 0.01 * q.theta;
      q.phi_err = 1e-3;
      pts.push_back(q);
    }
  }
  return pts;
}

CollapseOptions small_options() {
  // The default grid (0..0.4 step 0.005); 40 bootstrap resamples of which 5
  // refit f(I) at every p: enough for an error of the right size, cheap.
  CollapseOptions o;
  o.bootstrap = 40;
  o.bootstrap_fits = 5;
  o.seed = 7;
  return o;
}

// f is symmetric under (a, alpha) <-> (b, beta): order the terms by exponent.
std::vector<std::size_t> term_order(const std::vector<double>& p) {
  return p[1] <= p[3] ? std::vector<std::size_t>{0, 1, 2, 3} : std::vector<std::size_t>{2, 3, 0, 1};
}

class CollapseSynthetic : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pts_ = new std::vector<RheologyPoint>(synthetic_runs(2020));
    result_ = new CollapseResult(gr::fit::analyse_collapse(*pts_, small_options()));
    const CollapseResult& r = *result_;
    std::printf("[collapse] p_best_fit = %.5f +- %.5f, p_best_free = %.5f +- %.5f, q_best_free = %.5f +- %.5f\n",
                r.p_best_fit, r.p_best_fit_err, r.p_best_free, r.p_best_free_err, r.q_best_free, r.q_best_free_err);
    std::printf("[collapse] quality mu-rescaled %.5f, I-rescaled %.5f; f chi2/dof %.4f\n", r.quality_mu_rescaled,
                r.quality_i_rescaled, r.master_curve.chi2_per_dof);
    const auto& f = r.master_curve;
    std::printf("[collapse] f: a = %.4f +- %.4f, alpha = %.4f +- %.4f, b = %.4f +- %.4f, beta = %.4f +- %.4f\n",
                f.params[0], f.errors[0], f.params[1], f.errors[1], f.params[2], f.errors[2], f.params[3],
                f.errors[3]);
  }
  static void TearDownTestSuite() {
    delete result_;
    delete pts_;
  }
  static std::vector<RheologyPoint>* pts_;
  static CollapseResult* result_;
};
std::vector<RheologyPoint>* CollapseSynthetic::pts_ = nullptr;
CollapseResult* CollapseSynthetic::result_ = nullptr;

TEST_F(CollapseSynthetic, UncollapsedDataDoNotCollapse) {
  const CollapseResult& r = *result_;
  ASSERT_EQ(r.points, kRuns * kPerRun);
  ASSERT_EQ(r.runs, kRuns);
  // The scan includes p = 0 (it starts below it).
  std::size_t k0 = r.mu_rescaled.p.size();
  for (std::size_t k = 0; k < r.mu_rescaled.p.size(); ++k)
    if (std::fabs(r.mu_rescaled.p[k]) < 1e-12) k0 = k;
  ASSERT_LT(k0, r.mu_rescaled.p.size());
  EXPECT_FALSE(r.minimum_at_edge);
  // At p = 0 (mu against I) the runs differ by up to ln 2.2 = 0.77, far above
  // the 2% noise: the measure there is many times its minimum (12 seeds:
  // 14-17x for the fit-free measure, 120-170x for chi^2/dof).
  EXPECT_GT(r.mu_rescaled.fit_free[k0], 5.0 * r.quality_mu_rescaled);
  EXPECT_GT(r.mu_rescaled.chi2_per_dof[k0], 50.0 * r.master_curve.chi2_per_dof);
  EXPECT_TRUE(r.mu_rescaled.failures.empty());
}

TEST_F(CollapseSynthetic, RecoversTheExponent) {
  const CollapseResult& r = *result_;
  // The required accuracy of p; the statistical error is ~0.0013 (printed above).
  EXPECT_NEAR(r.p_best_fit, kP, 0.01);
  EXPECT_NEAR(r.p_best_free, kP, 0.01);
  // The truth is within 4 bootstrap errors of each estimate, so the errors
  // are not far too small. The fit-free error (all 40 resamples) is the
  // yardstick for both: the chi^2 error rests on only 5 resamples here and
  // scatters by a factor ~2 from one dataset to the next. (Over 12 seeds the
  // rms deviation of either estimate from 1/6 was 0.0013-0.0014 and the mean
  // fit-free bootstrap error 0.0013: the bootstrap is honest.)
  EXPECT_LT(std::fabs(r.p_best_fit - kP), 4.0 * r.p_best_free_err);
  EXPECT_LT(std::fabs(r.p_best_free - kP), 4.0 * r.p_best_free_err);
  // Both estimates come from the same data and agree far better than 0.01.
  EXPECT_NEAR(r.p_best_fit, r.p_best_free, 3.0 * r.p_best_free_err);
}

TEST_F(CollapseSynthetic, BootstrapErrorIsPositiveAndSmall) {
  const CollapseResult& r = *result_;
  EXPECT_GT(r.p_best_fit_err, 0.0);
  EXPECT_GT(r.p_best_free_err, 0.0);
  EXPECT_LT(r.p_best_fit_err, 0.02);
  EXPECT_LT(r.p_best_free_err, 0.02);
  // The two resamplings measure the same spread: within a factor 4 of each
  // other (the 5-resample one is uncertain by ~30%; 12 seeds gave 0.4-1.3).
  EXPECT_LT(r.p_best_fit_err, 4.0 * r.p_best_free_err);
  EXPECT_GT(r.p_best_fit_err, 0.25 * r.p_best_free_err);
}

TEST_F(CollapseSynthetic, FitFreeProfileHasItsMinimumAtTheTrueExponent) {
  const auto& prof = result_->mu_rescaled;
  ASSERT_EQ(prof.p.size(), prof.fit_free.size());
  ASSERT_EQ(prof.p.size(), prof.chi2_per_dof.size());
  const auto k_free = std::min_element(prof.fit_free.begin(), prof.fit_free.end()) - prof.fit_free.begin();
  const auto k_fit = std::min_element(prof.chi2_per_dof.begin(), prof.chi2_per_dof.end()) - prof.chi2_per_dof.begin();
  const double step = prof.p[1] - prof.p[0];
  // Within two grid steps (0.01) of 1/6.
  EXPECT_LE(std::fabs(prof.p[k_free] - kP), 2.0 * step) << "grid minimum at p = " << prof.p[k_free];
  EXPECT_LE(std::fabs(prof.p[k_fit] - kP), 2.0 * step) << "grid minimum at p = " << prof.p[k_fit];
  // A single minimum: the measure decreases towards it and increases after it
  // (checked coarsely, every 0.05, so the noise on each value does not matter).
  for (std::size_t k = 10; k < prof.p.size(); k += 10) {
    if (static_cast<long>(k) < k_free - 5) {
      EXPECT_GT(prof.fit_free[k - 10], prof.fit_free[k]) << "p = " << prof.p[k];
    }
    if (static_cast<long>(k) > k_free + 15) {
      EXPECT_LT(prof.fit_free[k - 10], prof.fit_free[k]) << "p = " << prof.p[k];
    }
  }
}

TEST_F(CollapseSynthetic, MasterCurveMatchesTheTruthWithinItsErrors) {
  const auto& f = result_->master_curve;
  ASSERT_TRUE(f.converged);
  const auto o = term_order(f.params);
  // chi^2/dof ~ 1: the data's errors (2% mu with 1% Theta through p) are the
  // noise put in; sd sqrt(2/146) = 0.12, bound 3 sd.
  EXPECT_NEAR(f.chi2_per_dof, 1.0, 3.0 * std::sqrt(2.0 / static_cast<double>(f.dof)));
  // Each parameter within 3 of its reported errors of the truth. The errors
  // come from the fit at fixed p and omit the uncertainty of p; with
  // sd(p) ~ 0.0013 and <ln Theta> ~ -7 that adds a ~1% rescaling of a and b,
  // small against their errors (~13% for a, ~5% for b), so 3 is a fair bound
  // (the largest |pull| over 12 seeds was 2.2). a and alpha (and b and beta)
  // are strongly correlated, which is why each marginal error is large; the
  // function itself is checked tighter below.
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(f.params[o[k]], kTrueF[k], 3.0 * f.errors[o[k]]) << "parameter " << k;
    EXPECT_LT(f.errors[o[k]], 0.5 * kTrueF[k]) << "parameter " << k << " is barely determined";
  }
  // f itself over the data's range: 2% noise on 150 points pins it to ~0.5%,
  // but a p off by d shifts f by ~ exp(-d <ln Theta>) ~ 7 d, up to 2.8% at
  // d = 3 sd = 0.004: bound 4% (12 seeds: at most 2.6%).
  for (double I : {1e-3, 1e-2, 0.1, 0.3}) {
    const double fit = gr::fit::master_curve(I, f.params[0], f.params[1], f.params[2], f.params[3]);
    EXPECT_NEAR(fit / true_f(I), 1.0, 0.04) << "I = " << I;
  }
}

TEST_F(CollapseSynthetic, RescalingIInsteadScoresWorse) {
  // As the library reports it.
  EXPECT_GT(result_->quality_i_rescaled, result_->quality_mu_rescaled);
  ASSERT_EQ(result_->i_rescaled.p.size(), result_->i_rescaled.fit_free.size());
}

TEST_F(CollapseSynthetic, RescalingIInsteadScoresWorseOverBothSignsOfQ) {
  // The alternative mu = g(I Theta^q), scored by the same measure, scanned here
  // over q in [-1.5, 1.5]. For data from mu = Theta^-p f(I), mu falls as Theta
  // rises at fixed I, so a collapse needs x = I Theta^q to fall too: q < 0
  // (q ~ -p / (d ln f / d ln I) ~ -0.4). Even at its best q the alternative
  // must lose to rescaling mu, because f is not a power law (its local slope
  // runs from 0.26 to 0.47 over the data).
  const auto& pts = *pts_;
  std::vector<double> x(pts.size()), mu(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) mu[i] = pts[i].mu;
  double best = std::numeric_limits<double>::infinity(), q_best = 0;
  for (int k = -150; k <= 150; ++k) {
    const double q = 0.01 * k;
    for (std::size_t i = 0; i < pts.size(); ++i) x[i] = pts[i].I * std::pow(pts[i].theta, q);
    const double m = gr::fit::bhattacharjee_seno(pts, x, mu);
    if (m < best) best = m, q_best = q;
  }
  std::printf("[collapse] honest I-rescaled alternative: best q = %.2f, quality %.5f\n", q_best, best);
  EXPECT_LT(q_best, 0.0);
  EXPECT_GT(q_best, -1.5);  // an interior minimum
  // Worse by a clear margin: 12 seeds gave a ratio 2.0-2.3 (the 2% noise alone
  // gives the mu-rescaled 0.02; the alternative adds its systematic misfit).
  EXPECT_GT(best, 1.5 * result_->quality_mu_rescaled);
}

// The library scans q over the p grid, [p_min, p_max] = [0, 0.4], so it never
// looks at q < 0 where the alternative collapses best (see the test above),
// and reports the uncollapsed q = 0 value as the alternative's quality.
// Disabled until collapse.cpp scans q over both signs; run with
// --gtest_also_run_disabled_tests to see it.
TEST_F(CollapseSynthetic, LibraryScansTheAlternativeWhereItCollapses) {
  EXPECT_LT(result_->q_best_free, 0.0);
  EXPECT_LT(result_->quality_i_rescaled, 0.5 * result_->mu_rescaled.fit_free.front());
}

TEST(Collapse, CollapsedDataIsMuThetaToThePWithPropagatedErrors) {
  std::vector<RheologyPoint> pts(2);
  pts[0] = RheologyPoint{0, 0.01, 0.5, 1e-3, 0.6, 0, 0.01, 2e-5, 0};
  pts[1] = RheologyPoint{1, 0.1, 0.4, 1e-2, 0.6, 0, 1e-6, 0.0, 0};
  const auto d = gr::fit::collapsed_data(pts, kP, 0.01);
  ASSERT_EQ(d.x.size(), 2u);
  EXPECT_EQ(d.x[0], 0.01);
  const double y0 = 0.5 * std::pow(1e-3, kP);
  EXPECT_NEAR(d.y[0], y0, 1e-15);
  // sigma_y^2 = (Theta^p sigma_mu)^2 + (mu p Theta^(p-1) sigma_Theta)^2.
  const double e0 = std::hypot(std::pow(1e-3, kP) * 0.01, 0.5 * kP * std::pow(1e-3, kP - 1) * 2e-5);
  EXPECT_NEAR(d.sigma[0], e0, 1e-15);
  EXPECT_GT(d.sigma[0], 0.01 * y0);  // above the floor, so the formula is what is tested
  // Tiny errors are raised to the floor min_relative_error * y.
  EXPECT_NEAR(d.sigma[1], 0.01 * 0.4 * std::pow(1e-2, kP), 1e-15);
}

TEST(Collapse, RunWeightsScaleEachRunsErrorsSoThatEveryRunCountsAlike) {
  // Run 0 has three points, run 1 one: under run weights each run carries
  // the weight of N / R = 2 points, so run 0's errors grow by sqrt(3/2) and
  // run 1's shrink by sqrt(1/2); the sum of the weights 1/sigma^2 stays.
  std::vector<RheologyPoint> pts;
  for (std::size_t run : {0u, 0u, 0u, 1u}) pts.push_back(RheologyPoint{run, 0.01, 0.5, 1e-3, 0.6, 0, 0.01, 0, 0});
  const auto by_points = gr::fit::collapsed_data(pts, kP, 0.01);
  const auto by_runs = gr::fit::collapsed_data(pts, kP, 0.01, gr::fit::Chi2Weights::Runs);
  ASSERT_EQ(by_runs.sigma.size(), 4u);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(by_runs.sigma[k], by_points.sigma[k] * std::sqrt(1.5), 1e-15);
  EXPECT_NEAR(by_runs.sigma[3], by_points.sigma[3] * std::sqrt(0.5), 1e-15);
  double w_points = 0, w_runs = 0, w_run0 = 0, w_run1 = 0;
  for (int k = 0; k < 4; ++k) {
    w_points += 1 / (by_points.sigma[k] * by_points.sigma[k]);
    w_runs += 1 / (by_runs.sigma[k] * by_runs.sigma[k]);
    (k < 3 ? w_run0 : w_run1) += 1 / (by_runs.sigma[k] * by_runs.sigma[k]);
  }
  EXPECT_NEAR(w_runs, w_points, 1e-9 * w_points);
  EXPECT_NEAR(w_run0, w_run1, 1e-9 * w_run0);
}

TEST(Collapse, UnderRunWeightsARunWithManyPointsNoLongerDominatesTheMasterCurve) {
  // Two runs on master curves a factor 1.2 apart in amplitude, one with 60
  // points, one with 6, equal relative errors. Weighted by points, f follows
  // the big run (its amplitude within 5% of that run's); weighted by runs,
  // f lies between them, about the geometric middle.
  std::vector<RheologyPoint> pts;
  auto add = [&](std::size_t run, int n, double factor) {
    for (int k = 0; k < n; ++k) {
      const double I = std::pow(10.0, -3.0 + 2.5 * (k + 0.5) / n);
      RheologyPoint q;
      q.run = run;
      q.I = I;
      q.theta = 1e-3;
      q.mu = factor * true_f(I) / std::pow(q.theta, kP);
      q.phi = 0.6;
      q.I_err = 1e-3 * I;
      q.mu_err = 0.02 * q.mu;
      pts.push_back(q);
    }
  };
  add(0, 60, 1.0);
  add(1, 6, 1.2);
  auto fitted = [&](gr::fit::Chi2Weights w) {
    const auto d = gr::fit::collapsed_data(pts, kP, 0.01, w);
    return gr::fit::fit_curve_multistart(gr::fit::master_curve_model(), d, gr::fit::master_curve_starts()).best;
  };
  const auto by_points = fitted(gr::fit::Chi2Weights::Points), by_runs = fitted(gr::fit::Chi2Weights::Runs);
  const double I = 0.01, f0 = true_f(I);
  auto f_at = [&](const gr::fit::FitResult& r) { return gr::fit::master_curve(I, r.params[0], r.params[1], r.params[2], r.params[3]); };
  EXPECT_NEAR(f_at(by_points) / f0, 1.0, 0.05);
  EXPECT_NEAR(f_at(by_runs) / f0, std::sqrt(1.2), 0.03);
}

TEST(Collapse, EffectiveVarianceAddsTheIErrorThroughTheSlopeOfF) {
  // f'(I) against a central difference, then sigma^2 = sigma_y^2 + (f' sigma_I)^2.
  const std::vector<double> f = {kTrueF[0], kTrueF[1], kTrueF[2], kTrueF[3]};
  for (double I : {1e-4, 1e-2, 0.3}) {
    const double h = 1e-6 * I;
    EXPECT_NEAR(gr::fit::master_curve_slope(I, f), (true_f(I + h) - true_f(I - h)) / (2 * h),
                1e-6 * gr::fit::master_curve_slope(I, f));
  }
  std::vector<RheologyPoint> pts = {RheologyPoint{0, 1e-3, 0.3, 1e-3, 0.6, 4e-4, 0.003, 1e-5, 0},
                                    RheologyPoint{1, 1e-2, 0.4, 1e-2, 0.6, 0, 0.004, 1e-4, 0}};
  const auto y_only = gr::fit::collapsed_data(pts, kP, 0.01);
  const auto xy = gr::fit::collapsed_data(pts, kP, 0.01, gr::fit::Chi2Weights::Points, &f);
  EXPECT_NEAR(xy.sigma[0], std::hypot(y_only.sigma[0], gr::fit::master_curve_slope(1e-3, f) * 4e-4), 1e-15);
  EXPECT_GT(xy.sigma[0], 2 * y_only.sigma[0]);  // the I term is what is tested
  EXPECT_EQ(xy.sigma[1], y_only.sigma[1]);      // no I error, no change
  EXPECT_EQ(xy.y, y_only.y);
}

TEST(Collapse, UnderEffectiveVarianceOutliersWithUncertainIPullTheMasterCurveLess) {
  // One run on the true curve with well-known I; a second run's low-I points
  // lie at 3/4 of the curve with I uncertain by 50%. With y errors alone those
  // points pull f down at low I; with the I errors carried through f's slope
  // they weigh less (the slope there is steep), and f stays nearer the
  // truth, with a smaller chi^2/dof. The exponent is not scanned: p = kP.
  std::vector<RheologyPoint> pts;
  // n points of run `run` over I = 1e-4 .. 1e-4 * 10^decades, at `factor` f.
  auto add = [&](std::size_t run, int n, double decades, double factor, double relative_I_error) {
    for (int k = 0; k < n; ++k) {
      RheologyPoint q;
      q.run = run;
      q.I = std::pow(10.0, -4.0 + decades * (k + 0.5) / n);
      q.theta = 1e-3;
      q.mu = factor * true_f(q.I) / std::pow(q.theta, kP);
      q.phi = 0.6;
      q.I_err = relative_I_error * q.I;
      q.mu_err = 0.01 * q.mu;
      pts.push_back(q);
    }
  };
  add(0, 40, 3.5, 1.0, 1e-3);
  add(1, 10, 1.0, 0.75, 0.5);
  gr::fit::CollapseOptions y_opts, xy_opts;
  y_opts.p_min = xy_opts.p_min = kP;  // a one-point scan: f at p = kP
  y_opts.p_max = xy_opts.p_max = kP;
  y_opts.bootstrap = xy_opts.bootstrap = 0;
  xy_opts.chi2_errors = gr::fit::Chi2Errors::EffectiveVariance;
  const auto with_y = gr::fit::analyse_collapse(pts, y_opts), with_xy = gr::fit::analyse_collapse(pts, xy_opts);
  EXPECT_EQ(with_xy.chi2_errors, gr::fit::Chi2Errors::EffectiveVariance);
  auto f_at = [](const gr::fit::FitResult& r, double I) {
    return gr::fit::master_curve(I, r.params[0], r.params[1], r.params[2], r.params[3]);
  };
  const double I = 3e-4;
  const double err_y = std::fabs(f_at(with_y.master_curve, I) / true_f(I) - 1.0);
  const double err_xy = std::fabs(f_at(with_xy.master_curve, I) / true_f(I) - 1.0);
  EXPECT_GT(err_y, 0.05);  // the outliers do pull f under y errors: a test that can fail
  EXPECT_LT(err_xy, 0.5 * err_y);
  EXPECT_LT(with_xy.master_curve.chi2_per_dof, with_y.master_curve.chi2_per_dof);
}

TEST(Collapse, BhattacharjeeSenoIsZeroForIdenticalCurvesAndLnOfAConstantRatio) {
  // Two runs on one power law in log-log: the piecewise-linear interpolation
  // is exact, so identical curves score 0 and a factor k between them scores ln k.
  std::vector<RheologyPoint> pts;
  std::vector<double> x, y;
  for (std::size_t run = 0; run < 2; ++run)
    for (int k = 0; k < 6; ++k) {
      RheologyPoint q;
      q.run = run;
      pts.push_back(q);
      x.push_back(std::pow(10.0, -3.0 + 0.5 * k + 0.1 * run));
      y.push_back(0.3 * std::pow(x.back(), 0.4));
    }
  EXPECT_NEAR(gr::fit::bhattacharjee_seno(pts, x, y), 0.0, 1e-14);
  for (std::size_t i = 6; i < 12; ++i) y[i] *= 1.5;
  EXPECT_NEAR(gr::fit::bhattacharjee_seno(pts, x, y), std::log(1.5), 1e-14);
  // No overlap in x: nothing to compare, the worst score.
  for (std::size_t i = 6; i < 12; ++i) x[i] *= 1e6;
  EXPECT_GE(gr::fit::bhattacharjee_seno(pts, x, y), 1e300);
}

TEST(Collapse, DegenerateInputIsAnInputError) {
  const auto pts = synthetic_runs(1);
  CollapseOptions o = small_options();
  o.bootstrap = 2;
  o.bootstrap_fits = 0;
  o.p_step = 0.05;  // these inputs must fail before or at the first fits
  {
    // One run.
    std::vector<RheologyPoint> one(pts.begin(), pts.begin() + kPerRun);
    expect_input_error([&] { gr::fit::analyse_collapse(one, o); }, "at least two runs");
  }
  {
    // Every point at one I: f(I) is undetermined.
    auto same = pts;
    for (auto& q : same) q.I = 0.01;
    expect_input_error([&] { gr::fit::analyse_collapse(same, o); }, "every point is at the same x");
  }
  for (int field = 0; field < 3; ++field) {
    auto bad = pts;
    (field == 0 ? bad[17].I : field == 1 ? bad[17].mu : bad[17].theta) = std::nan("");
    expect_input_error([&] { gr::fit::analyse_collapse(bad, o); }, "finite I, mu, Theta > 0");
  }
  {
    auto bad = pts;
    bad[3].theta = -1e-3;
    expect_input_error([&] { gr::fit::analyse_collapse(bad, o); }, "finite I, mu, Theta > 0");
  }
  {
    auto bad = pts;
    bad[5].mu_err = std::nan("");
    expect_input_error([&] { gr::fit::analyse_collapse(bad, o); }, "not finite");
  }
  {
    std::vector<RheologyPoint> few(pts.begin(), pts.begin() + 5);
    few[3].run = 1;
    expect_input_error([&] { gr::fit::analyse_collapse(few, o); }, "only 5 points");
  }
}

// The runs are counted from the points: fit_rheology's run list includes runs
// whose every point was cut (read_fields_file still adds the run), and one
// surviving run must be the "at least two runs" error, not a collapse of one
// curve with itself (fit-free quality 1e300, p_best_free = p_min).
TEST(Collapse, PointsOfOnlyOneRunAreAnInputError) {
  const auto pts = synthetic_runs(1);
  std::vector<RheologyPoint> one(pts.begin(), pts.begin() + kPerRun);
  CollapseOptions o = small_options();
  o.bootstrap = 2;
  o.bootstrap_fits = 0;
  o.p_step = 0.05;
  expect_input_error([&] { gr::fit::analyse_collapse(one, o); }, "at least two runs");
}

}  // namespace
