// The nonlinear chute solver (Picard on CHOLMOD) against exact flows:
// a power-law fluid and the mu(I) rheology (Bagnold profile) in the wide-chute
// limit, where the centre plane of a chute much wider than deep carries the
// one-dimensional solution; no flow below mu_s; Newtonian in one step.
#include <gtest/gtest.h>

#include <cmath>

#include "continuum/analytic_flows.hpp"
#include "continuum/chute_flow.hpp"

namespace {

using namespace gr::continuum;

// A chute 20 times wider than deep: at its centre plane the side walls are
// 10 H away, and their influence decays like exp(-pi y/H)-ish.
ChuteProblem wide_chute(double tan_theta) {
  ChuteProblem p;
  p.grid = ChuteGrid(201, 41, 200.0, 10.0);
  p.tan_theta = tan_theta;
  return p;
}

double centre_velocity(const ChuteProblem& p, const ChuteSolution& s, std::size_t k) {
  return s.v[p.grid.node(p.grid.ny / 2, k)];
}

TEST(ChuteFlow, NewtonianConvergesInOneStepToTheLinearSolution) {
  ChuteProblem p;
  p.grid = ChuteGrid(41, 50, 20.0, 20.0);
  PicardOptions o;
  o.relaxation = 1.0;
  const ChuteSolution s = solve_chute_picard(p, newtonian_law(3.0), o);
  ASSERT_TRUE(s.converged);
  EXPECT_LE(s.history.size(), 2u);
  const double cos_t = 1.0 / std::sqrt(1.0 + p.tan_theta * p.tan_theta);
  const double f = p.phi * p.G * p.tan_theta * cos_t;
  const std::size_t j = 20, k = 30;
  const double exact = newtonian_chute(p.grid.y(j), p.grid.z(k), p.grid.W, p.grid.H, f / 3.0);
  EXPECT_NEAR(s.v[p.grid.node(j, k)], exact, 2e-3 * exact);
}

TEST(ChuteFlow, PowerLawFluidMatchesTheWideChuteProfile) {
  const ChuteProblem p = wide_chute(0.5);
  const double K = 0.8, n = 0.5;
  PicardOptions o;
  o.tolerance = 1e-9;
  const ChuteSolution s = solve_chute_picard(p, power_law(K, n), o);
  ASSERT_TRUE(s.converged) << s.history.size() << " iterations";
  const double cos_t = 1.0 / std::sqrt(1.0 + p.tan_theta * p.tan_theta);
  const double f = p.phi * p.G * p.tan_theta * cos_t;
  const double H = p.grid.H, m = (n + 1.0) / n;
  for (std::size_t k = 5; k < p.grid.nz; k += 5) {
    const double z = p.grid.z(k);
    const double exact = std::pow(f / K, 1.0 / n) / m * (std::pow(H, m) - std::pow(H - z, m));
    // 40 cells over the depth, second order: ~1% at the surface where the
    // shear rate vanishes and the power law is singular.
    EXPECT_NEAR(centre_velocity(p, s, k), exact, 0.015 * exact) << "z = " << z;
  }
}

TEST(ChuteFlow, LocalRheologyGivesTheBagnoldProfile) {
  const ChuteProblem p = wide_chute(0.5);
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  PicardOptions o;
  o.tolerance = 1e-9;
  o.max_iterations = 2000;
  const ChuteSolution s = solve_chute_picard(p, local_law(r, 3), o);
  ASSERT_TRUE(s.converged) << s.history.size() << " iterations";
  // mu_loc(I*) = tan(theta) everywhere; gamma_dot = I* sqrt(P).
  double lo = 1e-6, hi = 10;
  for (int it = 0; it < 200; ++it) {
    const double mid = std::sqrt(lo * hi);
    ((*r.mu_loc)(mid) < 0.5 ? lo : hi) = mid;
  }
  const double I_star = std::sqrt(lo * hi);
  const double cos_t = 1.0 / std::sqrt(1.0 + p.tan_theta * p.tan_theta);
  const double H = p.grid.H, A = p.phi * p.G * cos_t;
  for (std::size_t k = 5; k < p.grid.nz; k += 5) {
    const double z = p.grid.z(k);
    const double exact = I_star * std::sqrt(A) * 2.0 / 3.0 * (std::pow(H, 1.5) - std::pow(H - z, 1.5));
    EXPECT_NEAR(centre_velocity(p, s, k), exact, 0.02 * exact) << "z = " << z;
  }
}

TEST(ChuteFlow, NoFlowBelowTheYieldSlope) {
  // tan(theta) = 0.3 < mu_s = 0.35: the regularised law creeps (I < 1e-5).
  ChuteProblem p;
  p.grid = ChuteGrid(21, 21, 20.0, 20.0);
  p.tan_theta = 0.3;
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  PicardOptions o;
  o.max_iterations = 3000;
  const ChuteSolution s = solve_chute_picard(p, local_law(r, 3), o);
  double vmax = 0;
  for (double v : s.v) {
    ASSERT_TRUE(std::isfinite(v));
    vmax = std::max(vmax, std::fabs(v));
  }
  // Creep: gamma_dot <= 1e-5 sqrt(P) ~ 3e-5 over 20 d gives at most ~1e-3.
  EXPECT_LT(vmax, 1e-3);
}

}  // namespace
