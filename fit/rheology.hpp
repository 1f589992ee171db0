#pragma once
// The rheology shared by fit/ (which produces it) and continuum/ (which uses
// it): mu Theta^p = f(I) (Kim & Kamrin 2020, Eq. 1) with f(I) = a I^alpha +
// b I^beta, the local law mu_loc(I) = mu_s + c I^(beta - gamma I^delta) of
// simple shear, Theta_loc(I) = (f/mu_loc)^(1/p) and mu(I, Theta) =
// (Theta_loc/Theta)^p mu_loc (Eq. 2, identical to Theta^-p f), and the
// inverse I(mu, Theta). Loaded from rheology.json or built in by name.
#include <optional>
#include <string>
#include <vector>

namespace gr::fit {

struct MasterCurve {
  double a = 0, alpha = 0, b = 0, beta = 0;
  double operator()(double I) const;
};

struct LocalRheology {
  double mu_s = 0, c = 0, beta = 0, gamma = 0, delta = 0;
  double operator()(double I) const;
};

struct Rheology {
  std::string name;            // e.g. "kim-kamrin-2020/3d-mup0.4"
  int dimension = 3;
  double mu_p = 0.4;
  double p = 1.0 / 6.0;        // exponent of Theta
  MasterCurve f;
  std::optional<LocalRheology> mu_loc;
  double phi0 = 0, phi_slope = 0;  // phi(mu) = phi0 - phi_slope mu

  // mu(I, Theta) = Theta^-p f(I).
  double mu(double I, double theta) const;
  // The I with mu(I, Theta) = mu: f(I) = mu Theta^p, solved by bisection in
  // log I on [1e-14, 1e3] (f increases). nullopt when mu Theta^p lies outside
  // f's range there (no flow at that stress, or no steady state).
  std::optional<double> inertial_number(double mu, double theta) const;
  // Theta_loc(I) = (f(I)/mu_loc(I))^(1/p); needs mu_loc.
  double theta_local(double I) const;
  double phi(double mu) const { return phi0 - phi_slope * mu; }
};

// The paper's published fits (docs/rheology.md): names "3d-mup0.4", "3d-mup0.1",
// "2d-mup0.4", "2d-mup0.1" (with or without the "kim-kamrin-2020/" prefix).
std::vector<std::string> builtin_rheology_names();
Rheology builtin_rheology(const std::string& name);  // throws InputError on an unknown name

// rheology.json: {"rheology": {"name", "dimension", "mu_p", "p", "f": {a, alpha,
// b, beta}, "mu_loc": {...}, "phi": {"phi0", "a"}}, ...}; other top-level keys
// (errors, data used) are ignored here.
Rheology load_rheology_json(const std::string& path);
std::string rheology_to_json(const Rheology& r);

}  // namespace gr::fit
