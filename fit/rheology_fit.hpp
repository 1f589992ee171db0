#pragma once
// The whole rheology analysis of one family of runs (docs/rheology.md): the
// collapse and its exponent p, f(I) at that p, mu_loc(I) from the simple-shear
// runs, Theta_loc(I), phi(mu) over its range, the fluidity g~ = I/(mu
// sqrt(3 Theta)), and the local slopes of f in the three regimes of Eq. 3.
#include <array>
#include <optional>
#include <string>

#include "fit/collapse.hpp"
#include "fit/fields_input.hpp"
#include "fit/local_rheology_fit.hpp"
#include "fit/rheology.hpp"

namespace gr::fit {

struct RheologyFitReport {
  std::string family;
  int dimension = 3;
  double mu_p = 0;
  FieldsInput data;
  CollapseResult collapse;
  LocalRheologyFit local;                // mu_loc(I), from simple_shear / lees_edwards runs alone
  std::optional<FitResult> phi_of_mu;
  double phi_threshold = 0;              // phi(mu) fitted where phi > this (paper: 0.5 3D, 0.78 2D)
  std::size_t phi_points = 0;
  std::array<double, 3> regime_slopes{}; // d ln f / d ln I over [1e-4, 10^-2.5], [10^-2.5, 0.1], [0.1, 1]
  Rheology rheology;                     // the assembled law
};

RheologyFitReport fit_rheology(const FieldsInput& family_data, const std::string& family,
                               const CollapseOptions& options);

// rheology.json: the law (readable by load_rheology_json), every parameter with
// its error and covariance, the collapse profiles, and the list of data used.
std::string report_to_json(const RheologyFitReport& report);

// A CSV of every point used (run, geometry, I, mu, Theta, phi, errors,
// mu Theta^p, g~), for the figures.
std::string points_csv(const RheologyFitReport& report);

}  // namespace gr::fit
