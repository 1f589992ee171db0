#include "continuum/viscosity_laws.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace gr::continuum {

double inertial_number(double gd, double P, int dimension) {
  if (!(P > 0)) return 1e300;  // the free surface: no confinement
  return dimension == 3 ? gd / std::sqrt(P) : gd * std::sqrt(std::numbers::pi / 4.0 / P);
}

ViscosityLaw newtonian_law(double eta) {
  return [eta](std::size_t, double, double) { return eta; };
}

ViscosityLaw power_law(double K, double n) {
  return [K, n](std::size_t, double, double gd) { return K * std::pow(gd, n - 1.0); };
}

ViscosityLaw local_law(const fit::Rheology& r, const Regularisation& reg) {
  if (!r.mu_loc) throw std::invalid_argument("the local law needs mu_loc(I)");
  if (!(reg.I_low > 0 && reg.I_high > reg.I_low && reg.creep >= 0))
    throw std::invalid_argument("regularisation needs 0 < I_low < I_high and creep >= 0");
  const fit::LocalRheology mu_loc = *r.mu_loc;
  const int dimension = r.dimension;
  const double lo = std::log10(reg.I_low), span = std::log10(reg.I_high) - lo;
  // Beyond its maximum (I ~ 5 for the paper's 3D fit) mu_loc falls with I; a
  // falling law has no convex energy and no unique steady flow, so it is held
  // at its maximum there (tau stays non-decreasing).
  const double I_peak = peak_inertial_number(r);
  // Inside the window mu_loc is taken at I_high, a constant: evaluated once
  // here, not per call (its two powers were the solver's largest cost: about
  // half the cells, and most of the energy's quadrature points, sit there).
  const double mu_high = mu_loc(reg.I_high);
  return [mu_loc, dimension, reg, lo, span, I_peak, mu_high](std::size_t, double P, double gd) {
    const double I = std::min(inertial_number(gd, P, dimension), I_peak);
    // Above the window the step is 1 and the creep term 0: mu_loc alone, the
    // same number without the window's logarithm.
    if (I >= reg.I_high) return mu_loc(I) * P / gd;
    const double x = std::clamp((std::log10(I) - lo) / span, 0.0, 1.0);
    const double step = x * x * (3.0 - 2.0 * x);
    // The creep term fades out as the step fades in, so mu = mu_loc exactly for
    // I >= I_high, and mu still increases everywhere (each term does).
    const double creep = reg.creep * mu_loc.mu_s * I / (I + reg.I_low);
    const double mu = mu_high * step + creep * (1.0 - step);
    return mu * P / gd;
  };
}

ViscosityLaw theta_law(const fit::Rheology& r, std::vector<double> theta) {
  return [r, theta = std::move(theta)](std::size_t c, double P, double gd) {
    return r.mu(inertial_number(gd, P, r.dimension), theta[c]) * P / gd;
  };
}

double peak_inertial_number(const fit::Rheology& r) {
  if (!r.mu_loc) throw std::invalid_argument("no mu_loc(I)");
  double mu_max = -1, I_max = 1e3;
  for (int i = 0; i <= 1100; ++i) {  // log10 I from -8 to 3 in steps of 0.01
    const double I = std::pow(10.0, -8.0 + 0.01 * i);
    const double mu = (*r.mu_loc)(I);
    if (mu > mu_max) {
      mu_max = mu;
      I_max = I;
    }
  }
  // Refine between the neighbouring grid points (golden section in log I),
  // so that mu_loc(I) <= mu_loc(I_peak) holds to round-off below the peak.
  const fit::LocalRheology& m = *r.mu_loc;
  double a = std::log10(I_max) - 0.01, b = std::log10(I_max) + 0.01;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 80; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (m(std::pow(10.0, c)) > m(std::pow(10.0, d))) b = d;
    else a = c;
  }
  const double refined = std::pow(10.0, 0.5 * (a + b));
  return m(refined) >= mu_max ? refined : I_max;
}

double largest_local_friction(const fit::Rheology& r) { return (*r.mu_loc)(peak_inertial_number(r)); }

}  // namespace gr::continuum
