// coarsegrain/time_statistics (docs/coarse-graining.md: correlation-aware errors and a
// detected, not guessed, transient) against processes with known answers:
// white noise and the AR(1) process x_t = a x_{t-1} + e_t, whose
// autocorrelation is a^t and statistical inefficiency (1 + a)/(1 - a).
#include "coarsegrain/time_statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "common/rng.hpp"

namespace {

using namespace gr::coarsegrain;

// Standard normal deviates by Box-Muller from the project's generator (fixed
// seed: every run of the test sees the same numbers).
class Normal {
 public:
  explicit Normal(std::uint64_t seed) : rng_(seed, gr::RngStream::TestData) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - rng_.uniform();  // (0, 1]
    const double u2 = rng_.uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * std::numbers::pi * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  gr::Rng rng_;
  double spare_ = 0;
  bool has_spare_ = false;
};

// Stationary AR(1) with unit innovations (variance 1/(1 - a^2)).
std::vector<double> ar1(double a, std::size_t n, Normal& normal) {
  std::vector<double> x(n);
  double v = normal() / std::sqrt(1.0 - a * a);
  for (std::size_t t = 0; t < n; ++t) {
    v = a * v + normal();
    x[t] = v;
  }
  return x;
}

TEST(TimeStatistics, AutocorrelationStartsAtOneAndIsZeroForAConstantSeries) {
  Normal normal(1);
  const auto rho = autocorrelation(ar1(0.5, 1000, normal));
  ASSERT_EQ(rho.size(), 1000u);
  EXPECT_NEAR(rho[0], 1.0, 1e-15);
  for (double r : rho) EXPECT_LE(std::fabs(r), 1.0 + 1e-12);
  const auto flat = autocorrelation(std::vector<double>(64, 3.25));
  for (double r : flat) EXPECT_EQ(r, 0.0);
  EXPECT_EQ(statistical_inefficiency(std::vector<double>(64, 3.25)), 1.0);
  EXPECT_TRUE(autocorrelation({}).empty());
  EXPECT_EQ(statistical_inefficiency({2.0}), 1.0);
}

TEST(TimeStatistics, ConstantSeriesWhoseMeanIsInexactIsStillConstant) {
  // The header promises rho = 0 for a constant series and g = 1. With values
  // whose floating-point mean is not exactly the value (0.1 three times sums
  // to 0.30000000000000004), the deviations x - mean are a constant 1e-17
  // rather than 0: a "perfectly correlated" series, rho(t) = (n - t)/n, g = n.
  // A time-constant indicator then makes detect_equilibration discard
  // snapshots of a steady series (see planar_profiles_test).
  for (std::size_t n : {3u, 7u, 10u}) {
    SCOPED_TRACE(n);
    const std::vector<double> x(n, 0.1);
    double largest = 0;
    for (double r : autocorrelation(x)) largest = std::max(largest, std::fabs(r));
    EXPECT_EQ(largest, 0.0) << "largest |rho(t)|";
    EXPECT_EQ(statistical_inefficiency(x), 1.0);
    EXPECT_LE(mean_with_error(x).error, 1e-15);  // round-off of the mean only
  }
}

TEST(TimeStatistics, AutocorrelationMatchesADirectSum) {
  // The FFT result against the O(n^2) definition, rho(t) = c(t)/c(0) with
  // c(t) = sum_{s < n-t} (x_s - m)(x_{s+t} - m): round-off only.
  Normal normal(2);
  const auto x = ar1(0.7, 300, normal);
  double m = 0;
  for (double v : x) m += v;
  m /= 300.0;
  std::vector<double> c(300, 0.0);
  for (std::size_t t = 0; t < 300; ++t)
    for (std::size_t s = 0; s + t < 300; ++s) c[t] += (x[s] - m) * (x[s + t] - m);
  const auto rho = autocorrelation(x);
  for (std::size_t t = 0; t < 300; ++t) EXPECT_NEAR(rho[t], c[t] / c[0], 1e-12) << t;
}

TEST(TimeStatistics, Ar1AutocorrelationIsAToTheLag) {
  const double a = 0.9;
  Normal normal(3);
  const auto rho = autocorrelation(ar1(a, 100000, normal));
  // Bartlett's formula gives a standard deviation of rho(t) of at most 0.0055
  // for t <= 5, n = 1e5: 0.02 is ~4 sigma.
  for (int t = 1; t <= 5; ++t) EXPECT_NEAR(rho[t], std::pow(a, t), 0.02) << "lag " << t;
}

TEST(TimeStatistics, Ar1StatisticalInefficiencyApproachesTheory) {
  const double a = 0.9;
  Normal normal(4);
  const double g = statistical_inefficiency(ar1(a, 100000, normal));
  // (1 + a)/(1 - a) = 19. Sokal's window (M >= 5 g, ~95 lags) truncates a
  // tail of 0.9^95 ~ 5e-5, and the estimator's relative standard deviation is
  // sqrt(2(2M + 1)/n) ~ 6% for n = 1e5: 15% is ~2.5 sigma.
  RecordProperty("g", std::to_string(g));
  EXPECT_NEAR(g / 19.0, 1.0, 0.15) << "g = " << g;
}

TEST(TimeStatistics, WhiteNoiseHasUnitInefficiencyAndTheNaiveError) {
  Normal normal(5);
  std::vector<double> x(100000);
  for (double& v : x) v = 2.0 + 0.5 * normal();
  const double g = statistical_inefficiency(x);
  // g = 1 + 2 sum_{t <= M} rho(t) with M ~ 5 lags, each rho ~ N(0, 1/n):
  // g - 1 is a few 1e-3; the estimate is clamped at 1 from below.
  EXPECT_GE(g, 1.0);
  EXPECT_LE(g, 1.05);
  const MeanWithError m = mean_with_error(x);
  EXPECT_NEAR(m.mean, 2.0, 4 * 0.5 / std::sqrt(1e5));  // 4 sigma of the mean
  EXPECT_NEAR(m.error / (0.5 / std::sqrt(1e5)), 1.0, 0.05);  // sqrt(g) <= 1.025 and the sample sd
  EXPECT_EQ(m.inefficiency, g);
}

TEST(TimeStatistics, MeanWithErrorMatchesTheScatterOfIndependentMeans) {
  const double a = 0.9;
  const std::size_t n = 4000, runs = 400;
  Normal normal(6);
  double sum = 0, sum2 = 0, err = 0;
  for (std::size_t r = 0; r < runs; ++r) {
    const MeanWithError m = mean_with_error(ar1(a, n, normal));
    sum += m.mean;
    sum2 += m.mean * m.mean;
    err += m.error;
  }
  const double mean = sum / runs;
  const double scatter = std::sqrt((sum2 - runs * mean * mean) / (runs - 1));
  const double claimed = err / runs;
  // The true standard error: sqrt(var g / n), var = 1/(1 - a^2), g = 19.
  const double theory = std::sqrt(19.0 / (1.0 - a * a) / n);
  RecordProperty("scatter_over_theory", std::to_string(scatter / theory));
  RecordProperty("claimed_over_scatter", std::to_string(claimed / scatter));
  // The scatter of 400 means is known to 1/sqrt(2*400) = 3.5%; the claimed
  // error is biased low by a few % at n/g ~ 200 (the subtracted mean).
  EXPECT_NEAR(scatter / theory, 1.0, 0.12);
  EXPECT_NEAR(claimed / scatter, 1.0, 0.20) << "claimed " << claimed << ", scatter " << scatter;
}

TEST(TimeStatistics, DetectEquilibrationFindsTheEndOfAnExponentialTransient) {
  // AR(1) noise (a = 0.9: sd 2.29, g = 19) on top of 30 exp(-t/tau), tau = 100
  // samples: the transient falls below the noise's standard deviation at
  // t1 = tau ln(30/2.29) = 257. Chodera's start trades the bias the transient
  // leaves in the mean of series[t0:] against the samples it throws away, so
  // the test checks both sides:
  //   - the bias left, A tau exp(-t0/tau)/(n - t0), is below half the
  //     standard error sd sqrt(g/(n - t0)) (the transient is found), and the
  //     start is past t1 - tau (where the transient is still 2.7 sd);
  //   - the median start over five series is within t1 + 5 tau (not far past
  //     the transient: the method's start has a heavy upper tail, 40 seeds
  //     at n = 8000 gave 200 ... 2860 with median ~400).
  const double a = 0.9, tau = 100.0, amplitude = 30.0, g = 19.0;
  const std::size_t n = 8000;
  const double sd = 1.0 / std::sqrt(1.0 - a * a);
  const double t1 = tau * std::log(amplitude / sd);
  auto bias_over_error = [&](double t0) {
    const double m = static_cast<double>(n) - t0;
    return amplitude * tau * std::exp(-t0 / tau) / m / (sd * std::sqrt(g / m));
  };
  std::vector<std::size_t> starts;
  for (std::uint64_t seed : {7, 8, 9, 10, 11}) {
    SCOPED_TRACE(seed);
    Normal normal(seed);
    auto x = ar1(a, n, normal);
    for (std::size_t t = 0; t < n; ++t) x[t] += amplitude * std::exp(-static_cast<double>(t) / tau);
    const Equilibration e = detect_equilibration(x, 20);  // candidates every tau/5
    RecordProperty("start_seed_" + std::to_string(seed), static_cast<int>(e.start));
    EXPECT_LT(bias_over_error(static_cast<double>(e.start)), 0.5) << e.start;
    EXPECT_GE(static_cast<double>(e.start), t1 - tau) << e.start;
    EXPECT_NEAR(e.effective_samples, static_cast<double>(n - e.start) / e.inefficiency, 1e-9);
    EXPECT_FALSE(e.at_limit);
    starts.push_back(e.start);
    // The default stride (n/50 = 160 samples) must also leave the transient.
    const Equilibration d = detect_equilibration(x);
    EXPECT_EQ(d.start % 160, 0u);
    EXPECT_LT(bias_over_error(static_cast<double>(d.start)), 0.5) << d.start;
  }
  std::sort(starts.begin(), starts.end());
  EXPECT_LE(static_cast<double>(starts[2]), t1 + 5 * tau) << "median start " << starts[2];
}

TEST(TimeStatistics, DetectEquilibrationFlagsASeriesThatNeverSettles) {
  // A steadily drifting series has no steady part: the search must stop at
  // its documented limit (3n/4) and say so (at_limit), leaving a quarter.
  std::vector<double> x(1000);
  for (std::size_t t = 0; t < x.size(); ++t) x[t] = static_cast<double>(t);
  // (With the default stride, the one planar_profiles uses. A ramp's n_eff
  // is nearly flat in t0, so with a fine explicit stride the best start can
  // land a few candidates before the last one and at_limit stays false.)
  const Equilibration e = detect_equilibration(x);
  EXPECT_LE(e.start, 750u);
  EXPECT_GE(e.start, 700u);
  EXPECT_TRUE(e.at_limit) << e.start;
  EXPECT_EQ(detect_equilibration({1.0, 2.0}).start, 0u);  // too short to cut
}

}  // namespace
