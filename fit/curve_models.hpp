#pragma once
// The fitted forms of Kim & Kamrin (2020), as CurveModels (value + gradient):
//   master curve      f(I) = a I^alpha + b I^beta                 (SM, Fig. 2 fits)
//   local rheology    mu_loc(I) = mu_s + c I^(beta - gamma I^delta)
//                     and its gamma = 0 case mu_s + c I^beta (local_rheology_fit.hpp)
//   packing fraction  phi(mu) = phi0 - a mu                       (Fig. 4a)
#include <cmath>

#include "fit/least_squares.hpp"

namespace gr::fit {

inline double master_curve(double I, double a, double alpha, double b, double beta) {
  return a * std::pow(I, alpha) + b * std::pow(I, beta);
}

inline double mu_local(double I, double mu_s, double c, double beta, double gamma, double delta) {
  return mu_s + c * std::pow(I, beta - gamma * std::pow(I, delta));
}

inline CurveModel master_curve_model() {
  CurveModel m;
  m.name = "f(I) = a I^alpha + b I^beta";
  m.parameter_names = {"a", "alpha", "b", "beta"};
  m.value = [](double I, const std::vector<double>& p) { return master_curve(I, p[0], p[1], p[2], p[3]); };
  m.gradient = [](double I, const std::vector<double>& p, double* g) {
    const double L = std::log(I), ta = std::pow(I, p[1]), tb = std::pow(I, p[3]);
    g[0] = ta;
    g[1] = p[0] * ta * L;
    g[2] = tb;
    g[3] = p[2] * tb * L;
  };
  return m;
}

inline CurveModel mu_local_model() {
  CurveModel m;
  m.name = "mu_loc(I) = mu_s + c I^(beta - gamma I^delta)";
  m.parameter_names = {"mu_s", "c", "beta", "gamma", "delta"};
  m.value = [](double I, const std::vector<double>& p) { return mu_local(I, p[0], p[1], p[2], p[3], p[4]); };
  m.gradient = [](double I, const std::vector<double>& p, double* g) {
    const double L = std::log(I), Id = std::pow(I, p[4]);
    const double t = std::pow(I, p[2] - p[3] * Id);
    g[0] = 1.0;
    g[1] = t;
    g[2] = p[1] * t * L;
    g[3] = -p[1] * t * L * Id;
    g[4] = -p[1] * t * L * p[3] * Id * L;
  };
  return m;
}

inline CurveModel mu_local_power_model() {
  CurveModel m;
  m.name = "mu_loc(I) = mu_s + c I^beta";
  m.parameter_names = {"mu_s", "c", "beta"};
  m.value = [](double I, const std::vector<double>& p) { return p[0] + p[1] * std::pow(I, p[2]); };
  m.gradient = [](double I, const std::vector<double>& p, double* g) {
    const double t = std::pow(I, p[2]);
    g[0] = 1.0;
    g[1] = t;
    g[2] = p[1] * t * std::log(I);
  };
  return m;
}

inline CurveModel linear_phi_model() {
  CurveModel m;
  m.name = "phi(mu) = phi0 - a mu";
  m.parameter_names = {"phi0", "a"};
  m.value = [](double mu, const std::vector<double>& p) { return p[0] - p[1] * mu; };
  m.gradient = [](double mu, const std::vector<double>&, double* g) {
    g[0] = 1.0;
    g[1] = -mu;
  };
  return m;
}

}  // namespace gr::fit
