#include "continuum/chute_energy.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "continuum/cross_section_operator.hpp"
#include "continuum/grid_ordering.hpp"

namespace gr::continuum {
namespace {

// Five-point Gauss-Legendre on [-1, 1].
constexpr std::array<double, 5> kGaussX = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                           0.9061798459386640};
constexpr std::array<double, 5> kGaussW = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                           0.4786286704993665, 0.2369268850561891};

}  // namespace

ChuteEnergy::ChuteEnergy(const ChuteGrid& g, ViscosityLaw law, std::vector<double> pressure, double body_force,
                         double gamma_dot_floor)
    : grid_(g), law_(std::move(law)), pressure_(std::move(pressure)), floor_(gamma_dot_floor) {
  if (pressure_.size() != g.cells()) throw std::invalid_argument("pressure needs one value per cell");
  if (!(floor_ > 0)) throw std::invalid_argument("gamma_dot_floor must be positive");
  auto unknown_or_wall = [&](std::size_t j, std::size_t k) {
    return g.is_unknown(j, k) ? static_cast<long>(g.unknown(j, k)) : -1L;
  };
  cells_.resize(g.cells());
  for (std::size_t j = 0; j < g.cells_y(); ++j)
    for (std::size_t k = 0; k < g.cells_z(); ++k)
      cells_[g.cell(j, k)].unknown = {unknown_or_wall(j, k), unknown_or_wall(j + 1, k), unknown_or_wall(j, k + 1),
                                      unknown_or_wall(j + 1, k + 1)};
  b_ = CrossSectionOperator(g).rhs(body_force);
  // The 9-point pattern's lower triangle: the node pairs of every cell.
  std::vector<Eigen::Triplet<double, int>> pairs;
  pairs.reserve(10 * cells_.size());
  for (const Cell& cell : cells_)
    for (int m = 0; m < 4; ++m)
      for (int n = 0; n <= m; ++n) {
        const long a = cell.unknown[m], b = cell.unknown[n];
        if (a >= 0 && b >= 0) pairs.emplace_back(static_cast<int>(std::max(a, b)), static_cast<int>(std::min(a, b)), 0.0);
      }
  const auto nu = static_cast<Eigen::Index>(g.unknowns());
  pattern_.lower.resize(nu, nu);
  pattern_.lower.setFromTriplets(pairs.begin(), pairs.end());
  if (g.unknowns() >= kNestedDissectionMinUnknowns) pattern_.ordering = nested_dissection_order(g.ny - 2, g.nz - 1);
  // Every pair is in the pattern, so coeffRef finds it (inserts nothing).
  cell_entries_.resize(cells_.size());
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    const Cell& cell = cells_[c];
    int i = 0;
    for (int m = 0; m < 4; ++m)
      for (int n = 0; n <= m; ++n, ++i) {
        const long a = cell.unknown[m], b = cell.unknown[n];
        cell_entries_[c][i] =
            a >= 0 && b >= 0
                ? static_cast<int>(&pattern_.lower.coeffRef(std::max(a, b), std::min(a, b)) - pattern_.lower.valuePtr())
                : -1;
      }
  }
}

void ChuteEnergy::cell_form(const Cell& cell, const std::vector<double>& u, std::array<double, 4>& Mu,
                            double& q) const {
  std::array<double, 4> v{};
  for (int n = 0; n < 4; ++n) v[n] = cell.unknown[n] >= 0 ? u[static_cast<std::size_t>(cell.unknown[n])] : 0.0;
  const double wy = 0.5 / (grid_.hy() * grid_.hy()), wz = 0.5 / (grid_.hz() * grid_.hz());
  const double dy1 = v[1] - v[0], dy2 = v[3] - v[2], dz1 = v[2] - v[0], dz2 = v[3] - v[1];
  q = wy * (dy1 * dy1 + dy2 * dy2) + wz * (dz1 * dz1 + dz2 * dz2);
  Mu[0] = -wy * dy1 - wz * dz1;
  Mu[1] = wy * dy1 - wz * dz2;
  Mu[2] = -wy * dy2 + wz * dz1;
  Mu[3] = wy * dy2 + wz * dz2;
}

std::vector<double> ChuteEnergy::shear_rates(const std::vector<double>& u) const {
  std::vector<double> gamma(cells_.size());
  std::array<double, 4> Mu;
  double q;
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    cell_form(cells_[c], u, Mu, q);
    gamma[c] = std::sqrt(q);
  }
  return gamma;
}

double ChuteEnergy::viscosity(std::size_t c, double gamma) const {
  const double eta = law_(c, pressure_[c], std::max(gamma, floor_));
  if (!(eta > 0) || !std::isfinite(eta)) {
    std::ostringstream m;
    m << "the law gives eta = " << eta << " at gamma_dot = " << gamma << ", P = " << pressure_[c] << " (cell " << c
      << "): outside its range";
    throw InvalidViscosity(m.str());
  }
  return eta;
}

double ChuteEnergy::tau(std::size_t c, double gamma) const {
  return gamma <= floor_ ? viscosity(c, floor_) * gamma : viscosity(c, gamma) * gamma;
}

double ChuteEnergy::tau_slope(std::size_t c, double gamma) const {
  if (gamma <= floor_) return viscosity(c, floor_);
  constexpr double eps = 1e-4;  // relative step of the central difference: O(eps^2) error
  return (tau(c, gamma * (1 + eps)) - tau(c, gamma * (1 - eps))) / (2 * eps * gamma);
}

double ChuteEnergy::potential(std::size_t c, double gamma) const {
  const double eta_floor = viscosity(c, floor_);
  if (gamma <= floor_) return 0.5 * eta_floor * gamma * gamma;
  // int_floor^gamma tau ds = int tau(e^x) e^x dx, one Gauss panel per decade.
  const double x0 = std::log(floor_), x1 = std::log(gamma);
  const int panels = std::max(1, static_cast<int>(std::ceil((x1 - x0) / std::log(10.0))));
  const double h = (x1 - x0) / panels;
  double integral = 0;
  for (int p = 0; p < panels; ++p) {
    const double mid = x0 + (p + 0.5) * h;
    for (std::size_t i = 0; i < kGaussX.size(); ++i) {
      const double s = std::exp(mid + 0.5 * h * kGaussX[i]);
      integral += 0.5 * h * kGaussW[i] * tau(c, s) * s;
    }
  }
  return 0.5 * eta_floor * floor_ * floor_ + integral;
}

double ChuteEnergy::energy(const std::vector<double>& u) const {
  const double area = grid_.hy() * grid_.hz();
  const std::vector<double> gamma = shear_rates(u);
  double e = 0;
  for (std::size_t c = 0; c < cells_.size(); ++c) e += area * potential(c, gamma[c]);
  for (std::size_t i = 0; i < u.size(); ++i) e -= b_[i] * u[i];
  return e;
}

std::vector<double> ChuteEnergy::gradient(const std::vector<double>& u, std::vector<double>* eta_out) const {
  const double area = grid_.hy() * grid_.hz();
  std::vector<double> g(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) g[i] = -b_[i];
  if (eta_out) eta_out->resize(cells_.size());
  std::array<double, 4> Mu;
  double q;
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    cell_form(cells_[c], u, Mu, q);
    const double eta = viscosity(c, std::sqrt(q));
    if (eta_out) (*eta_out)[c] = eta;
    for (int n = 0; n < 4; ++n)
      if (cells_[c].unknown[n] >= 0) g[static_cast<std::size_t>(cells_[c].unknown[n])] += area * eta * Mu[n];
  }
  return g;
}

SpdMatrix ChuteEnergy::hessian(const std::vector<double>& u, double slope_floor) const {
  return assemble_hessian(u, nullptr, slope_floor);
}

SpdMatrix ChuteEnergy::hessian(const std::vector<double>& u, const std::vector<double>& eta,
                               double slope_floor) const {
  if (eta.size() != cells_.size()) throw std::invalid_argument("hessian needs one viscosity per cell");
  return assemble_hessian(u, &eta, slope_floor);
}

SpdMatrix ChuteEnergy::assemble_hessian(const std::vector<double>& u, const std::vector<double>* eta_in,
                                        double slope_floor) const {
  const double area = grid_.hy() * grid_.hz();
  const double wy = 0.5 / (grid_.hy() * grid_.hy()), wz = 0.5 / (grid_.hz() * grid_.hz());
  // The cell's edges and weights of M_c, and the positions (m, n) -> m (m + 1) / 2 + n
  // of the edge's node pairs in the cell's entry table: (a, a), (b, b), (b, a).
  constexpr std::array<std::array<int, 3>, 4> edge_entries = {{{0, 2, 1}, {5, 9, 8}, {0, 5, 3}, {2, 9, 7}}};
  const std::array<double, 4> weight = {wy, wy, wz, wz};
  SpdMatrix H = pattern_.lower;  // zeros on the pattern
  double* values = H.valuePtr();
  auto add = [&](int position, double value) {
    if (position >= 0) values[position] += value;
  };
  std::array<double, 4> Mu;
  double q;
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    const Cell& cell = cells_[c];
    const std::array<int, 10>& at = cell_entries_[c];
    cell_form(cell, u, Mu, q);
    const double gamma = std::sqrt(q);
    const double eta = eta_in ? (*eta_in)[c] : viscosity(c, gamma);
    for (std::size_t e = 0; e < edge_entries.size(); ++e) {
      const double t = area * eta * weight[e];
      add(at[edge_entries[e][0]], t);
      add(at[edge_entries[e][1]], t);
      add(at[edge_entries[e][2]], -t);
    }
    if (gamma <= floor_) continue;  // Newtonian continuation: no rank-one term
    const double slope = std::max(tau_slope(c, gamma), slope_floor * eta);
    const double kappa = area * (slope - eta) / q;
    int i = 0;
    for (int m = 0; m < 4; ++m)
      for (int n = 0; n <= m; ++n, ++i) add(at[i], kappa * Mu[m] * Mu[n]);
  }
  return H;
}

}  // namespace gr::continuum
