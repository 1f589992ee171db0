#include "fit/least_squares.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "common/errors.hpp"

namespace gr::fit {
namespace {

// GSL calls abort() on errors by default; we turn status codes into results.
struct GslErrorsOff {
  GslErrorsOff() { gsl_set_error_handler_off(); }
};
const GslErrorsOff gsl_errors_off;

struct Problem {
  const CurveModel* model;
  const FitData* data;
  std::vector<double> p, grad;
};

void load(Problem& pr, const gsl_vector* x) {
  for (std::size_t k = 0; k < pr.p.size(); ++k) pr.p[k] = gsl_vector_get(x, k);
}

// Unweighted residuals; GSL applies the weights 1/sigma^2 itself (winit).
int residuals(const gsl_vector* x, void* params, gsl_vector* f) {
  auto& pr = *static_cast<Problem*>(params);
  load(pr, x);
  for (std::size_t i = 0; i < pr.data->x.size(); ++i) {
    const double r = pr.model->value(pr.data->x[i], pr.p) - pr.data->y[i];
    if (!std::isfinite(r)) return GSL_EDOM;
    gsl_vector_set(f, i, r);
  }
  return GSL_SUCCESS;
}

int jacobian(const gsl_vector* x, void* params, gsl_matrix* J) {
  auto& pr = *static_cast<Problem*>(params);
  load(pr, x);
  for (std::size_t i = 0; i < pr.data->x.size(); ++i) {
    pr.model->gradient(pr.data->x[i], pr.p, pr.grad.data());
    for (std::size_t k = 0; k < pr.p.size(); ++k) {
      if (!std::isfinite(pr.grad[k])) return GSL_EDOM;
      gsl_matrix_set(J, i, k, pr.grad[k]);
    }
  }
  return GSL_SUCCESS;
}

struct WorkspaceFree {
  void operator()(gsl_multifit_nlinear_workspace* w) const { gsl_multifit_nlinear_free(w); }
};
struct VectorFree {
  void operator()(gsl_vector* v) const { gsl_vector_free(v); }
};
struct MatrixFree {
  void operator()(gsl_matrix* m) const { gsl_matrix_free(m); }
};

}  // namespace

void validate_fit_data(const FitData& d, std::size_t n_params, const std::string& what) {
  const std::size_t n = d.x.size();
  if (d.y.size() != n || d.sigma.size() != n) throw InputError(what + ": x, y and sigma differ in length");
  if (n <= n_params) {
    throw InputError(what + ": " + std::to_string(n) + " points cannot determine " + std::to_string(n_params) +
                     " parameters");
  }
  double lo = d.x.empty() ? 0 : d.x[0], hi = lo;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(d.x[i]) || !std::isfinite(d.y[i]) || !std::isfinite(d.sigma[i]))
      throw InputError(what + ": point " + std::to_string(i) + " is not finite");
    if (!(d.sigma[i] > 0)) throw InputError(what + ": point " + std::to_string(i) + " has a non-positive error");
    lo = std::min(lo, d.x[i]);
    hi = std::max(hi, d.x[i]);
  }
  if (!(hi > lo)) throw InputError(what + ": every point is at the same x; the curve is undetermined");
}

FitResult fit_curve(const CurveModel& model, const FitData& data, const std::vector<double>& start,
                    const FitOptions& options) {
  const std::size_t n = data.x.size(), np = model.n_params();
  validate_fit_data(data, np, model.name);
  if (start.size() != np) throw std::invalid_argument("fit_curve: start has the wrong size");

  Problem pr{&model, &data, std::vector<double>(np), std::vector<double>(np)};
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = residuals;
  fdf.df = jacobian;
  fdf.fvv = nullptr;  // geodesic acceleration by finite differences
  fdf.n = n;
  fdf.p = np;
  fdf.params = &pr;
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  params.trs = options.geodesic_acceleration ? gsl_multifit_nlinear_trs_lmaccel : gsl_multifit_nlinear_trs_lm;
  std::unique_ptr<gsl_multifit_nlinear_workspace, WorkspaceFree> w(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, n, np));
  std::unique_ptr<gsl_vector, VectorFree> x0(gsl_vector_alloc(np)), wts(gsl_vector_alloc(n));
  for (std::size_t k = 0; k < np; ++k) gsl_vector_set(x0.get(), k, start[k]);
  for (std::size_t i = 0; i < n; ++i) gsl_vector_set(wts.get(), i, 1.0 / (data.sigma[i] * data.sigma[i]));

  FitResult r;
  r.dof = n - np;
  int status = gsl_multifit_nlinear_winit(x0.get(), wts.get(), &fdf, w.get());
  int info = 0;
  if (status == GSL_SUCCESS) {
    status = gsl_multifit_nlinear_driver(options.max_iterations, options.xtol, options.gtol, options.ftol, nullptr,
                                         nullptr, &info, w.get());
  }
  r.iterations = gsl_multifit_nlinear_niter(w.get());
  const gsl_vector* x = gsl_multifit_nlinear_position(w.get());
  r.params.resize(np);
  for (std::size_t k = 0; k < np; ++k) r.params[k] = gsl_vector_get(x, k);
  const gsl_vector* f = gsl_multifit_nlinear_residual(w.get());  // weighted residuals
  double chi = 0;
  gsl_blas_ddot(f, f, &chi);
  r.chi2 = chi;
  r.chi2_per_dof = r.dof > 0 ? chi / static_cast<double>(r.dof) : 0.0;

  std::unique_ptr<gsl_matrix, MatrixFree> cov(gsl_matrix_alloc(np, np));
  const gsl_matrix* J = gsl_multifit_nlinear_jac(w.get());
  const int cstatus = gsl_multifit_nlinear_covar(J, 0.0, cov.get());
  r.covariance.resize(np * np);
  r.errors.resize(np);
  bool finite = std::isfinite(chi);
  for (std::size_t a = 0; a < np; ++a) {
    for (std::size_t b = 0; b < np; ++b) r.covariance[a * np + b] = gsl_matrix_get(cov.get(), a, b);
    r.errors[a] = std::sqrt(std::max(0.0, r.covariance[a * np + a]));
    finite = finite && std::isfinite(r.params[a]) && std::isfinite(r.errors[a]);
  }
  // A fit on a degenerate ridge (e.g. alpha = beta in f(I)) "converges" with
  // absurd errors: the parameters are not determined, so it is a failure.
  bool determined = true;
  for (std::size_t a = 0; a < np; ++a)
    if (r.errors[a] > 1e6 * (std::fabs(r.params[a]) + 1.0)) determined = false;
  r.converged = status == GSL_SUCCESS && cstatus == GSL_SUCCESS && finite && determined;
  if (!r.converged) {
    std::ostringstream m;
    m << "did not converge after " << r.iterations << " iterations: " << gsl_strerror(status);
    if (!finite) m << " (non-finite parameters or errors)";
    else if (!determined) m << " (parameters not determined: degenerate fit)";
    r.message = m.str();
  }
  return r;
}

MultiStartFit fit_curve_multistart(const CurveModel& model, const FitData& data,
                                   const std::vector<std::vector<double>>& starts, const FitOptions& options) {
  MultiStartFit out;
  validate_fit_data(data, model.n_params(), model.name);
  bool have = false;
  for (const auto& s : starts) {
    ++out.starts;
    FitResult r = fit_curve(model, data, s, options);
    if (!r.converged) {
      std::ostringstream m;
      m << "start (";
      for (std::size_t k = 0; k < s.size(); ++k) m << (k ? ", " : "") << s[k];
      m << "): " << r.message;
      out.failures.push_back(m.str());
      continue;
    }
    ++out.converged;
    if (!have || r.chi2 < out.best.chi2) {
      out.best = std::move(r);
      have = true;
    }
  }
  if (!have) {
    std::string all;
    for (const auto& f : out.failures) all += "\n  " + f;
    throw InputError(model.name + ": no start converged:" + all);
  }
  return out;
}

}  // namespace gr::fit
