// The nonlinear chute solvers (Picard and Newton, both on CHOLMOD) against
// exact flows: a power-law fluid and the mu(I) rheology (Bagnold profile) in
// the wide-chute limit, where the centre plane of a chute much wider than deep
// carries the one-dimensional solution; no flow below mu_s; Newtonian in one
// step. Then the two solvers against each other, and the regularisation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "continuum/analytic_flows.hpp"
#include "continuum/chute_flow.hpp"
#include "continuum/relative_l2.hpp"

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

// The Bagnold inertial number: mu_loc(I*) = tan(theta).
double bagnold_inertial_number(const gr::fit::Rheology& r, double tan_theta) {
  double lo = 1e-6, hi = 10;
  for (int it = 0; it < 200; ++it) {
    const double mid = std::sqrt(lo * hi);
    ((*r.mu_loc)(mid) < tan_theta ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

class BothMethods : public ::testing::TestWithParam<Method> {
 protected:
  SolverOptions options(double tolerance = 1e-9) const {
    SolverOptions o;
    o.method = GetParam();
    o.tolerance = tolerance;
    o.record_energy = false;
    return o;
  }
};

TEST_P(BothMethods, NewtonianConvergesInOneStepToTheLinearSolution) {
  ChuteProblem p;
  p.grid = ChuteGrid(41, 50, 20.0, 20.0);
  SolverOptions o = options(1e-8);
  o.relaxation = 1.0;
  const ChuteSolution s = solve_chute(p, newtonian_law(3.0), o);
  ASSERT_TRUE(s.converged);
  EXPECT_LE(s.history.size(), 2u);
  const double f = body_force(p);
  const std::size_t j = 20, k = 30;
  const double exact = newtonian_chute(p.grid.y(j), p.grid.z(k), p.grid.W, p.grid.H, f / 3.0);
  EXPECT_NEAR(s.v[p.grid.node(j, k)], exact, 2e-3 * exact);
}

TEST_P(BothMethods, PowerLawFluidMatchesTheWideChuteProfile) {
  const ChuteProblem p = wide_chute(0.5);
  const double K = 0.8, n = 0.5;
  const ChuteSolution s = solve_chute(p, power_law(K, n), options());
  ASSERT_TRUE(s.converged) << s.history.size() << " iterations";
  const double f = body_force(p);
  const double H = p.grid.H, m = (n + 1.0) / n;
  for (std::size_t k = 5; k < p.grid.nz; k += 5) {
    const double z = p.grid.z(k);
    const double exact = std::pow(f / K, 1.0 / n) / m * (std::pow(H, m) - std::pow(H - z, m));
    // 40 cells over the depth, second order: ~1% at the surface where the
    // shear rate vanishes and the power law is singular.
    EXPECT_NEAR(centre_velocity(p, s, k), exact, 0.015 * exact) << "z = " << z;
  }
}

TEST_P(BothMethods, LocalRheologyGivesTheBagnoldProfile) {
  const ChuteProblem p = wide_chute(0.5);
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  const ChuteSolution s = solve_chute(p, local_law(r), options());
  ASSERT_TRUE(s.converged) << s.history.size() << " iterations";
  const double I_star = bagnold_inertial_number(r, p.tan_theta);
  const double cos_t = 1.0 / std::sqrt(1.0 + p.tan_theta * p.tan_theta);
  const double H = p.grid.H, A = p.phi * p.G * cos_t;
  for (std::size_t k = 5; k < p.grid.nz; k += 5) {
    const double z = p.grid.z(k);
    const double exact = I_star * std::sqrt(A) * 2.0 / 3.0 * (std::pow(H, 1.5) - std::pow(H - z, 1.5));
    EXPECT_NEAR(centre_velocity(p, s, k), exact, 0.02 * exact) << "z = " << z;
  }
}

TEST_P(BothMethods, NoFlowBelowTheYieldSlope) {
  // tan(theta) = 0.3 < mu_s = 0.35: the regularised law creeps (I < 1e-5).
  ChuteProblem p;
  p.grid = ChuteGrid(21, 21, 20.0, 20.0);
  p.tan_theta = 0.3;
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  const ChuteSolution s = solve_chute(p, local_law(r), options(1e-8));
  EXPECT_TRUE(s.converged) << s.history.size() << " iterations";
  double vmax = 0;
  for (double v : s.v) {
    ASSERT_TRUE(std::isfinite(v));
    vmax = std::max(vmax, std::fabs(v));
  }
  // Creep: gamma_dot <= 1e-5 sqrt(P) ~ 3e-5 over 20 d gives at most ~1e-3.
  EXPECT_LT(vmax, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(ChuteFlow, BothMethods, ::testing::Values(Method::Picard, Method::Newton),
                         [](const auto& info) { return std::string(method_name(info.param)); });

// The paper's case: local mu(I) at tan(theta) = 0.5 on the 41 x 50 grid,
// where parts of the section creep.
ChuteProblem paper_chute() {
  ChuteProblem p;
  p.grid = ChuteGrid(41, 50, 20.0, 20.0);
  p.tan_theta = 0.5;
  return p;
}

TEST(ChuteFlow, PicardAndNewtonAgreeOnThePaperGrid) {
  const ChuteProblem p = paper_chute();
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  SolverOptions o;
  o.record_energy = false;
  o.tolerance = 1e-11;
  o.method = Method::Newton;
  o.record_energy = true;
  o.energy_every = 1;
  const ChuteSolution newton = solve_chute(p, local_law(r), o);
  // The line search only accepts steps on the descending side: the energy
  // never rises, even across the steep regularised yield.
  for (std::size_t i = 1; i < newton.history.size(); ++i)
    EXPECT_LE(newton.history[i].energy, newton.history[i - 1].energy + 1e-13 * std::fabs(newton.history[i - 1].energy))
        << "iteration " << i + 1;  // round-off allowance once converged
  o.record_energy = false;
  o.method = Method::Picard;
  o.tolerance = 1e-9;
  o.max_iterations = 20000;
  const ChuteSolution picard = solve_chute(p, local_law(r), o);
  ASSERT_TRUE(newton.converged);
  ASSERT_TRUE(picard.converged);
  // Picard's error after its stop is ~ change / (1 - contraction); with its
  // slow contraction here that is ~1e-7..1e-6.
  std::printf("[picard vs newton] relative L2 %.2e; iterations %zu (newton) %zu (picard)\n",
              relative_l2_error(picard.v, newton.v), newton.history.size(), picard.history.size());
  EXPECT_LT(relative_l2_error(picard.v, newton.v), 1e-5);
  EXPECT_LT(newton.history.size(), picard.history.size() / 10);
}

TEST(ChuteFlow, NewtonConvergesSuperlinearlyUnderTheThetaLaw) {
  const ChuteProblem p = paper_chute();
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  // A Theta falling with depth, as in the DEM (hot near the surface).
  std::vector<double> theta(p.grid.cells());
  for (std::size_t j = 0; j < p.grid.cells_y(); ++j)
    for (std::size_t k = 0; k < p.grid.cells_z(); ++k)
      theta[p.grid.cell(j, k)] = 1e-3 * std::exp(3.0 * p.grid.z(k) / p.grid.H);
  SolverOptions o;
  o.tolerance = 1e-12;
  o.energy_every = 1;
  const ChuteSolution s = solve_chute(p, theta_law(r, theta), o);
  ASSERT_TRUE(s.converged);
  EXPECT_LT(s.history.size(), 30u);
  // The energy never rises (line search on a convex function).
  for (std::size_t i = 1; i < s.history.size(); ++i)
    EXPECT_LE(s.history[i].energy, s.history[i - 1].energy + 1e-12 * std::fabs(s.history[i - 1].energy));
  // Superlinear tail: each full step cuts the change by a growing factor
  // (measured: 1.6e-5, 1.1e-7, 2.7e-11, 7.7e-17 on this case; printed).
  const std::size_t n = s.history.size();
  for (const auto& h : s.history) std::printf("[newton, theta law] iteration %zu change %.2e\n", h.iteration, h.change);
  ASSERT_GE(n, 4u);
  const double r1 = s.history[n - 2].change / s.history[n - 3].change;
  const double r2 = s.history[n - 1].change / s.history[n - 2].change;
  EXPECT_LT(r1, 1e-2);
  EXPECT_LT(r2, r1);
}

TEST(ChuteFlow, LocalFlowDoesNotDependOnTheRegularisation) {
  // Moving the regularisation window a decade either way, or the creep term
  // by 10x, changes the velocity field by well under 1e-3 (relative L2):
  // the regularised zone carries only creep.
  const ChuteProblem p = paper_chute();
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  SolverOptions o;
  o.record_energy = false;
  o.tolerance = 1e-10;
  const ChuteSolution base = solve_chute(p, local_law(r, Regularisation{1e-5, 1e-8, 1e-4}), o);
  ASSERT_TRUE(base.converged);
  for (const Regularisation reg : {Regularisation{1e-6, 1e-9, 1e-4}, Regularisation{1e-4, 1e-7, 1e-4},
                                   Regularisation{1e-5, 1e-8, 1e-5}, Regularisation{1e-5, 1e-8, 1e-3}}) {
    const ChuteSolution s = solve_chute(p, local_law(r, reg), o);
    ASSERT_TRUE(s.converged);
    std::printf("[regularisation] I_high %g I_low %g creep %g: relative L2 change %.2e\n", reg.I_high, reg.I_low,
                reg.creep, relative_l2_error(s.v, base.v));
    EXPECT_LT(relative_l2_error(s.v, base.v), 1e-3)
        << "I_high " << reg.I_high << " I_low " << reg.I_low << " creep " << reg.creep;
  }
}

}  // namespace

namespace {

TEST(GridSequencing, InterpolationIsExactForABilinearField) {
  const ChuteGrid coarse(11, 9, 20.0, 20.0), fine(41, 50, 20.0, 20.0);
  std::vector<double> v(coarse.nodes());
  for (std::size_t j = 0; j < coarse.ny; ++j)
    for (std::size_t k = 0; k < coarse.nz; ++k) v[coarse.node(j, k)] = 1 + 2 * coarse.y(j) - 0.5 * coarse.z(k);
  const std::vector<double> w = interpolate_nodes(coarse, v, fine);
  for (std::size_t j = 0; j < fine.ny; ++j)
    for (std::size_t k = 0; k < fine.nz; ++k)
      EXPECT_NEAR(w[fine.node(j, k)], 1 + 2 * fine.y(j) - 0.5 * fine.z(k), 1e-12);
}

TEST(GridSequencing, SameFlowInFewerFineIterations) {
  // 81 x 100 nodes: the start comes from the 41 x 50 solution, itself started
  // from the 21 x 25 one.
  ChuteProblem p;
  p.grid = ChuteGrid(81, 100, 20.0, 20.0);
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  SolverOptions o;
  o.record_energy = false;
  o.tolerance = 1e-10;
  const ChuteSolution plain = solve_chute(p, local_law(r), o);
  const ChuteSolution seq = solve_chute_sequenced(p, [&](const ChuteGrid&) { return local_law(r); }, o);
  ASSERT_TRUE(plain.converged);
  ASSERT_TRUE(seq.converged);
  ASSERT_EQ(seq.coarse_levels.size(), 2u);
  EXPECT_EQ(seq.coarse_levels[0].ny, 21u);
  EXPECT_EQ(seq.coarse_levels[1].ny, 41u);
  EXPECT_LT(seq.history.size(), plain.history.size() / 2);  // measured: 16 against 39 at tolerance 1e-8
  EXPECT_LT(relative_l2_error(seq.v, plain.v), 1e-7);
}

TEST(GridSequencing, PaperGridLocalSolveTakesFewIterationsAndEvaluations) {
  // The paper's 41 x 50 grid under mu_loc(I) as fv-chute solves it (from
  // 21 x 25). The line search stops at the first point that still descends
  // and has cut the slope by a tenth: closer minimisation along the step
  // threw the regularisation window's nearly plastic cells out of place
  // (measured: 21 iterations and 103 line-search evaluations then, 15 and 33
  // now; printed).
  const ChuteProblem p = paper_chute();
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  SolverOptions o;
  o.record_energy = false;
  const ChuteSolution s = solve_chute_sequenced(p, [&](const ChuteGrid&) { return local_law(r); }, o);
  ASSERT_TRUE(s.converged);
  std::size_t evaluations = 0;
  for (const auto& h : s.history) evaluations += h.line_search_evaluations;
  std::printf("[paper grid, local] %zu iterations (+%zu on 21 x 25), %zu line-search evaluations\n",
              s.history.size(), s.coarse_levels.at(0).iterations, evaluations);
  EXPECT_LE(s.history.size(), 18u);
  EXPECT_LE(evaluations, 50u);
}

}  // namespace

namespace {

// Picard's stop includes the residual. On the paper's local
// case its contraction is slow (successive changes shrink by ~0.998), so a
// change of 1e-8 leaves an error hundreds of times larger; requiring also a
// residual below 1e-6 at the new iterate brings it closer to Newton's answer.
TEST(ChuteFlow, PicardStopNeedsTheResidualAsWellAsTheChange) {
  const ChuteProblem p = paper_chute();
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  SolverOptions o;
  o.record_energy = false;
  o.tolerance = 1e-11;
  const ChuteSolution newton = solve_chute(p, local_law(r), o);
  ASSERT_TRUE(newton.converged);
  o.method = Method::Picard;
  o.tolerance = 1e-8;
  o.max_iterations = 20000;
  const ChuteSolution with_residual = solve_chute(p, local_law(r), o);
  o.residual_tolerance = 1e300;  // the change alone, as before
  const ChuteSolution change_only = solve_chute(p, local_law(r), o);
  ASSERT_TRUE(with_residual.converged);
  ASSERT_TRUE(change_only.converged);
  const double e_with = relative_l2_error(with_residual.v, newton.v), e_only = relative_l2_error(change_only.v, newton.v);
  std::printf("[picard stop] change only: %zu iterations, error %.2e; with the residual: %zu iterations, error %.2e\n",
              change_only.history.size(), e_only, with_residual.history.size(), e_with);
  EXPECT_GT(with_residual.history.size(), change_only.history.size());
  EXPECT_LT(e_with, 0.5 * e_only);
}

// Energies are recorded at every energy_every-th and the last iteration
// (default 50); with energy_every = 1 a Picard history has one at every iteration.
TEST(ChuteFlow, PicardRecordsTheEnergyWhereAsked) {
  ChuteProblem p = paper_chute();
  p.grid = ChuteGrid(21, 25, 20.0, 20.0);
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  SolverOptions o;
  o.method = Method::Picard;
  o.relaxation = 0.3;  // some hundred iterations under the theta law
  for (const std::size_t every : {std::size_t{0}, std::size_t{1}, std::size_t{7}}) {
    o.energy_every = every;
    const ChuteSolution s = solve_chute(p, theta_law(r, std::vector<double>(p.grid.cells(), 1e-3)), o);
    ASSERT_TRUE(s.converged);
    const std::size_t n = s.history.size(), step = every ? every : 50;
    ASSERT_GT(n, 2 * step);
    for (const auto& h : s.history) {
      const bool due = h.iteration % step == 0 || h.iteration == n;
      EXPECT_EQ(std::isfinite(h.energy), due) << "every " << every << " iteration " << h.iteration;
    }
  }
}

}  // namespace
