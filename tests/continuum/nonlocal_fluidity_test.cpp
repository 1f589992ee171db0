// The nonlocal fluidity model on the chute section: its local functions, the
// local limit (xi -> 0 recovers the local law mu = mu_s + b I solved by the
// existing local solver), creep below mu_s beside a flowing zone where the
// local law has only its regularisation's creep, and rest on a slope below
// mu_s with nothing flowing to spread fluidity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "continuum/chute_flow.hpp"
#include "continuum/nonlocal_fluidity.hpp"
#include "continuum/relative_l2.hpp"
#include "continuum/viscosity_laws.hpp"

namespace {

using namespace gr::continuum;

// The local law that NGF reduces to: mu = mu_s + b I (mu_loc's form with
// c = b, beta = 1, gamma = 0), regularised as every local solve is.
gr::fit::Rheology linear_local_rheology(const NonlocalParameters& p) {
  gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  r.name = "linear mu_s + b I";
  r.mu_loc = gr::fit::LocalRheology{p.mu_s, p.b, 1.0, 0.0, 0.0};
  return r;
}

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  return x[x.size() / 2];
}

TEST(NonlocalFluidity, LocalFluidityAndCooperativityLength) {
  const NonlocalParameters p;
  // g_loc mu = sqrt(P) (mu - mu_s) / b = gamma_dot of mu = mu_s + b I.
  const double P = 4.0, mu = 0.5;
  EXPECT_NEAR(local_fluidity(mu, P, p) * mu, 2.0 * (mu - p.mu_s) / p.b, 1e-15);
  EXPECT_EQ(local_fluidity(p.mu_s, P, p), 0.0);
  EXPECT_EQ(local_fluidity(0.2, P, p), 0.0);
  EXPECT_EQ(local_fluidity(0.5, 0.0, p), 0.0);
  EXPECT_NEAR(cooperativity_length(p.mu_s + 0.04, p), p.A / 0.2, 1e-12);
  EXPECT_NEAR(cooperativity_length(p.mu_s - 0.04, p), p.A / 0.2, 1e-12);
  // Capped at A / sqrt(delta_mu) where mu = mu_s.
  EXPECT_NEAR(cooperativity_length(p.mu_s, p), p.A / std::sqrt(p.delta_mu), 1e-9);
  EXPECT_NEAR(inverse_xi_squared(0.5, p), (0.5 - p.mu_s) / (p.A * p.A), 1e-12);
}

// As A (so xi) shrinks, the flow approaches the local law's: the distance
// falls in proportion to A (measured 0.163, 0.093, 0.039 at A = 0.48, 0.24,
// 0.1 on 41 x 50, tan 0.5, W = H = 20, the paper's chute).
TEST(NonlocalFluidity, SmallCooperativityLengthTendsToTheLocalLaw) {
  ChuteProblem pr;
  pr.grid = ChuteGrid(41, 50, 20, 20);
  NonlocalParameters p;
  const ChuteSolution local = solve_chute(pr, local_law(linear_local_rheology(p)), SolverOptions{});
  ASSERT_TRUE(local.converged);
  double previous = 1e9;
  for (double A : {0.48, 0.24, 0.1}) {
    p.A = A;
    NonlocalOptions o;
    // Near the local limit the splitting contracts slowly and needs a small relaxation.
    o.relaxation = 0.1;
    o.anderson_depth = 0;
    const ChuteSolution s = solve_nonlocal_chute(pr, p, o);
    ASSERT_TRUE(s.converged) << "A = " << A;
    const double d = relative_l2_error(s.v, local.v);
    std::printf("A = %.2f: relative L2 distance to the local law %.4f (%zu iterations)\n", A, d, s.history.size());
    EXPECT_LT(d, previous) << "A = " << A;
    EXPECT_LT(d, 0.45 * A) << "A = " << A;
    previous = d;
  }
}

// A = 0 is the local limit itself (the fluidity is g_loc, docs/continuum.md):
// the splitting approaches the local law's flow and its fluidity residual
// falls. Measured on 41 x 50, relaxation 0.1: after 2000 iterations 0.2% from
// the local solution, residual 0.003, still falling slowly (the splitting is
// then a Picard iteration of the local law, which contracts slowly; it does
// not reach the 1e-6 stop within 5000). Fails if the residual counts g_loc
// twice: it then stays near 1 however g settles.
TEST(NonlocalFluidity, ZeroCooperativityApproachesTheLocalLaw) {
  ChuteProblem pr;
  pr.grid = ChuteGrid(41, 50, 20, 20);
  NonlocalParameters p;
  const ChuteSolution local = solve_chute(pr, local_law(linear_local_rheology(p)), SolverOptions{});
  ASSERT_TRUE(local.converged);
  p.A = 0;
  NonlocalOptions o;
  o.relaxation = 0.1;
  o.anderson_depth = 0;
  o.max_iterations = 2000;
  const ChuteSolution s = solve_nonlocal_chute(pr, p, o);
  ASSERT_FALSE(s.fluidity_residual.empty());
  const double d = relative_l2_error(s.v, local.v);
  std::printf("A = 0: %zu iterations, fluidity residual %.3g, distance to the local law %.3g\n", s.history.size(),
              s.fluidity_residual.back(), d);
  EXPECT_LT(s.fluidity_residual.back(), 0.01);
  EXPECT_LT(d, 0.01);
}

// tan 0.40, just above mu_s = 0.3819, in a chute twice as wide as deep: the
// flow is confined to the upper centre, and much of the section is below
// mu_s. There NGF creeps (fluidity spreads from the flowing zone over xi)
// while the local law has only the regularisation's tiny shear rate
// (I < 1e-5).
TEST(NonlocalFluidity, CreepsBelowTheYieldFrictionWhereTheLocalLawDoesNot) {
  ChuteProblem pr;
  pr.grid = ChuteGrid(41, 50, 40, 20);
  pr.tan_theta = 0.40;
  const NonlocalParameters p;
  const ChuteSolution ngf = solve_nonlocal_chute(pr, p, NonlocalOptions{});
  ASSERT_TRUE(ngf.converged);
  const ChuteSolution local = solve_chute(pr, local_law(linear_local_rheology(p)), SolverOptions{});
  ASSERT_TRUE(local.converged);
  std::vector<double> creep_ngf, creep_local;
  for (std::size_t c = 0; c < ngf.gamma_dot.size(); ++c) {
    const double mu_ngf = ngf.gamma_dot[c] / ngf.fluidity[c];
    const double mu_local = local.eta[c] * local.gamma_dot[c] / local.pressure[c];
    if (mu_ngf < p.mu_s - 0.02) creep_ngf.push_back(ngf.gamma_dot[c]);
    if (mu_local < p.mu_s - 0.02) creep_local.push_back(local.gamma_dot[c]);
  }
  ASSERT_GT(creep_ngf.size(), ngf.gamma_dot.size() / 4);
  ASSERT_GT(creep_local.size(), ngf.gamma_dot.size() / 4);
  const double m_ngf = median(creep_ngf), m_local = median(creep_local);
  std::printf("below mu_s - 0.02: NGF %zu cells, median shear rate %.3e; local %zu cells, median %.3e\n",
              creep_ngf.size(), m_ngf, creep_local.size(), m_local);
  EXPECT_GT(m_ngf, 10 * m_local);
  EXPECT_LT(*std::max_element(creep_local.begin(), creep_local.end()), 1e-4);
  EXPECT_GT(*std::max_element(creep_ngf.begin(), creep_ngf.end()), 1e-3);
}

// tan 0.38, below mu_s = 0.3819, on the paper's section (W = H = 20 d): near
// the tops of the side planes the stress ratio still exceeds mu_s, and the
// fluidity spreading from there keeps a creeping flow (measured v_max 3.5e-4
// d/t0, Q 1.3e-2 d^3/t0) several times the local law's regularised creep
// (5.2e-5 d/t0).
TEST(NonlocalFluidity, CreepsOnASlopeJustBelowTheYieldFriction) {
  ChuteProblem pr;
  pr.grid = ChuteGrid(41, 50, 20, 20);
  pr.tan_theta = 0.38;
  const NonlocalParameters p;
  const ChuteSolution ngf = solve_nonlocal_chute(pr, p, NonlocalOptions{});
  ASSERT_TRUE(ngf.converged);
  const ChuteSolution local = solve_chute(pr, local_law(linear_local_rheology(p)), SolverOptions{});
  ASSERT_TRUE(local.converged);
  const double v_ngf = *std::max_element(ngf.v.begin(), ngf.v.end());
  const double v_local = *std::max_element(local.v.begin(), local.v.end());
  std::printf("tan 0.38: v_max NGF %.3e, local %.3e\n", v_ngf, v_local);
  EXPECT_GT(v_ngf, 1e-4);
  EXPECT_GT(v_ngf, 3 * v_local);
}

// Below mu_s everywhere and nothing flowing, no cell feeds the fluidity: the
// layer comes to rest (g = 0, v = 0), with the zero-flux walls of this model.
TEST(NonlocalFluidity, RestsBelowTheYieldFrictionWithNoFlowingZone) {
  ChuteProblem pr;
  pr.grid = ChuteGrid(21, 25, 40, 20);
  pr.tan_theta = 0.37;
  const ChuteSolution s = solve_nonlocal_chute(pr, NonlocalParameters{}, NonlocalOptions{});
  ASSERT_TRUE(s.converged);
  EXPECT_EQ(*std::max_element(s.v.begin(), s.v.end()), 0.0);
  EXPECT_EQ(*std::max_element(s.fluidity.begin(), s.fluidity.end()), 0.0);
}

// The coupled (v, g) system under grid refinement (it has no closed-form
// solution): the flux converges at about second order (measured 2.10 from
// 20 x 24, 40 x 48, 80 x 96 cells at tan 0.5).
TEST(NonlocalFluidity, CoupledFluxConvergesAtAboutSecondOrder) {
  std::vector<double> Q;
  for (std::size_t n : {20, 40, 80}) {
    ChuteProblem pr;
    pr.grid = ChuteGrid(n + 1, n * 6 / 5 + 1, 20, 20);  // cells n x 1.2 n: each grid halves both spacings
    NonlocalOptions o;
    o.tolerance = 1e-10;
    const ChuteSolution s = solve_nonlocal_chute(pr, NonlocalParameters{}, o);
    ASSERT_TRUE(s.converged) << n;
    double q = 0;
    const ChuteGrid& g = pr.grid;
    for (std::size_t j = 0; j < g.ny; ++j)
      for (std::size_t k = 0; k < g.nz; ++k)
        q += ((j == 0 || j + 1 == g.ny) ? 0.5 : 1.0) * ((k == 0 || k + 1 == g.nz) ? 0.5 : 1.0) * s.v[g.node(j, k)];
    Q.push_back(q * g.hy() * g.hz());
  }
  const double order = std::log2((Q[1] - Q[0]) / (Q[2] - Q[1]));
  std::printf("flux %.6f %.6f %.6f: observed order %.2f\n", Q[0], Q[1], Q[2], order);
  EXPECT_GT(order, 1.8);
  EXPECT_LT(order, 2.5);
}

// A warm start from the converged fluidity is already the solution.
TEST(NonlocalFluidity, WarmStartFromTheSolutionStopsAtOnce) {
  ChuteProblem pr;
  pr.grid = ChuteGrid(21, 25, 20, 20);
  const ChuteSolution cold = solve_nonlocal_chute(pr, NonlocalParameters{}, NonlocalOptions{});
  ASSERT_TRUE(cold.converged);
  NonlocalOptions warm;
  warm.initial_g = cold.fluidity;
  const ChuteSolution again = solve_nonlocal_chute(pr, NonlocalParameters{}, warm);
  ASSERT_TRUE(again.converged);
  EXPECT_LE(again.history.size(), 2u);
  EXPECT_LT(relative_l2_error(again.v, cold.v), 1e-7);
}

// A sweep from a slope at rest (g = 0) to one that flows: the zero start
// has no shape to warm from, so the planar start is used, and the flow is
// the cold solve's.
TEST(NonlocalFluidity, StartAtRestFallsBackToThePlanarStart) {
  ChuteProblem pr;
  pr.grid = ChuteGrid(21, 25, 20, 20);
  pr.tan_theta = 0.45;
  const ChuteSolution cold = solve_nonlocal_chute(pr, NonlocalParameters{}, NonlocalOptions{});
  ASSERT_TRUE(cold.converged);
  NonlocalOptions rest;
  rest.initial_g.assign(pr.grid.cells(), 0.0);
  const ChuteSolution s = solve_nonlocal_chute(pr, NonlocalParameters{}, rest);
  ASSERT_TRUE(s.converged);
  EXPECT_EQ(s.history.size(), cold.history.size());
  EXPECT_LT(relative_l2_error(s.v, cold.v), 1e-12);
}

}  // namespace
