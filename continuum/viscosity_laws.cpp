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
  return [mu_loc, dimension, reg, lo, span](std::size_t, double P, double gd) {
    const double I = inertial_number(gd, P, dimension);
    const double x = std::clamp((std::log10(I) - lo) / span, 0.0, 1.0);
    const double step = x * x * (3.0 - 2.0 * x);
    // The creep term fades out as the step fades in, so mu = mu_loc exactly for
    // I >= I_high, and mu still increases everywhere (each term does).
    const double creep = reg.creep * mu_loc.mu_s * I / (I + reg.I_low);
    const double mu = mu_loc(std::max(I, reg.I_high)) * step + creep * (1.0 - step);
    return mu * P / gd;
  };
}

ViscosityLaw theta_law(const fit::Rheology& r, std::vector<double> theta) {
  return [r, theta = std::move(theta)](std::size_t c, double P, double gd) {
    return r.mu(inertial_number(gd, P, r.dimension), theta[c]) * P / gd;
  };
}

double largest_local_friction(const fit::Rheology& r) {
  if (!r.mu_loc) throw std::invalid_argument("no mu_loc(I)");
  double mu_max = 0;
  for (double lg = -8; lg <= 3; lg += 0.01) mu_max = std::max(mu_max, (*r.mu_loc)(std::pow(10.0, lg)));
  return mu_max;
}

}  // namespace gr::continuum
