// The algebraic planar predictor against manufactured profiles: choose I(z),
// Theta(z) and P(z), set mu = Theta^-p f(I) (or mu = mu_loc(I)) and
// sigma_xz = +-mu P, and the predictor must give back I(z) to the bisection's
// precision and v(z) = integral of I sqrt(P/m_I) dz to trapezoid accuracy,
// with observed order 2. Then: no flow below mu_s under the local law,
// stresses outside a law's range reported (never NaN), errors over the uncut
// planes only, the anchor.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "continuum/planar_predictor.hpp"

namespace {

using namespace gr::continuum;

// I(z) = I0 exp(z), P(z) = (1 + z)^2: gamma_dot = I sqrt(P/m_I) = (I0/sqrt(m_I)) (1 + z) e^z,
// v(z) = v0 + (I0/sqrt(m_I)) z e^z exactly (m_I = 1 in 3D, pi/4 in 2D).
struct Manufactured {
  PlanarInput in;
  std::vector<double> I, v;
};

constexpr double kI0 = 0.01, kV0 = 0.1;

Manufactured manufactured(std::size_t n, int dimension, double sign, const std::function<double(double, double)>& mu_of) {
  Manufactured m;
  m.in.dimension = dimension;
  const double root_m = dimension == 3 ? 1.0 : std::sqrt(std::numbers::pi / 4.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double z = 2.0 * static_cast<double>(k) / static_cast<double>(n - 1);
    const double I = kI0 * std::exp(z), P = (1 + z) * (1 + z), theta = 1e-3 * (1 + 0.5 * z);
    m.in.z.push_back(z);
    m.in.P.push_back(P);
    m.in.theta.push_back(theta);
    m.in.sigma_xz.push_back(sign * mu_of(I, theta) * P);
    m.I.push_back(I);
    m.v.push_back(kV0 + sign * kI0 / root_m * z * std::exp(z));
    m.in.cut.push_back(0);
  }
  m.in.v_dem = m.v;  // the "DEM" is the exact profile
  return m;
}

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0;
  for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, std::fabs(a[i] - b[i]));
  return e;
}

double max_rel_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0;
  for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, std::fabs(a[i] - b[i]) / std::fabs(b[i]));
  return e;
}

// Observed order of the velocity error over a sequence of grids (spacing halved).
void expect_second_order(const std::vector<double>& errors) {
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    EXPECT_GT(order, 1.95) << "grid " << i;
    EXPECT_LT(order, 2.05) << "grid " << i;
  }
}

TEST(PlanarPredictor, ThetaLawRecoversTheManufacturedProfileAtSecondOrder3D) {
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  std::vector<double> v_err, l2;
  for (std::size_t n : {21, 41, 81, 161}) {
    const Manufactured m = manufactured(n, 3, +1, [&](double I, double th) { return r.mu(I, th); });
    const PlanarPrediction p = predict_planar(m.in, r);
    ASSERT_TRUE(p.theta.available);
    EXPECT_EQ(p.anchor, 0u);
    EXPECT_EQ(p.uncut, n);
    EXPECT_LT(max_rel_diff(p.theta.I, m.I), 1e-11);
    EXPECT_EQ(p.theta.below_range + p.theta.above_range, 0u);
    EXPECT_DOUBLE_EQ(p.theta.v[0], kV0);
    v_err.push_back(max_abs_diff(p.theta.v, m.v));
    l2.push_back(p.theta.relative_l2_error);
  }
  EXPECT_LT(v_err.back(), 1e-5);
  expect_second_order(v_err);
  expect_second_order(l2);
}

TEST(PlanarPredictor, ThetaLawUsesTheDiskMassIn2D) {
  const gr::fit::Rheology r = gr::fit::builtin_rheology("2d-mup0.4");
  std::vector<double> v_err;
  for (std::size_t n : {41, 81, 161}) {
    const Manufactured m = manufactured(n, 2, +1, [&](double I, double th) { return r.mu(I, th); });
    const PlanarPrediction p = predict_planar(m.in, r);
    EXPECT_LT(max_rel_diff(p.theta.I, m.I), 1e-11);
    v_err.push_back(max_abs_diff(p.theta.v, m.v));
  }
  EXPECT_LT(v_err.back(), 1e-5);
  expect_second_order(v_err);
  // No mu_loc in the paper's 2D fits: the local law is reported unavailable.
  const Manufactured m = manufactured(11, 2, +1, [&](double I, double th) { return r.mu(I, th); });
  const PlanarPrediction p = predict_planar(m.in, r);
  EXPECT_FALSE(p.local.available);
  EXPECT_NE(p.local.unavailable_reason.find("mu_loc"), std::string::npos);
}

TEST(PlanarPredictor, LocalLawRecoversTheManufacturedProfileAndFollowsTheStressSign) {
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  for (double sign : {+1.0, -1.0}) {
    std::vector<double> v_err;
    for (std::size_t n : {21, 41, 81, 161}) {
      const Manufactured m = manufactured(n, 3, sign, [&](double I, double) { return (*r.mu_loc)(I); });
      const PlanarPrediction p = predict_planar(m.in, r);
      ASSERT_TRUE(p.local.available);
      EXPECT_LT(max_rel_diff(p.local.I, m.I), 1e-11);
      for (double g : p.local.gamma_dot) EXPECT_EQ(std::signbit(g), sign < 0);
      v_err.push_back(max_abs_diff(p.local.v, m.v));
    }
    EXPECT_LT(v_err.back(), 1e-5);
    expect_second_order(v_err);
  }
}

TEST(PlanarPredictor, NoFlowBelowTheYieldStressUnderTheLocalLaw) {
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  const double mu_s = r.mu_loc->mu_s;
  PlanarInput in;
  in.dimension = 3;
  // Planes 0-2 sheared above yield, 3-6 below mu_s (a plug), 7-9 above again.
  const std::vector<double> mu = {0.45, 0.42, 0.40, 0.34, 0.30, 0.2, 0.349, 0.40, 0.42, 0.45};
  for (std::size_t k = 0; k < mu.size(); ++k) {
    in.z.push_back(0.5 * static_cast<double>(k));
    in.P.push_back(2.0);
    in.sigma_xz.push_back(mu[k] * 2.0);
    in.theta.push_back(1e-3);
    in.v_dem.push_back(static_cast<double>(k));
    in.cut.push_back(0);
  }
  const PlanarPrediction p = predict_planar(in, r);
  ASSERT_TRUE(p.local.available);
  for (std::size_t k = 0; k < mu.size(); ++k) {
    if (mu[k] < mu_s) {
      EXPECT_EQ(p.local.status[k], kPlaneBelowRange) << k;
      EXPECT_EQ(p.local.gamma_dot[k], 0.0) << k;
      EXPECT_EQ(p.local.I[k], 0.0) << k;
    } else {
      EXPECT_EQ(p.local.status[k], kPlaneFlowing) << k;
      EXPECT_GT(p.local.gamma_dot[k], 0.0) << k;
    }
  }
  EXPECT_EQ(p.local.below_range, 4u);
  // Between two non-flowing planes the velocity does not change.
  EXPECT_EQ(p.local.v[4], p.local.v[5]);
  // The theta law has no yield stress: every plane flows.
  for (std::size_t k = 0; k < mu.size(); ++k) EXPECT_EQ(p.theta.status[k], kPlaneFlowing) << k;

  const LocalInverse inv(*r.mu_loc);
  double I = -1;
  EXPECT_EQ(inv.solve(mu_s - 1e-9, &I), kPlaneBelowRange);
  EXPECT_EQ(I, 0.0);
  EXPECT_EQ(inv.solve(mu_s + 0.05, &I), kPlaneFlowing);
  EXPECT_NEAR((*r.mu_loc)(I), mu_s + 0.05, 1e-12);
}

TEST(PlanarPredictor, StressesOutsideALawsRangeAreReportedNeverNaN) {
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  const LocalInverse inv(*r.mu_loc);
  // mu_loc rises from mu_s to a maximum and then falls (the exponent turns
  // negative at large I): only the rising branch is inverted.
  // (paper's 3D law: mu_loc = 0.89 at I = 5).
  EXPECT_NEAR(inv.peak_friction(), 0.890, 0.001);
  EXPECT_NEAR(inv.peak_inertial_number(), 5.0, 0.2);
  PlanarInput in;
  in.dimension = 3;
  // 0: fine; 1: above the local law's peak (theta law still fine); 2: mu
  // Theta^p above f(1e3) (above both); 3: no pressure; 4: Theta = 0.
  in.z = {0, 1, 2, 3, 4};
  in.P = {1, 1, 1, 0, 1};
  in.sigma_xz = {0.4, 1.2, 500, 0, 0.4};
  in.theta = {1e-3, 1e-3, 1e-3, 0, 0};
  in.v_dem = {0, 1, 2, 3, 4};
  in.cut = {0, 0, 0, 8, 0};
  const PlanarPrediction p = predict_planar(in, r);
  EXPECT_EQ(p.local.status[0], kPlaneFlowing);
  EXPECT_EQ(p.local.status[1], kPlaneAboveRange);
  EXPECT_EQ(p.theta.status[1], kPlaneFlowing);
  EXPECT_EQ(p.theta.status[2], kPlaneAboveRange);
  EXPECT_EQ(p.local.status[2], kPlaneAboveRange);
  EXPECT_EQ(p.theta.status[3], kPlaneNoStress);
  EXPECT_EQ(p.theta.status[4], kPlaneNoStress);
  EXPECT_EQ(p.theta.above_range, 1u);
  EXPECT_EQ(p.theta.above_range_uncut, 1u);
  EXPECT_EQ(p.local.above_range, 2u);
  for (const LawPrediction* law : {&p.theta, &p.local}) {
    for (std::size_t k = 0; k < in.z.size(); ++k) {
      EXPECT_TRUE(std::isfinite(law->v[k]) && std::isfinite(law->I[k]) && std::isfinite(law->gamma_dot[k])) << k;
      if (law->status[k] != kPlaneFlowing) {
        EXPECT_EQ(law->gamma_dot[k], 0.0) << k;
      }
    }
    EXPECT_TRUE(std::isfinite(law->relative_l2_error));
  }
}

TEST(PlanarPredictor, ErrorsAreTakenOverTheUncutPlanesOnlyAndTheAnchorIsTheLowestUncut) {
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  Manufactured m = manufactured(41, 3, +1, [&](double I, double th) { return r.mu(I, th); });
  const double clean = predict_planar(m.in, r).theta.relative_l2_error;
  // Cut the first three and the last plane, and make the DEM velocity there
  // nonsense: neither the anchor nor the error may see it.
  for (std::size_t k : {0u, 1u, 2u, 40u}) {
    m.in.cut[k] = 4;
    m.in.v_dem[k] = 1e3;
  }
  const PlanarPrediction p = predict_planar(m.in, r);
  EXPECT_EQ(p.anchor, 3u);
  EXPECT_EQ(p.uncut, 37u);
  EXPECT_EQ(p.theta.v[3], m.v[3]);
  EXPECT_LT(max_abs_diff(p.theta.v, m.v), 1e-4);  // predicted across the cut planes too
  EXPECT_LT(p.theta.relative_l2_error, 2 * clean);
  EXPECT_LT(p.theta.relative_l2_error, 1e-3);  // the 1e3 of the cut planes would make it ~1e3
  // An explicit anchor.
  PlanarOptions o;
  o.anchor = 20;
  EXPECT_EQ(predict_planar(m.in, r, o).theta.v[20], m.v[20]);
  // Every plane cut and no anchor: refused.
  for (auto& c : m.in.cut) c = 1;
  EXPECT_THROW(predict_planar(m.in, r), std::invalid_argument);
}

TEST(PlanarPredictor, TrapezoidIntegrationBothWaysFromTheAnchor) {
  const std::vector<double> z = {0, 1, 3, 4}, gd = {1, 1, 3, -1};
  const std::vector<double> v = integrate_velocity(z, gd, 1, 10.0);
  EXPECT_DOUBLE_EQ(v[0], 9.0);
  EXPECT_DOUBLE_EQ(v[1], 10.0);
  EXPECT_DOUBLE_EQ(v[2], 14.0);
  EXPECT_DOUBLE_EQ(v[3], 15.0);
  EXPECT_DOUBLE_EQ(shear_rate_from_inertial(0.1, 4.0, 3), 0.2);
  EXPECT_DOUBLE_EQ(shear_rate_from_inertial(0.1, 4.0, 2), 0.2 / std::sqrt(std::numbers::pi / 4.0));
}

}  // namespace
