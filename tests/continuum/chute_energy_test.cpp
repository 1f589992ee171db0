// The discrete energy behind both chute solvers: its gradient is the
// finite-volume residual and its Hessian the derivative of that gradient
// (checked by finite differences), the Hessian is positive definite, and the
// potential integrates tau.
#include <gtest/gtest.h>

#include <cmath>

#include "continuum/chute_energy.hpp"
#include "continuum/chute_flow.hpp"
#include "continuum/cross_section_operator.hpp"

namespace {

using namespace gr::continuum;

struct EnergyCase {
  ChuteProblem problem;
  ChuteEnergy energy;
  std::vector<double> u;
};

EnergyCase make(const ViscosityLaw& law) {
  ChuteProblem p;
  p.grid = ChuteGrid(7, 6, 20.0, 20.0);
  ChuteEnergy e(p.grid, law, cell_pressure(p), body_force(p), 1e-10);
  std::vector<double> u(p.grid.unknowns());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = 0.3 + 0.1 * std::sin(1.7 * static_cast<double>(i));
  return {p, std::move(e), u};
}

ViscosityLaw granular() { return local_law(gr::fit::builtin_rheology("3d-mup0.4")); }

TEST(ChuteEnergy, GradientIsTheDerivativeOfTheEnergy) {
  const EnergyCase s = make(granular());
  const std::vector<double> g = s.energy.gradient(s.u);
  for (std::size_t i : {0ul, 7ul, 13ul, s.u.size() - 1}) {
    const double h = 1e-6;
    std::vector<double> up = s.u, down = s.u;
    up[i] += h;
    down[i] -= h;
    const double fd = (s.energy.energy(up) - s.energy.energy(down)) / (2 * h);
    EXPECT_NEAR(g[i], fd, 1e-5 * (std::fabs(g[i]) + 1e-3)) << "unknown " << i;
  }
}

TEST(ChuteEnergy, GradientIsTheFiniteVolumeResidual) {
  const EnergyCase s = make(granular());
  std::vector<double> eta;
  const std::vector<double> g = s.energy.gradient(s.u, &eta);
  CrossSectionOperator op(s.problem.grid);
  const SpdMatrix A = op.matrix(eta);
  const auto n = static_cast<Eigen::Index>(s.u.size());
  const Eigen::VectorXd Au = A.selfadjointView<Eigen::Lower>() * Eigen::Map<const Eigen::VectorXd>(s.u.data(), n);
  const std::vector<double> b = op.rhs(body_force(s.problem));
  for (std::size_t i = 0; i < s.u.size(); ++i) EXPECT_NEAR(g[i], Au[i] - b[i], 1e-12 * (std::fabs(Au[i]) + 1));
}

TEST(ChuteEnergy, HessianIsTheDerivativeOfTheGradient) {
  for (const ViscosityLaw& law : {granular(), power_law(0.8, 0.5)}) {
    const EnergyCase s = make(law);
    const SpdMatrix H = s.energy.hessian(s.u, 0.0);
    for (std::size_t col : {0ul, 6ul, 11ul, 17ul}) {
      const double h = 1e-6;
      std::vector<double> up = s.u, down = s.u;
      up[col] += h;
      down[col] -= h;
      const std::vector<double> gu = s.energy.gradient(up), gd = s.energy.gradient(down);
      for (SpdMatrix::InnerIterator e(H, static_cast<Eigen::Index>(col)); e; ++e) {
        const auto row = static_cast<std::size_t>(e.row());
        const double fd = (gu[row] - gd[row]) / (2 * h);
        EXPECT_NEAR(e.value(), fd, 1e-4 * (std::fabs(e.value()) + 1e-2)) << "(" << row << ", " << col << ")";
      }
    }
  }
}

TEST(ChuteEnergy, PotentialIntegratesTau) {
  const EnergyCase s = make(power_law(0.8, 0.5));
  // Phi = K g^(n+1) / (n+1) for tau = K g^n (the part below the floor is negligible).
  for (double g : {1e-3, 0.1, 2.0}) EXPECT_NEAR(s.energy.potential(3, g), 0.8 * std::pow(g, 1.5) / 1.5, 1e-7 * std::pow(g, 1.5));
}

}  // namespace
