#pragma once
// Constitutive laws for the chute cross-section, each as an effective
// viscosity eta(cell, P, gamma_dot) = tau / gamma_dot: two verification
// fluids (Newtonian, power law) and the granular laws of docs/continuum.md. The
// solvers need tau(gamma_dot) = eta gamma_dot to increase with gamma_dot (then
// the flow minimises a convex energy): every law here does.
#include <cstddef>
#include <functional>
#include <vector>

#include "fit/rheology.hpp"

namespace gr::continuum {

using ViscosityLaw = std::function<double(std::size_t cell, double P, double gamma_dot)>;

// Inertial number from shear rate and pressure (d = rho_s = 1): 3D
// gamma_dot / sqrt(P); 2D gamma_dot sqrt(m / P) with the disk mass m = pi/4.
double inertial_number(double gamma_dot, double P, int dimension);

ViscosityLaw newtonian_law(double eta);
ViscosityLaw power_law(double K, double n);

// The regularisation of mu_loc(I) (paper SM S3, Fig. S7): mu = mu_loc(max(I,
// I_high)) s(I), with s a smooth step in log I from 0 at I_low to 1 at I_high,
// plus a creep term creep mu_s I / (I + I_low) (1 - s(I)). The creep term
// keeps tau strictly increasing below I_low (a Newtonian creep with a tiny
// shear rate instead of a rigid zone whose energy is flat); above I_high the
// law is mu_loc exactly.
struct Regularisation {
  double I_high = 1e-5;
  double I_low = 1e-8;
  double creep = 1e-4;
};

// mu_loc(I), regularised. Throws std::invalid_argument without mu_loc.
ViscosityLaw local_law(const fit::Rheology& rheology, const Regularisation& regularisation = {});
// mu = Theta^-p f(I) with Theta given per cell (no yield stress, so no
// regularisation: f(I) -> 0 as I -> 0).
ViscosityLaw theta_law(const fit::Rheology& rheology, std::vector<double> theta_cells);

// The largest mu_loc(I) over I in [1e-8, 1e3] and where it is: above it no
// steady chute flow exists; beyond it local_law holds mu at the maximum.
double largest_local_friction(const fit::Rheology& rheology);
double peak_inertial_number(const fit::Rheology& rheology);

}  // namespace gr::continuum
