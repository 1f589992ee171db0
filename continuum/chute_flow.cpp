#include "continuum/chute_flow.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "continuum/cross_section_operator.hpp"
#include "continuum/spd_solver.hpp"

namespace gr::continuum {
namespace {

double norm(const std::vector<double>& a) {
  double s = 0;
  for (double x : a) s += x * x;
  return std::sqrt(s);
}

// Inertial number from shear rate and pressure (d = rho_s = 1): 3D
// gamma_dot / sqrt(P), 2D gamma_dot sqrt(m/P), m = pi/4.
double inertial(double gd, double P, int dimension) {
  if (!(P > 0)) return 1e300;
  return dimension == 3 ? gd / std::sqrt(P) : gd * std::sqrt(std::numbers::pi / 4.0 / P);
}

}  // namespace

std::vector<double> cell_pressure(const ChuteProblem& pr) {
  const ChuteGrid& g = pr.grid;
  const double cos_t = 1.0 / std::sqrt(1.0 + pr.tan_theta * pr.tan_theta);
  std::vector<double> P(g.cells());
  for (std::size_t j = 0; j < g.cells_y(); ++j)
    for (std::size_t k = 0; k < g.cells_z(); ++k)
      P[g.cell(j, k)] = pr.phi * pr.G * cos_t * (g.H - (g.z(k) + 0.5 * g.hz()));
  return P;
}

ChuteSolution solve_chute_picard(const ChuteProblem& pr, const ViscosityLaw& law, const PicardOptions& o) {
  const ChuteGrid& g = pr.grid;
  CrossSectionOperator op(g);
  SpdSolver solver(op.pattern());
  const double cos_t = 1.0 / std::sqrt(1.0 + pr.tan_theta * pr.tan_theta);
  const double f = pr.phi * pr.G * pr.tan_theta * cos_t;  // rho_s phi G sin(theta)
  const std::vector<double> b = op.rhs(f);
  ChuteSolution s;
  s.pressure = cell_pressure(pr);
  // Start from the Newtonian flow of unit viscosity.
  std::vector<double> eta(g.cells(), 1.0);
  solver.factorize(op.matrix(eta));
  std::vector<double> u = solver.solve(b);
  std::vector<double> gy, gz;
  for (std::size_t it = 1; it <= o.max_iterations; ++it) {
    cell_gradient(g, op.to_nodes(u), gy, gz);
    s.gamma_dot.resize(g.cells());
    for (std::size_t c = 0; c < g.cells(); ++c) {
      s.gamma_dot[c] = std::sqrt(gy[c] * gy[c] + gz[c] * gz[c]);
      eta[c] = law(c, s.pressure[c], std::max(s.gamma_dot[c], o.gamma_dot_floor));
      if (!(eta[c] > 0) || !std::isfinite(eta[c])) throw std::runtime_error("non-positive or non-finite viscosity");
    }
    const std::vector<double> values = op.matrix(eta);
    // Residual of the current iterate under the frozen viscosity.
    {
      std::vector<double> Au(u.size(), 0.0);
      const auto& p = op.pattern();
      for (std::size_t col = 0; col < p.n; ++col) {
        for (int e = p.col_start[col]; e < p.col_start[col + 1]; ++e) {
          const auto r = static_cast<std::size_t>(p.row_index[e]);
          Au[r] += values[static_cast<std::size_t>(e)] * u[col];
          if (r != col) Au[col] += values[static_cast<std::size_t>(e)] * u[r];
        }
      }
      for (std::size_t i = 0; i < Au.size(); ++i) Au[i] -= b[i];
      s.history.push_back({it, 0.0, norm(Au) / norm(b)});
    }
    solver.factorize(values);
    const std::vector<double> u_new = solver.solve(b);
    std::vector<double> du(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) du[i] = u_new[i] - u[i];
    const double change = norm(du) / std::max(norm(u_new), 1e-300);
    s.history.back().change = change;
    for (std::size_t i = 0; i < u.size(); ++i) u[i] += o.relaxation * du[i];
    if (change < o.tolerance) {
      s.converged = true;
      break;
    }
  }
  s.v = op.to_nodes(u);
  s.eta = eta;
  return s;
}

ViscosityLaw newtonian_law(double eta) {
  return [eta](std::size_t, double, double) { return eta; };
}

ViscosityLaw power_law(double K, double n) {
  return [K, n](std::size_t, double, double gd) { return K * std::pow(gd, n - 1.0); };
}

ViscosityLaw local_law(const fit::Rheology& r, int dimension) {
  if (!r.mu_loc) throw std::invalid_argument("the local law needs mu_loc(I)");
  const fit::LocalRheology mu_loc = *r.mu_loc;
  return [mu_loc, dimension](std::size_t, double P, double gd) {
    const double I = inertial(gd, P, dimension);
    // Smooth step in log I from 0 at I = 1e-8 to 1 at I = 1e-5 (paper Fig. S7).
    const double x = std::clamp((std::log10(I) + 8.0) / 3.0, 0.0, 1.0);
    const double step = x * x * (3.0 - 2.0 * x);
    const double mu = mu_loc(std::max(I, 1e-5)) * step;
    return std::max(mu, 1e-12) * P / gd;
  };
}

ViscosityLaw theta_law(const fit::Rheology& r, std::vector<double> theta, int dimension) {
  return [r, theta = std::move(theta), dimension](std::size_t c, double P, double gd) {
    const double I = inertial(gd, P, dimension);
    return r.mu(I, theta[c]) * P / gd;
  };
}

}  // namespace gr::continuum
