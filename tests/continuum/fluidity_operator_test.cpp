// The fluidity equation's finite-volume operator -div grad g + c g with zero
// flux through every side: a manufactured solution converges at second order,
// the matrix is the operator it applies, and a constant is in the null space
// of the diffusion part (the zero-flux condition).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "continuum/fluidity_operator.hpp"
#include "continuum/spd_solver.hpp"

namespace {

using gr::continuum::ChuteGrid;
using gr::continuum::FluidityOperator;
using gr::continuum::SpdSolver;
constexpr double kPi = std::numbers::pi;

// g = 2 + cos(pi y / W) cos(pi z / H) has dg/dn = 0 on all four sides; with
// c = 1 + y / W + z^2 / H^2 the source is (pi^2/W^2 + pi^2/H^2) (g - 2) + c g.
double manufactured_error(std::size_t cells_y, std::size_t cells_z) {
  const double W = 2.0, H = 3.0;
  const ChuteGrid g(cells_y + 1, cells_z + 1, W, H);
  const FluidityOperator op(g);
  std::vector<double> c(g.cells()), s(g.cells()), exact(g.cells());
  for (std::size_t j = 0; j < g.cells_y(); ++j)
    for (std::size_t k = 0; k < g.cells_z(); ++k) {
      const double y = g.y(j) + 0.5 * g.hy(), z = g.z(k) + 0.5 * g.hz();
      const std::size_t i = g.cell(j, k);
      const double wave = std::cos(kPi * y / W) * std::cos(kPi * z / H);
      exact[i] = 2.0 + wave;
      c[i] = 1.0 + y / W + z * z / (H * H);
      s[i] = (kPi * kPi / (W * W) + kPi * kPi / (H * H)) * wave + c[i] * exact[i];
    }
  SpdSolver solver(op.pattern());
  solver.factorize(op.matrix(c));
  const std::vector<double> u = solver.solve(op.load(s));
  double e = 0;
  for (std::size_t i = 0; i < u.size(); ++i) e += (u[i] - exact[i]) * (u[i] - exact[i]);
  return std::sqrt(e / static_cast<double>(u.size()));
}

TEST(FluidityOperator, ManufacturedSolutionConvergesAtSecondOrder) {
  double previous = manufactured_error(10, 15);
  EXPECT_LT(previous, 1e-2);
  for (std::size_t n : {20, 40, 80}) {
    const double e = manufactured_error(n, n * 3 / 2);
    const double order = std::log2(previous / e);
    EXPECT_GT(order, 1.9) << n << " cells: error " << e;
    EXPECT_LT(order, 2.1) << n << " cells: error " << e;
    previous = e;
  }
}

TEST(FluidityOperator, MatrixIsTheOperatorAndConstantsCarryNoFlux) {
  const ChuteGrid g(6, 5, 2.0, 1.5);
  const FluidityOperator op(g);
  std::vector<double> c(g.cells()), x(g.cells());
  for (std::size_t i = 0; i < g.cells(); ++i) {
    c[i] = 0.1 + 0.05 * static_cast<double>(i % 7);
    x[i] = std::sin(0.7 * static_cast<double>(i)) + 0.3;
  }
  // Matrix (lower triangle) times x against apply().
  const auto n = static_cast<Eigen::Index>(g.cells());
  const Eigen::VectorXd Ax =
      op.matrix(c).selfadjointView<Eigen::Lower>() * Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  const auto applied = op.apply(c, x);
  for (std::size_t i = 0; i < g.cells(); ++i) EXPECT_NEAR(Ax[i], applied[i], 1e-12);
  // With c = 0 a constant field has no flux anywhere: zero flux through the sides.
  const auto flat = op.apply(std::vector<double>(g.cells(), 0.0), std::vector<double>(g.cells(), 3.0));
  for (double r : flat) EXPECT_NEAR(r, 0.0, 1e-12);
}

}  // namespace
