// fit/curve_models.hpp: the analytic gradients of the three fitted forms equal
// central finite differences, and the values are the formulas of docs/rheology.md.
#include "fit/curve_models.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

using gr::fit::CurveModel;

const std::vector<double> kI = {1e-4, 1e-3, 1e-2, 0.05, 0.2, 0.5, 1.0};

// Compares model.gradient with central differences at every x and every
// parameter. Step h = 1e-5 max(|p_k|, 0.1): truncation error ~ h^2 f'''/6 is
// ~1e-10 relative, rounding ~ eps |f| / h ~ 1e-11 relative, both far below the
// 1e-6 bound. The bound is relative to max(|df/dp_k|, |f|) so that a
// derivative that vanishes (ln I = 0 at I = 1) is compared at the scale of f.
void expect_gradient_matches_finite_differences(const CurveModel& m, const std::vector<double>& p,
                                                const std::vector<double>& xs) {
  const std::size_t n = m.n_params();
  ASSERT_EQ(p.size(), n);
  std::vector<double> g(n);
  for (double x : xs) {
    m.gradient(x, p, g.data());
    const double f = m.value(x, p);
    for (std::size_t k = 0; k < n; ++k) {
      const double h = 1e-5 * std::max(std::fabs(p[k]), 0.1);
      std::vector<double> up = p, down = p;
      up[k] += h;
      down[k] -= h;
      const double fd = (m.value(x, up) - m.value(x, down)) / (2.0 * h);
      EXPECT_NEAR(g[k], fd, 1e-6 * std::max(std::fabs(fd), std::fabs(f)))
          << m.name << ": d/d" << m.parameter_names[k] << " at x = " << x;
    }
  }
}

TEST(CurveModels, MasterCurveGradientEqualsFiniteDifferences) {
  const CurveModel m = gr::fit::master_curve_model();
  ASSERT_EQ(m.parameter_names, (std::vector<std::string>{"a", "alpha", "b", "beta"}));
  // The paper's four published fits (docs/rheology.md) and one with alpha > beta.
  for (const auto& p : std::vector<std::vector<double>>{{0.20, 0.24, 0.32, 0.72},
                                                        {0.14, 0.24, 0.30, 0.68},
                                                        {0.21, 0.17, 0.55, 0.75},
                                                        {0.17, 0.18, 0.47, 0.75},
                                                        {0.5, 1.2, 0.1, 0.1}})
    expect_gradient_matches_finite_differences(m, p, kI);
}

TEST(CurveModels, MuLocalGradientEqualsFiniteDifferences) {
  const CurveModel m = gr::fit::mu_local_model();
  ASSERT_EQ(m.parameter_names, (std::vector<std::string>{"mu_s", "c", "beta", "gamma", "delta"}));
  // The paper's simple-shear law, and one with every term of a different size.
  for (const auto& p : std::vector<std::vector<double>>{{0.35, 0.36, 0.88, 0.42, 0.25}, {0.3, 0.8, 0.6, 0.2, 0.7}})
    expect_gradient_matches_finite_differences(m, p, kI);
}

TEST(CurveModels, MuLocalPowerGradientEqualsFiniteDifferences) {
  const CurveModel m = gr::fit::mu_local_power_model();
  ASSERT_EQ(m.parameter_names, (std::vector<std::string>{"mu_s", "c", "beta"}));
  for (const auto& p : std::vector<std::vector<double>>{{0.26, 0.7, 0.75}, {0.3, 0.2, 1.4}})
    expect_gradient_matches_finite_differences(m, p, kI);
  // The gamma = 0 case of the paper's form, bit for bit.
  for (double I : kI) EXPECT_EQ(m.value(I, {0.26, 0.7, 0.75}), gr::fit::mu_local(I, 0.26, 0.7, 0.75, 0.0, 1.0));
}

TEST(CurveModels, LinearPhiGradientEqualsFiniteDifferences) {
  const CurveModel m = gr::fit::linear_phi_model();
  ASSERT_EQ(m.parameter_names, (std::vector<std::string>{"phi0", "a"}));
  expect_gradient_matches_finite_differences(m, {0.69, 0.27}, kI);
  expect_gradient_matches_finite_differences(m, {0.87, 0.22}, {0.1, 0.3, 0.6});
}

TEST(CurveModels, ValuesAreThePapersFormulas) {
  // Written out independently; 1e-14 relative is a few ulps of pow and exp/log.
  const double I = 0.037;
  EXPECT_NEAR(gr::fit::master_curve_model().value(I, {0.20, 0.24, 0.32, 0.72}),
              0.20 * std::exp(0.24 * std::log(I)) + 0.32 * std::exp(0.72 * std::log(I)), 1e-14);
  EXPECT_NEAR(gr::fit::mu_local_model().value(I, {0.35, 0.36, 0.88, 0.42, 0.25}),
              0.35 + 0.36 * std::exp((0.88 - 0.42 * std::exp(0.25 * std::log(I))) * std::log(I)), 1e-14);
  EXPECT_NEAR(gr::fit::linear_phi_model().value(0.4, {0.69, 0.27}), 0.69 - 0.27 * 0.4, 1e-15);
  EXPECT_EQ(gr::fit::master_curve(I, 0.2, 0.24, 0.32, 0.72), gr::fit::master_curve_model().value(I, {0.2, 0.24, 0.32, 0.72}));
}

}  // namespace
