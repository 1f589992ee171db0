#pragma once
// Steady flow down an inclined chute (SPEC section 6):
//   d/dy(eta v_y) + d/dz(eta v_z) + rho_s phi G sin(theta) = 0,
//   eta = mu P / gamma_dot,  gamma_dot = |grad v|,  P = rho_s phi G cos(theta) (H - z),
// with the co-directional flow rule, v = 0 on the walls and floor and a
// traction-free surface. Solved by Picard iteration with relaxation: freeze
// eta at the current velocity, solve the SPD linear system (CHOLMOD, pattern
// analysed once), relax, repeat until the relative Frobenius norm of the
// velocity change is small. Units: d = rho_s = 1.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "continuum/chute_grid.hpp"
#include "fit/rheology.hpp"

namespace gr::continuum {

struct ChuteProblem {
  ChuteGrid grid;
  double G = 64.0 / 50.0;  // gravity, P0/(rho_s d) (paper S5: 64 G0)
  double tan_theta = 0.5;
  double phi = 0.60;
};

// The constitutive law as a stress magnitude: tau(gamma_dot; cell) = eta gamma_dot.
// Given the cell's pressure P and shear rate, returns the effective viscosity.
using ViscosityLaw = std::function<double(std::size_t cell, double P, double gamma_dot)>;

struct PicardOptions {
  double relaxation = 0.5;
  double tolerance = 1e-8;        // relative Frobenius norm of the velocity change
  std::size_t max_iterations = 500;
  double gamma_dot_floor = 1e-10; // regularises eta = tau / gamma_dot at rest
};

struct IterationRecord {
  std::size_t iteration;
  double change;    // ||v_new - v|| / ||v||
  double residual;  // ||A(v) v - b|| / ||b||
};

struct ChuteSolution {
  std::vector<double> v;          // nodes
  std::vector<double> gamma_dot, eta, pressure;  // cells
  std::vector<IterationRecord> history;
  bool converged = false;
};

ChuteSolution solve_chute_picard(const ChuteProblem& problem, const ViscosityLaw& law, const PicardOptions& options);

// Pressure at the cell centres: lithostatic.
std::vector<double> cell_pressure(const ChuteProblem& problem);

// Laws for the verification fluids and the granular rheologies.
ViscosityLaw newtonian_law(double eta);
ViscosityLaw power_law(double K, double n);
// mu_loc(I) regularised below I_hi = 1e-5 to vanish smoothly by I_lo = 1e-8
// (paper SM S3, Fig. S7): mu = mu_loc(I) s(I), s a smooth step in log I.
ViscosityLaw local_law(const fit::Rheology& rheology, int dimension);
// mu = Theta^-p f(I), Theta given per cell.
ViscosityLaw theta_law(const fit::Rheology& rheology, std::vector<double> theta_cells, int dimension);

}  // namespace gr::continuum
