// The nested-dissection elimination order of the grid patterns: a
// permutation for every shape, a separator after the two halves it
// separates, and a factorisation in that order that solves the chute's
// Hessian system as CHOLMOD's own ordering does.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "continuum/chute_energy.hpp"
#include "continuum/chute_flow.hpp"
#include "continuum/grid_ordering.hpp"
#include "continuum/spd_solver.hpp"

namespace {

using namespace gr::continuum;

TEST(GridOrdering, IsAPermutationForEveryShape) {
  for (const auto& [rows, cols] : {std::pair<std::size_t, std::size_t>{1, 1}, {1, 200}, {3, 7}, {39, 49}, {64, 1},
                                   {398, 499}}) {
    const std::vector<int> order = nested_dissection_order(rows, cols);
    ASSERT_EQ(order.size(), rows * cols) << rows << " x " << cols;
    std::vector<int> seen(rows * cols, 0);
    for (int i : order) {
      ASSERT_GE(i, 0);
      ASSERT_LT(static_cast<std::size_t>(i), rows * cols);
      ++seen[static_cast<std::size_t>(i)];
    }
    for (int s : seen) EXPECT_EQ(s, 1) << rows << " x " << cols;
  }
}

TEST(GridOrdering, TheFirstSeparatorComesLast) {
  // 30 x 20: the longer side (rows) is cut at row 15, whose 20 unknowns are
  // eliminated after everything else.
  const std::size_t rows = 30, cols = 20;
  const std::vector<int> order = nested_dissection_order(rows, cols);
  for (std::size_t i = order.size() - cols; i < order.size(); ++i)
    EXPECT_EQ(static_cast<std::size_t>(order[i]) / cols, 15u) << "position " << i;
}

TEST(GridOrdering, SolvesTheHessianSystemAsTheDefaultOrdering) {
  ChuteProblem p;
  p.grid = ChuteGrid(81, 100, 20.0, 20.0);  // 7920 unknowns: the pattern carries the order
  const ChuteEnergy energy(p.grid, local_law(gr::fit::builtin_rheology("3d-mup0.4")), cell_pressure(p),
                           body_force(p), 1e-10);
  ASSERT_EQ(energy.hessian_pattern().ordering.size(), energy.unknowns());
  std::vector<double> u(energy.unknowns());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = 0.1 + 0.01 * std::sin(0.37 * static_cast<double>(i));
  const SpdMatrix H = energy.hessian(u);
  SparsePattern plain = energy.hessian_pattern();
  plain.ordering.clear();
  SpdSolver nested(energy.hessian_pattern()), amd(plain);
  nested.factorize(H);
  amd.factorize(H);
  const std::vector<double>& b = energy.load();
  const std::vector<double> x = nested.solve(b), y = amd.solve(b);
  double num = 0, den = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    num += (x[i] - y[i]) * (x[i] - y[i]);
    den += y[i] * y[i];
  }
  EXPECT_LT(std::sqrt(num / den), 1e-10);
}

TEST(GridOrdering, SmallPatternsLeaveTheChoiceToCholmod) {
  ChuteProblem p;  // 41 x 50: 1920 unknowns
  const ChuteEnergy energy(p.grid, newtonian_law(1.0), cell_pressure(p), body_force(p), 1e-10);
  EXPECT_TRUE(energy.hessian_pattern().ordering.empty());
}

}  // namespace
