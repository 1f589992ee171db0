#include "fit/local_rheology_fit.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/errors.hpp"
#include "fit/curve_models.hpp"

namespace gr::fit {

namespace {

// Distinct shear rates among the runs' median I: sorted, a new one wherever
// the ratio to the previous cluster's first run reaches kSameShearRate.
std::size_t distinct_shear_rates(const std::map<std::size_t, std::vector<double>>& I_of_run) {
  std::vector<double> medians;
  for (auto [run, I] : I_of_run) {
    std::nth_element(I.begin(), I.begin() + static_cast<std::ptrdiff_t>(I.size() / 2), I.end());
    medians.push_back(I[I.size() / 2]);
  }
  std::sort(medians.begin(), medians.end());
  std::size_t n = 0;
  double first = 0;
  for (double m : medians) {
    if (n == 0 || m >= kSameShearRate * first) {
      ++n;
      first = m;
    }
  }
  return n;
}

}  // namespace

LocalRheologyFit fit_local_rheology(const FieldsInput& data) {
  LocalRheologyFit out;
  FitData local;
  std::map<std::size_t, std::vector<double>> I_of_run;
  for (const auto& q : data.points) {
    const std::string& g = data.runs[q.run].geometry;
    if (g != "simple_shear" && g != "lees_edwards") continue;
    I_of_run[q.run].push_back(q.I);
    local.x.push_back(q.I);
    local.y.push_back(q.mu);
    local.sigma.push_back(std::max(q.mu_err, 1e-3 * q.mu));
  }
  out.runs = I_of_run.size();
  out.shear_rates = distinct_shear_rates(I_of_run);
  if (out.shear_rates < kRatesForPowerLocalForm || local.x.size() <= 5) {
    out.note = std::to_string(out.runs) + " simple-shear run(s) at " + std::to_string(out.shear_rates) +
               " distinct shear rate(s), " + std::to_string(local.x.size()) + " points: mu_loc(I) needs at least " +
               std::to_string(kRatesForPowerLocalForm) + " shear rates; not fitted";
    return out;
  }
  const bool full = out.shear_rates >= kRatesForFullLocalForm;
  const CurveModel model = full ? mu_local_model() : mu_local_power_model();
  out.form = model.name;
  out.parameter_names = model.parameter_names;
  // Starts: the paper's 3D law and shapes around it (full form), or rises
  // from mu_s of 0.2-0.4 with exponents 0.5-1 (power form).
  const std::vector<std::vector<double>> starts =
      full ? std::vector<std::vector<double>>{{0.35, 0.36, 0.88, 0.42, 0.25},
                                              {0.3, 0.5, 1.0, 0.1, 0.5},
                                              {0.25, 0.3, 0.5, 0.0, 1.0},
                                              {0.4, 1.0, 1.0, 0.5, 0.1}}
           : std::vector<std::vector<double>>{{0.35, 0.36, 0.88}, {0.25, 0.7, 0.75}, {0.2, 1.0, 1.0}, {0.4, 0.3, 0.5}};
  try {
    const MultiStartFit m = fit_curve_multistart(model, local, starts);
    out.fit = m.best;
    const auto& p = m.best.params;
    out.law = full ? LocalRheology{p[0], p[1], p[2], p[3], p[4]} : LocalRheology{p[0], p[1], p[2], 0.0, 1.0};
    if (!m.failures.empty()) out.note = std::to_string(m.failures.size()) + " of the starts did not converge";
  } catch (const InputError& e) {
    out.note = e.what();
  }
  return out;
}

}  // namespace gr::fit
