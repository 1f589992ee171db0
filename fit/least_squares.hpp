#pragma once
// Weighted nonlinear least squares for curve fits y(x; params), on GSL's
// multifit_nlinear (trust region, Levenberg-Marquardt with optional geodesic
// acceleration, Transtrum & Sethna 2012). Returns the parameters, their
// covariance (J^T W J)^-1 with W = 1/sigma^2, and chi^2 per degree of
// freedom. Several starting guesses can be tried; the best converged fit is
// kept and every failure is reported, never silently dropped.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace gr::fit {

struct CurveModel {
  std::string name;
  std::vector<std::string> parameter_names;
  std::function<double(double x, const std::vector<double>& p)> value;
  // d value / d p_k for every k, written to grad[0..n_params).
  std::function<void(double x, const std::vector<double>& p, double* grad)> gradient;
  std::size_t n_params() const { return parameter_names.size(); }
};

struct FitData {
  std::vector<double> x, y, sigma;  // sigma: standard errors (> 0)
};

struct FitOptions {
  std::size_t max_iterations = 1000;
  double xtol = 1e-10, gtol = 1e-10, ftol = 0.0;
  // Off by default: on the master curve, plain LM reached the optimum from
  // more poor starts (91% against 74% of a 1296-start grid, tests/fit).
  bool geodesic_acceleration = false;
};

struct FitResult {
  std::vector<double> params;
  std::vector<double> errors;      // sqrt of the covariance diagonal
  std::vector<double> covariance;  // row-major n_params x n_params
  double chi2 = 0;
  std::size_t dof = 0;
  double chi2_per_dof = 0;
  std::size_t iterations = 0;
  bool converged = false;
  std::string message;             // GSL's reason when not converged
};

// Throws gr::InputError for degenerate input: fewer points than parameters,
// non-finite values, non-positive sigma, or no spread in x.
void validate_fit_data(const FitData& data, std::size_t n_params, const std::string& what);

FitResult fit_curve(const CurveModel& model, const FitData& data, const std::vector<double>& start,
                    const FitOptions& options = {});

struct MultiStartFit {
  FitResult best;
  std::size_t starts = 0, converged = 0;
  std::vector<std::string> failures;  // one line per start that did not converge
};

// Tries every start; throws gr::InputError naming the failures if none converged.
MultiStartFit fit_curve_multistart(const CurveModel& model, const FitData& data,
                                   const std::vector<std::vector<double>>& starts, const FitOptions& options = {});

}  // namespace gr::fit
