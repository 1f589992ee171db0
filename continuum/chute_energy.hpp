#pragma once
// The discrete energy whose minimiser is the steady chute flow:
//     E(u) = sum_c A_c Phi_c(gamma_c) - b.u,   Phi_c(g) = int_0^g tau_c(s) ds,
// with gamma_c the cell's shear rate from its four edge differences,
//     gamma_c^2 = (dy1^2 + dy2^2) / 2 + (dz1^2 + dz2^2) / 2,
// (the mean of the squared edge gradients: zero only for a constant field, so
// no checkerboard mode hides from the law). Its gradient is A(eta) u - b with
// eta_c = tau_c / gamma_c and A the flux-form operator of
// cross_section_operator.hpp, so Picard's fixed point and Newton's minimiser
// are the same discrete solution. E is convex when tau_c increases, and then
// its Hessian
//     H = sum_c A_c [eta_c M_c + (tau_c' - eta_c) (M_c u)(M_c u)^T / gamma_c^2]
// is positive definite (Cauchy-Schwarz in M_c): a 9-point stencil.
#include <array>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "continuum/chute_grid.hpp"
#include "continuum/spd_solver.hpp"
#include "continuum/viscosity_laws.hpp"

namespace gr::continuum {

// The law returned a viscosity that is not positive and finite (a law used
// outside its range): the solve cannot go on.
class InvalidViscosity : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ChuteEnergy {
 public:
  // pressure: per cell; body_force: rho_s phi G sin(theta); below
  // gamma_dot_floor the law is continued as the Newtonian fluid of viscosity
  // eta(floor), so that eta stays finite at rest.
  ChuteEnergy(const ChuteGrid& grid, ViscosityLaw law, std::vector<double> pressure, double body_force,
              double gamma_dot_floor);

  const ChuteGrid& grid() const { return grid_; }
  std::size_t unknowns() const { return grid_.unknowns(); }
  const std::vector<double>& load() const { return b_; }

  // Per-cell shear rates of the unknowns u.
  std::vector<double> shear_rates(const std::vector<double>& u) const;
  double tau(std::size_t cell, double gamma) const;
  double viscosity(std::size_t cell, double gamma) const;
  double tau_slope(std::size_t cell, double gamma) const;  // d tau / d gamma, >= 0 for a valid law
  double potential(std::size_t cell, double gamma) const;  // Phi_c(gamma)

  double energy(const std::vector<double>& u) const;
  // grad E = A(eta(u)) u - b, and the viscosities it used.
  std::vector<double> gradient(const std::vector<double>& u, std::vector<double>* eta = nullptr) const;

  // The Hessian at u, on hessian_pattern(); tau' is floored at slope_floor eta
  // so the matrix stays positive definite where the law is flat.
  const SparsePattern& hessian_pattern() const { return pattern_; }
  SpdMatrix hessian(const std::vector<double>& u, double slope_floor = 1e-8) const;
  // The same, given the viscosities at u (gradient()'s eta at the same u):
  // the law is then evaluated only for tau'.
  SpdMatrix hessian(const std::vector<double>& u, const std::vector<double>& eta, double slope_floor = 1e-8) const;

 private:
  struct Cell {
    std::array<long, 4> unknown;  // nodes (j,k), (j+1,k), (j,k+1), (j+1,k+1); -1 on a wall or the floor
  };
  // (M_c u) on the cell's four nodes and gamma_c^2 = u.M_c u.
  void cell_form(const Cell& cell, const std::vector<double>& u, std::array<double, 4>& Mu, double& q) const;
  SpdMatrix assemble_hessian(const std::vector<double>& u, const std::vector<double>* eta, double slope_floor) const;

  ChuteGrid grid_;
  ViscosityLaw law_;
  std::vector<double> pressure_, b_;
  double floor_;
  std::vector<Cell> cells_;
  SparsePattern pattern_;
  // Per cell, the positions in pattern_.lower's values of its node pairs
  // (m, n), n <= m, in the order m = 0..3, n = 0..m (-1 where a node is on a
  // wall or the floor): looked up once, so that each assembly adds the cells'
  // terms straight into the fixed pattern.
  std::vector<std::array<int, 10>> cell_entries_;
};

}  // namespace gr::continuum
