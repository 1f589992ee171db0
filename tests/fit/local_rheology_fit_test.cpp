// fit/local_rheology_fit.hpp: mu_loc(I) from the homogeneous runs alone, in
// the form their number of distinct shear rates can determine. Three
// simple-shear runs (one cluster of points each) get mu_s + c I^beta and give
// back the law they were drawn from, and so do six runs that are two seeds
// of those three; five rates get the paper's five-parameter form; two are
// not fitted, and the note says why. Points of other geometries never enter.
#include "fit/local_rheology_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "fit/curve_models.hpp"
#include "fit/gaussian.hpp"

namespace {

using gr::fit::FieldsInput;
using gr::fit::RheologyPoint;
using gr::fit::RunInfo;

// One run of `geometry` with 40 planes near I0 (a cluster 15% wide, as a
// simple-shear run's planes are), mu drawn from law(I) with 0.5% Gaussian
// errors.
void add_run(FieldsInput& in, const std::string& geometry, double I0, const std::function<double(double)>& law,
             gr::Rng& rng) {
  const std::size_t run = in.runs.size();
  in.runs.push_back(RunInfo{"synthetic-" + std::to_string(run), geometry, 2, 0.4});
  for (int k = 0; k < 40; ++k) {
    RheologyPoint q;
    q.run = run;
    q.I = I0 * (0.925 + 0.15 * (k + 0.5) / 40.0);
    q.I_err = 0.05 * q.I;
    const double mu = law(q.I);
    q.mu_err = 0.005 * mu;
    q.mu = mu + q.mu_err * gr::fit::testing::gaussian(rng);
    q.theta = 1e-3;
    q.theta_err = 1e-4;
    q.phi = 0.8;
    q.phi_err = 1e-3;
    in.points.push_back(q);
  }
}

TEST(LocalRheologyFit, ThreeSimpleShearRunsGetThePowerFormAndItsParametersBack) {
  // The three clusters of golden/fit's simple shear (I near 0.003, 0.04,
  // 0.3), drawn from a law close to what they measure.
  const auto law = [](double I) { return 0.26 + 0.7 * std::pow(I, 0.75); };
  gr::Rng rng(12, gr::RngStream::TestData);
  FieldsInput in;
  for (double I0 : {0.003, 0.04, 0.3}) add_run(in, "simple_shear", I0, law, rng);
  // A slow shear-with-gravity run far below the law: never part of mu_loc.
  add_run(in, "shear_gravity", 1e-4, [](double) { return 0.05; }, rng);

  const gr::fit::LocalRheologyFit r = gr::fit::fit_local_rheology(in);
  EXPECT_EQ(r.runs, 3u);
  EXPECT_EQ(r.shear_rates, 3u);
  EXPECT_EQ(r.form, "mu_loc(I) = mu_s + c I^beta");
  ASSERT_TRUE(r.fit.has_value()) << r.note;
  ASSERT_TRUE(r.law.has_value());
  const std::vector<double> truth = {0.26, 0.7, 0.75};
  for (std::size_t k = 0; k < truth.size(); ++k) {
    EXPECT_LT(std::fabs(r.fit->params[k] - truth[k]), 4.0 * r.fit->errors[k])
        << r.parameter_names[k] << " = " << r.fit->params[k] << " +- " << r.fit->errors[k];
  }
  EXPECT_NEAR(r.fit->chi2_per_dof, 1.0, 0.35);
  // As the paper's form with gamma = 0, the law is the fitted curve itself,
  // and it rises through the whole range (no maximum of the fit's making).
  EXPECT_EQ(r.law->gamma, 0.0);
  double previous = 0;
  for (double I = 1e-4; I <= 1.0; I *= 1.5) {
    const double mu = (*r.law)(I);
    EXPECT_DOUBLE_EQ(mu, r.fit->params[0] + r.fit->params[1] * std::pow(I, r.fit->params[2]));
    EXPECT_GT(mu, previous) << "I = " << I;
    previous = mu;
  }
}

TEST(LocalRheologyFit, FiveSimpleShearRunsGetThePapersFiveParameterForm) {
  const auto law = [](double I) { return gr::fit::mu_local(I, 0.35, 0.36, 0.88, 0.42, 0.25); };
  gr::Rng rng(13, gr::RngStream::TestData);
  FieldsInput in;
  for (double I0 : {0.001, 0.005, 0.03, 0.1, 0.4}) add_run(in, "simple_shear", I0, law, rng);
  const gr::fit::LocalRheologyFit r = gr::fit::fit_local_rheology(in);
  EXPECT_EQ(r.runs, 5u);
  EXPECT_EQ(r.shear_rates, 5u);
  EXPECT_EQ(r.form, gr::fit::mu_local_model().name);
  ASSERT_TRUE(r.law.has_value()) << r.note;
  EXPECT_LT(r.fit->chi2_per_dof, 1.5);
  // Five clusters fix the curve where the runs are, not each parameter.
  for (double I : {0.001, 0.005, 0.03, 0.1, 0.4}) EXPECT_NEAR((*r.law)(I), law(I), 0.003 * law(I)) << "I = " << I;
}

TEST(LocalRheologyFit, TwoSimpleShearRunsAreNotEnoughAndTheNoteSaysSo) {
  gr::Rng rng(14, gr::RngStream::TestData);
  FieldsInput in;
  for (double I0 : {0.003, 0.3}) add_run(in, "simple_shear", I0, [](double I) { return 0.26 + 0.7 * std::pow(I, 0.75); }, rng);
  const gr::fit::LocalRheologyFit r = gr::fit::fit_local_rheology(in);
  EXPECT_EQ(r.runs, 2u);
  EXPECT_FALSE(r.fit.has_value());
  EXPECT_FALSE(r.law.has_value());
  EXPECT_NE(r.note.find("needs at least 3 shear rates"), std::string::npos) << r.note;
}

TEST(LocalRheologyFit, SecondSeedsOfTheSameRowsAddPointsNotShearRates) {
  const auto law = [](double I) { return 0.26 + 0.7 * std::pow(I, 0.75); };
  gr::Rng rng(15, gr::RngStream::TestData);
  FieldsInput in;
  // Two seeds per wall speed: their median I differ by a few percent.
  for (double I0 : {0.003, 0.04, 0.3})
    for (double seed_shift : {1.0, 1.03}) add_run(in, "simple_shear", I0 * seed_shift, law, rng);
  const gr::fit::LocalRheologyFit r = gr::fit::fit_local_rheology(in);
  EXPECT_EQ(r.runs, 6u);
  EXPECT_EQ(r.shear_rates, 3u);
  EXPECT_EQ(r.form, "mu_loc(I) = mu_s + c I^beta");
  ASSERT_TRUE(r.law.has_value()) << r.note;
  EXPECT_LT(std::fabs(r.fit->params[2] - 0.75), 4.0 * r.fit->errors[2]);
}

}  // namespace
