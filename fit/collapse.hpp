#pragma once
// The collapse of many runs onto one master curve (Kim & Kamrin 2020, Eq. 1):
// for a family of runs, y = mu Theta^p against I should fall on one curve f(I)
// at the right p. Two measures of collapse quality, each profiled over p:
//  - the master-curve fit: chi^2 per degree of freedom of f(I) = a I^alpha +
//    b I^beta fitted (LM) to every point of every run;
//  - fit-free: the Bhattacharjee-Seno measure (J. Phys. A 34, 6375 (2001)),
//    the mean |ln y - ln E_r(I)| of each run's points against every other run
//    r's curve E_r (linear in log-log), over the I-range where they overlap.
// The best p carries an uncertainty from resampling whole runs (bootstrap).
// The alternative the paper rejected, mu = g(I Theta^q), is scored by the
// same fit-free measure on x = I Theta^q, so the two compare.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fit/least_squares.hpp"

namespace gr::fit {

struct RheologyPoint {
  std::size_t run = 0;          // index into the run list
  double I = 0, mu = 0, theta = 0, phi = 0;
  double I_err = 0, mu_err = 0, theta_err = 0, phi_err = 0;
};

struct RunInfo {
  std::string source;    // file it came from
  std::string geometry;
  int dimension = 3;
  double mu_p = 0;
};

// How the chi^2 of f weighs the runs against each other (docs/rheology.md):
//  - Points: every point by its own error, so a run with more planes (a
//    chute: ~300 against ~140 of a simple shear) counts for more;
//  - Runs: every point's error scaled by sqrt(n_run R / N) (n_run its run's
//    points, R runs, N points), so that each run carries the weight of
//    N / R points and the total weight is unchanged. The bootstrap already
//    treats whole runs as the independent unit; this makes the fit agree.
enum class Chi2Weights { Points, Runs };
const char* chi2_weights_name(Chi2Weights w);

// Which errors the chi^2 of f uses (docs/rheology.md):
//  - Y: the error of y = mu Theta^p alone, I taken as exact;
//  - EffectiveVariance: also the error of I, carried through f's slope,
//    sigma^2 = sigma_y^2 + (f'(I) sigma_I)^2 (Orear, Am. J. Phys. 50, 912
//    (1982)), with f' from the fit itself, refitted until chi^2 settles.
//    Where a plane's shear rate is barely resolved, its I is uncertain by
//    20-50% while y is known to 1-3%; under Y such points weigh as if their
//    I were exact.
enum class Chi2Errors { Y, EffectiveVariance };
const char* chi2_errors_name(Chi2Errors e);

struct CollapseOptions {
  // p is scanned past 0 so that a minimum at p = 0 (no Theta dependence) is
  // located, not pinned to the edge of the scan.
  double p_min = -0.1, p_max = 0.4, p_step = 0.005;
  double q_min = -1.0, q_max = 1.0;   // the rescaled-I alternative may need either sign
  std::size_t bootstrap = 200;        // resamples for the fit-free minimum
  std::size_t bootstrap_fits = 30;    // of which the first this many also refit f(I) at every p
  std::uint64_t seed = 1;
  double min_relative_error = 0.01;  // floor on the relative error of y (numerical noise in the inputs)
  Chi2Weights chi2_weights = Chi2Weights::Points;
  Chi2Errors chi2_errors = Chi2Errors::Y;
};

struct CollapseProfile {
  std::vector<double> p;
  std::vector<double> chi2_per_dof;   // master-curve fit (NaN-free: failed fits are skipped and listed)
  std::vector<double> fit_free;       // Bhattacharjee-Seno measure
  std::vector<std::string> failures;
};

struct CollapseResult {
  CollapseProfile mu_rescaled;        // mu Theta^p vs I
  CollapseProfile i_rescaled;         // mu vs I Theta^q (fit-free measure only)
  double p_best_fit = 0, p_best_fit_err = 0;      // minimum of chi^2/dof, bootstrap error
  double p_best_free = 0, p_best_free_err = 0;    // minimum of the fit-free measure
  double q_best_free = 0, q_best_free_err = 0;    // the rejected alternative
  double quality_mu_rescaled = 0, quality_i_rescaled = 0;  // fit-free measure at the minima
  FitResult master_curve;             // f(I) at p_best_fit
  bool minimum_at_edge = false;       // a minimum on the edge of the scan: p is not determined there
  Chi2Weights chi2_weights = Chi2Weights::Points;  // the weighting the chi^2 profile used
  Chi2Errors chi2_errors = Chi2Errors::Y;          // and its errors
  std::size_t points = 0, runs = 0;
};

// Data for the master-curve fit at exponent p: x = I, y = mu Theta^p. With
// f_params (a, alpha, b, beta), each sigma also carries the I error through
// f's slope there (Chi2Errors::EffectiveVariance).
FitData collapsed_data(const std::vector<RheologyPoint>& pts, double p, double min_relative_error,
                       Chi2Weights weights = Chi2Weights::Points, const std::vector<double>* f_params = nullptr);

// f'(I) of f = a I^alpha + b I^beta.
double master_curve_slope(double I, const std::vector<double>& f_params);

// The fit-free measure for curves (x, y) grouped by run; smaller is better.
double bhattacharjee_seno(const std::vector<RheologyPoint>& pts, const std::vector<double>& x,
                          const std::vector<double>& y);

// Starting guesses for f(I) spread over plausible shapes.
std::vector<std::vector<double>> master_curve_starts();

// The runs are those the points name (a run whose points were all cut does not count).
CollapseResult analyse_collapse(const std::vector<RheologyPoint>& pts, const CollapseOptions& options = {});

}  // namespace gr::fit
