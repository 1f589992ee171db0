#include "fit/collapse.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/errors.hpp"
#include "common/rng.hpp"
#include "fit/curve_models.hpp"

namespace gr::fit {
namespace {

std::vector<double> grid_of(double lo, double hi, double step) {
  std::vector<double> g;
  const auto n = static_cast<std::size_t>(std::floor((hi - lo) / step + 0.5));
  for (std::size_t k = 0; k <= n; ++k) g.push_back(lo + step * static_cast<double>(k));
  return g;
}

// Refines the minimum of samples on a grid with the parabola through the
// lowest point and its neighbours.
double parabolic_minimum(const std::vector<double>& x, const std::vector<double>& y) {
  std::size_t k = 0;
  for (std::size_t i = 1; i < y.size(); ++i)
    if (y[i] < y[k]) k = i;
  if (k == 0 || k + 1 >= y.size()) return x[k];
  const double y0 = y[k - 1], y1 = y[k], y2 = y[k + 1], h = x[k + 1] - x[k];
  const double denom = y0 - 2 * y1 + y2;
  if (!(denom > 0)) return x[k];
  return x[k] + 0.5 * h * (y0 - y2) / denom;
}

// chi^2/dof of f(I) at p. `previous` (the best parameters at the neighbouring
// p, if any) is tried as one more start, so that the profile follows one
// branch of solutions instead of jumping between local minima.
// Under Chi2Errors::EffectiveVariance the errors depend on f: after the fit
// with the y errors, the errors are recomputed from the fitted slope and f
// refitted from there, until chi^2/dof changes by less than 1e-6 of itself
// (a few refits; at most kEffectiveVarianceRefits).
constexpr int kEffectiveVarianceRefits = 8;

double chi2_at(const std::vector<RheologyPoint>& pts, double p, const CollapseOptions& o, std::string* failure,
               FitResult* out = nullptr, std::vector<double>* previous = nullptr) {
  const FitData d = collapsed_data(pts, p, o.min_relative_error, o.chi2_weights);
  try {
    std::vector<std::vector<double>> starts = master_curve_starts();
    if (previous && !previous->empty()) starts.push_back(*previous);
    MultiStartFit m = fit_curve_multistart(master_curve_model(), d, starts);
    if (o.chi2_errors == Chi2Errors::EffectiveVariance) {
      double last = m.best.chi2_per_dof;
      for (int k = 0; k < kEffectiveVarianceRefits; ++k) {
        const FitData dk = collapsed_data(pts, p, o.min_relative_error, o.chi2_weights, &m.best.params);
        // From the last optimum, and from the usual starts as well: started at
        // (nearly) its optimum, GSL's trust region can reject every step and
        // stop at its iteration limit without converging.
        std::vector<std::vector<double>> refit_starts = master_curve_starts();
        refit_starts.insert(refit_starts.begin(), m.best.params);
        m = fit_curve_multistart(master_curve_model(), dk, refit_starts);
        const bool settled = std::fabs(m.best.chi2_per_dof - last) <= 1e-6 * last;
        last = m.best.chi2_per_dof;
        if (settled) break;
      }
    }
    if (previous) *previous = m.best.params;
    if (out) *out = m.best;
    return m.best.chi2_per_dof;
  } catch (const InputError& e) {
    if (failure) *failure = e.what();
    return -1.0;
  }
}

// A bootstrap sample: as many runs as there are, drawn with replacement.
std::vector<RheologyPoint> resample_runs(const std::vector<RheologyPoint>& pts, Rng& rng) {
  std::map<std::size_t, std::vector<const RheologyPoint*>> by_run;
  for (const auto& p : pts) by_run[p.run].push_back(&p);
  std::vector<std::size_t> ids;
  for (const auto& [id, v] : by_run) ids.push_back(id);
  std::vector<RheologyPoint> out;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const std::size_t pick = ids[std::min(ids.size() - 1, static_cast<std::size_t>(rng.uniform() * ids.size()))];
    for (const RheologyPoint* p : by_run[pick]) {
      RheologyPoint q = *p;
      q.run = k;  // a run drawn twice counts as two curves
      out.push_back(q);
    }
  }
  return out;
}

double stddev(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  double m = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

const char* chi2_weights_name(Chi2Weights w) { return w == Chi2Weights::Runs ? "runs" : "points"; }

const char* chi2_errors_name(Chi2Errors e) { return e == Chi2Errors::EffectiveVariance ? "xy" : "y"; }

double master_curve_slope(double I, const std::vector<double>& f) {
  return f[0] * f[1] * std::pow(I, f[1] - 1.0) + f[2] * f[3] * std::pow(I, f[3] - 1.0);
}

FitData collapsed_data(const std::vector<RheologyPoint>& pts, double p, double min_rel, Chi2Weights weights,
                       const std::vector<double>* f_params) {
  FitData d;
  std::map<std::size_t, std::size_t> per_run;
  for (const auto& q : pts) ++per_run[q.run];
  const double points_per_run = static_cast<double>(pts.size()) / static_cast<double>(std::max<std::size_t>(1, per_run.size()));
  for (const auto& q : pts) {
    const double tp = std::pow(q.theta, p);
    const double y = q.mu * tp;
    // Error propagation of y = mu Theta^p (mu and Theta errors taken as independent).
    const double e_mu = tp * q.mu_err, e_th = q.mu * p * std::pow(q.theta, p - 1.0) * q.theta_err;
    double e = std::max(std::sqrt(e_mu * e_mu + e_th * e_th), min_rel * std::fabs(y));
    if (f_params) e = std::hypot(e, master_curve_slope(q.I, *f_params) * q.I_err);
    if (weights == Chi2Weights::Runs) e *= std::sqrt(static_cast<double>(per_run[q.run]) / points_per_run);
    d.x.push_back(q.I);
    d.y.push_back(y);
    d.sigma.push_back(e);
  }
  return d;
}

double bhattacharjee_seno(const std::vector<RheologyPoint>& pts, const std::vector<double>& x,
                          const std::vector<double>& y) {
  // Curves in log-log, sorted by x.
  std::map<std::size_t, std::vector<std::pair<double, double>>> curves;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (x[i] > 0 && y[i] > 0) curves[pts[i].run].emplace_back(std::log(x[i]), std::log(y[i]));
  }
  for (auto& [id, c] : curves) std::sort(c.begin(), c.end());
  double sum = 0;
  std::size_t n = 0;
  for (const auto& [ref_id, ref] : curves) {
    if (ref.size() < 2) continue;
    const double lo = ref.front().first, hi = ref.back().first;
    for (const auto& [id, c] : curves) {
      if (id == ref_id) continue;
      for (const auto& [lx, ly] : c) {
        if (lx < lo || lx > hi) continue;
        const auto it = std::lower_bound(ref.begin(), ref.end(), std::make_pair(lx, -1e300));
        const auto b = (it == ref.end()) ? ref.end() - 1 : (it == ref.begin() ? it + 1 : it);
        const auto a = b - 1;
        const double t = b->first > a->first ? (lx - a->first) / (b->first - a->first) : 0.0;
        const double e = a->second + t * (b->second - a->second);
        sum += std::fabs(ly - e);
        ++n;
      }
    }
  }
  return n > 0 ? sum / static_cast<double>(n) : 1e300;
}

std::vector<std::vector<double>> master_curve_starts() {
  return {{0.2, 0.25, 0.3, 0.7}, {0.3, 0.1, 0.5, 1.0}, {0.1, 0.3, 0.2, 0.5},
          {0.35, 0.05, 0.3, 0.8}, {0.2, 0.2, 1.0, 1.5}, {0.5, 0.5, 0.1, 0.1}};
}

namespace {

// The runs that actually have points: a run whose points were all cut does
// not make a collapse. Checks the input and returns their number.
std::size_t checked_run_count(const std::vector<RheologyPoint>& pts) {
  std::vector<std::size_t> ids;
  for (const auto& q : pts) ids.push_back(q.run);
  std::sort(ids.begin(), ids.end());
  const std::size_t runs = static_cast<std::size_t>(std::unique(ids.begin(), ids.end()) - ids.begin());
  if (runs < 2) throw InputError("collapse: a collapse needs at least two runs (got " + std::to_string(runs) + ")");
  if (pts.size() < 8) throw InputError("collapse: only " + std::to_string(pts.size()) + " points kept");
  for (const auto& q : pts)
    if (!(q.I > 0 && q.mu > 0 && q.theta > 0) || !std::isfinite(q.I + q.mu + q.theta))
      throw InputError("collapse: every point needs finite I, mu, Theta > 0");
  return runs;
}

// mu Theta^p against I over the p grid: the fit-free measure, and with_fit
// the master curve's chi^2/dof too.
CollapseProfile mu_rescaled_profile(const std::vector<RheologyPoint>& data, const std::vector<double>& grid,
                                    const CollapseOptions& o, bool with_fit) {
  CollapseProfile prof;
  std::vector<double> I(data.size()), y(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) I[i] = data[i].I;
  std::vector<double> previous;
  for (double p : grid) {
    for (std::size_t i = 0; i < data.size(); ++i) y[i] = data[i].mu * std::pow(data[i].theta, p);
    prof.p.push_back(p);
    if (with_fit) {
      std::string failure;
      const double c = chi2_at(data, p, o, &failure, nullptr, &previous);
      if (c < 0) prof.failures.push_back("p = " + std::to_string(p) + ": " + failure);
      prof.chi2_per_dof.push_back(c < 0 ? 1e300 : c);
    }
    prof.fit_free.push_back(bhattacharjee_seno(data, I, y));
  }
  return prof;
}

// The rejected alternative: mu against I Theta^q, fit-free measure only.
CollapseProfile i_rescaled_profile(const std::vector<RheologyPoint>& data, const std::vector<double>& qgrid) {
  CollapseProfile prof;
  std::vector<double> x(data.size()), mu(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) mu[i] = data[i].mu;
  for (double q : qgrid) {
    for (std::size_t i = 0; i < data.size(); ++i) x[i] = data[i].I * std::pow(data[i].theta, q);
    prof.p.push_back(q);
    prof.fit_free.push_back(bhattacharjee_seno(data, x, mu));
  }
  return prof;
}

bool minimum_at_edge(const std::vector<double>& y) {
  const auto k = static_cast<std::size_t>(std::min_element(y.begin(), y.end()) - y.begin());
  return k == 0 || k + 1 == y.size();
}

// Bootstrap over whole runs: the spread of the minimising exponents.
void bootstrap_errors(const std::vector<RheologyPoint>& pts, const std::vector<double>& grid,
                      const std::vector<double>& qgrid, const CollapseOptions& o, CollapseResult& r) {
  Rng rng(o.seed, RngStream::CollapseBootstrap);
  std::vector<double> bp_fit, bp_free, bq_free;
  for (std::size_t b = 0; b < o.bootstrap; ++b) {
    const std::vector<RheologyPoint> sample = resample_runs(pts, rng);
    const CollapseProfile prof = mu_rescaled_profile(sample, grid, o, b < o.bootstrap_fits);
    bp_free.push_back(parabolic_minimum(grid, prof.fit_free));
    if (!prof.chi2_per_dof.empty()) bp_fit.push_back(parabolic_minimum(grid, prof.chi2_per_dof));
    bq_free.push_back(parabolic_minimum(qgrid, i_rescaled_profile(sample, qgrid).fit_free));
  }
  r.p_best_free_err = stddev(bp_free);
  r.q_best_free_err = stddev(bq_free);
  r.p_best_fit_err = bp_fit.empty() ? r.p_best_free_err : stddev(bp_fit);
}

}  // namespace

CollapseResult analyse_collapse(const std::vector<RheologyPoint>& pts, const CollapseOptions& o) {
  CollapseResult r;
  r.runs = checked_run_count(pts);
  r.points = pts.size();
  r.chi2_weights = o.chi2_weights;
  r.chi2_errors = o.chi2_errors;
  const std::vector<double> grid = grid_of(o.p_min, o.p_max, o.p_step);
  const std::vector<double> qgrid = grid_of(o.q_min, o.q_max, o.p_step);
  r.mu_rescaled = mu_rescaled_profile(pts, grid, o, true);
  r.i_rescaled = i_rescaled_profile(pts, qgrid);
  r.p_best_fit = parabolic_minimum(grid, r.mu_rescaled.chi2_per_dof);
  r.minimum_at_edge = minimum_at_edge(r.mu_rescaled.chi2_per_dof) || minimum_at_edge(r.mu_rescaled.fit_free);
  r.p_best_free = parabolic_minimum(grid, r.mu_rescaled.fit_free);
  r.q_best_free = parabolic_minimum(qgrid, r.i_rescaled.fit_free);
  r.quality_mu_rescaled = *std::min_element(r.mu_rescaled.fit_free.begin(), r.mu_rescaled.fit_free.end());
  r.quality_i_rescaled = *std::min_element(r.i_rescaled.fit_free.begin(), r.i_rescaled.fit_free.end());
  std::string failure;
  if (chi2_at(pts, r.p_best_fit, o, &failure, &r.master_curve) < 0)
    throw InputError("collapse: the master curve could not be fitted at p = " + std::to_string(r.p_best_fit) + ": " +
                     failure);
  bootstrap_errors(pts, grid, qgrid, o, r);
  return r;
}

}  // namespace gr::fit
