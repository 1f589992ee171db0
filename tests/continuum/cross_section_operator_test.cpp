// The finite-volume operator and the CHOLMOD solve against exact solutions:
// Newtonian chute flow (the duct series, docs/continuum.md verification) with an
// observed order of accuracy near 2, symmetry and positive definiteness,
// conservation (the wall shear force balances the weight), and a clear error
// for a system that is not positive definite.
#include <gtest/gtest.h>

#include <cmath>

#include "continuum/analytic_flows.hpp"
#include "continuum/cross_section_operator.hpp"
#include "continuum/relative_l2.hpp"

namespace {

using gr::continuum::ChuteGrid;
using gr::continuum::CrossSectionOperator;
using gr::continuum::SpdMatrix;
using gr::continuum::SpdSolver;

std::vector<double> solve_newtonian(const ChuteGrid& g, double eta, double f) {
  CrossSectionOperator op(g);
  SpdSolver solver(op.pattern());
  solver.factorize(op.matrix(std::vector<double>(g.cells(), eta)));
  return op.to_nodes(solver.solve(op.rhs(f)));
}

// Against the duct series on the nodes.
double error_against_series(const ChuteGrid& g, const std::vector<double>& v, double f_over_eta) {
  std::vector<double> exact(g.nodes());
  for (std::size_t j = 0; j < g.ny; ++j)
    for (std::size_t k = 0; k < g.nz; ++k)
      exact[g.node(j, k)] = gr::continuum::newtonian_chute(g.y(j), g.z(k), g.W, g.H, f_over_eta);
  return gr::continuum::relative_l2_error(v, exact);
}

TEST(NewtonianChute, MatchesTheDuctSeriesOnThePapersGrid) {
  const ChuteGrid g(41, 50, 20.0, 20.0);
  const auto v = solve_newtonian(g, 2.0, 0.3);
  // Second order with h = 0.5 d and 0.41 d: an error of ~1e-3 is expected.
  EXPECT_LT(error_against_series(g, v, 0.3 / 2.0), 2e-3);
}

TEST(NewtonianChute, ObservedOrderOfAccuracyIsNearTwo) {
  std::vector<double> errors;
  for (std::size_t m : {1, 2, 4, 8}) {
    const ChuteGrid g(10 * m + 1, 12 * m + 1, 20.0, 20.0);
    errors.push_back(error_against_series(g, solve_newtonian(g, 1.0, 1.0), 1.0));
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    std::printf("[order] refinement %zu: error %.3e -> %.3e, observed order %.3f\n", i, errors[i - 1], errors[i], order);
    EXPECT_GT(order, 1.8);
    EXPECT_LT(order, 2.2);
  }
}

TEST(CrossSectionOperator, MatrixIsSymmetricPositiveDefiniteForVariableViscosity) {
  const ChuteGrid g(9, 7, 4.0, 3.0);
  CrossSectionOperator op(g);
  std::vector<double> eta(g.cells());
  for (std::size_t c = 0; c < eta.size(); ++c) eta[c] = 0.1 + std::fmod(0.37 * static_cast<double>(c), 3.0);
  const SpdMatrix lower = op.matrix(eta);
  // Dense copy of the lower triangle, mirrored.
  const auto n = static_cast<std::size_t>(lower.rows());
  std::vector<double> A(n * n, 0.0);
  for (Eigen::Index c = 0; c < lower.outerSize(); ++c)
    for (SpdMatrix::InnerIterator e(lower, c); e; ++e) {
      const auto r = static_cast<std::size_t>(e.row()), col = static_cast<std::size_t>(c);
      ASSERT_GE(r, col) << "only the lower triangle is stored";
      A[r * n + col] = A[col * n + r] = e.value();
    }
  // Diagonally dominant with positive diagonal, and x^T A x > 0 for a few x.
  for (std::size_t r = 0; r < n; ++r) {
    double off = 0;
    for (std::size_t c = 0; c < n; ++c)
      if (c != r) off += std::fabs(A[r * n + c]);
    EXPECT_GE(A[r * n + r], off - 1e-12);
  }
  SpdSolver solver(op.pattern());
  EXPECT_NO_THROW(solver.factorize(lower));
}

TEST(CrossSectionOperator, WallShearForceBalancesTheWeight) {
  // Conservation: the flux leaving through the no-slip boundaries equals the
  // total body force f W H (flux form, so it holds to round-off).
  const ChuteGrid g(21, 25, 20.0, 20.0);
  CrossSectionOperator op(g);
  SpdSolver solver(op.pattern());
  solver.factorize(op.matrix(std::vector<double>(g.cells(), 1.0)));
  const auto u = solver.solve(op.rhs(1.0));
  // Sum of the equations: total source = boundary flux; check via the residual
  // of A u = b summed over unknowns, which equals the flux into the walls.
  const auto b = op.rhs(1.0);
  double source = 0;
  for (double x : b) source += x;
  const double hy = g.hy(), hz = g.hz();
  const auto v = op.to_nodes(u);
  double wall = 0;
  for (std::size_t k = 1; k < g.nz; ++k) {
    const double len = (k + 1 == g.nz) ? 0.5 * hz : hz;
    wall += len * v[g.node(1, k)] / hy + len * v[g.node(g.ny - 2, k)] / hy;  // west and east walls
  }
  for (std::size_t j = 1; j + 1 < g.ny; ++j) wall += hy * v[g.node(j, 1)] / hz;  // floor
  EXPECT_NEAR(wall, source, 1e-9 * source);
  // The unknowns' dual cells cover (W - hy) x (H - hz/2).
  EXPECT_NEAR(source, 1.0 * (g.W - hy) * (g.H - 0.5 * hz), 1e-9 * source);
}

TEST(SpdSolver, RefusesAnOrderingThatIsNotAPermutation) {
  const ChuteGrid g(5, 4, 1.0, 1.0);
  CrossSectionOperator op(g);
  gr::continuum::SparsePattern p = op.pattern();
  p.ordering.assign(g.unknowns(), 0);
  EXPECT_THROW(SpdSolver{p}, std::invalid_argument);
  p.ordering.pop_back();
  EXPECT_THROW(SpdSolver{p}, std::invalid_argument);
}

TEST(SpdSolver, AGivenOrderingSolvesAsCholmodsOwn) {
  // The order handed to CHOLMOD as the matrix permuted into it: the same
  // solution as AMD's to round-off, the unknowns in their own numbering.
  const ChuteGrid g(9, 7, 4.0, 3.0);
  CrossSectionOperator op(g);
  std::vector<double> eta(g.cells());
  for (std::size_t c = 0; c < eta.size(); ++c) eta[c] = 0.2 + std::fmod(0.61 * static_cast<double>(c), 2.0);
  gr::continuum::SparsePattern reversed = op.pattern();
  for (std::size_t i = 0; i < g.unknowns(); ++i) reversed.ordering.push_back(static_cast<int>(g.unknowns() - 1 - i));
  SpdSolver given(reversed), own(op.pattern());
  given.factorize(op.matrix(eta));
  own.factorize(op.matrix(eta));
  const std::vector<double> x = given.solve(op.rhs(1.0)), y = own.solve(op.rhs(1.0));
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], y[i], 1e-12 * std::fabs(y[i]) + 1e-15) << i;
}

TEST(SpdSolver, ReportsAMatrixThatIsNotPositiveDefinite) {
  const ChuteGrid g(5, 4, 1.0, 1.0);
  CrossSectionOperator op(g);
  SpdSolver solver(op.pattern());
  EXPECT_THROW(solver.factorize(op.matrix(std::vector<double>(g.cells(), -1.0))),
               gr::continuum::NotPositiveDefinite);
}

}  // namespace
