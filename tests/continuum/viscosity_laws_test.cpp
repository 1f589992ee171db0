// The constitutive laws of the chute solver: the regularised mu_loc(I) keeps
// the stress non-decreasing over the whole range of shear rates (so the energy
// stays convex), and a slope just below its largest friction still flows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "continuum/chute_flow.hpp"
#include "continuum/viscosity_laws.hpp"

namespace {

TEST(ViscosityLaws, RegularisedLocalStressNeverFallsWithShearRate) {
  // Over 16 decades of shear rate, through the regularised yield and past
  // the maximum of mu_loc (I ~ 5, held there): tau = eta gamma_dot never falls,
  // so the energy stays convex.
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  const gr::continuum::ViscosityLaw law = gr::continuum::local_law(r);
  for (double P : {0.05, 1.0, 14.0}) {
    double previous = 0;
    for (double lg = -12; lg <= 4; lg += 0.01) {
      const double gd = std::pow(10.0, lg), tau = law(0, P, gd) * gd;
      ASSERT_TRUE(std::isfinite(tau));
      ASSERT_GE(tau, previous * (1 - 1e-12)) << "P " << P << " gamma_dot " << gd;  // eta gamma_dot: round-off
      previous = tau;
    }
    EXPECT_NEAR(previous / P, gr::continuum::largest_local_friction(r), 1e-12);
  }
}

TEST(ViscosityLaws, SteadyFlowJustBelowTheLargestFriction) {
  // tan(theta) = 0.88, just under the 3D fit's largest mu_loc (0.89): Newton
  // still converges, to a fast flow.
  gr::continuum::ChuteProblem p;
  p.grid = gr::continuum::ChuteGrid(21, 25, 20.0, 20.0);
  p.tan_theta = 0.88;
  gr::continuum::SolverOptions o;
  o.record_energy = false;
  const auto s = gr::continuum::solve_chute(p, gr::continuum::local_law(gr::fit::builtin_rheology("3d-mup0.4")), o);
  EXPECT_TRUE(s.converged) << s.history.size();
  double vmax = 0;
  for (double v : s.v) vmax = std::max(vmax, v);
  EXPECT_GT(vmax, 10.0);
}

}  // namespace
