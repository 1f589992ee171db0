#include "fit/rheology_fit.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/errors.hpp"
#include "fit/curve_models.hpp"

namespace gr::fit {
namespace {

nlohmann::ordered_json fit_json(const FitResult& r, const std::vector<std::string>& names) {
  nlohmann::ordered_json j;
  for (std::size_t k = 0; k < names.size(); ++k) j["parameters"][names[k]] = {{"value", r.params[k]}, {"error", r.errors[k]}};
  j["covariance"] = r.covariance;
  j["chi2"] = r.chi2;
  j["dof"] = r.dof;
  j["chi2_per_dof"] = r.chi2_per_dof;
  j["iterations"] = r.iterations;
  return j;
}

}  // namespace

RheologyFitReport fit_rheology(const FieldsInput& data, const std::string& family, const CollapseOptions& options) {
  RheologyFitReport rep;
  rep.family = family;
  parse_family(family, &rep.dimension, &rep.mu_p);
  rep.data = data;
  if (data.runs.empty()) throw InputError("--family", 0, family, "no run of this family among the inputs");
  rep.collapse = analyse_collapse(data.points, options);

  Rheology& law = rep.rheology;
  law.name = "fit/" + family;
  law.dimension = rep.dimension;
  law.mu_p = rep.mu_p;
  law.p = rep.collapse.p_best_fit;
  const auto& f = rep.collapse.master_curve.params;
  law.f = {f[0], f[1], f[2], f[3]};

  // mu_loc(I) from the homogeneous (simple-shear) runs alone.
  rep.local = fit_local_rheology(data);
  law.mu_loc = rep.local.law;

  // phi(mu) = phi0 - a mu over the dense range.
  rep.phi_threshold = rep.dimension == 3 ? 0.5 : 0.78;
  FitData dense;
  for (const auto& q : data.points) {
    if (q.phi <= rep.phi_threshold) continue;
    dense.x.push_back(q.mu);
    dense.y.push_back(q.phi);
    dense.sigma.push_back(std::max(q.phi_err, 1e-4));
  }
  rep.phi_points = dense.x.size();
  try {
    rep.phi_of_mu = fit_curve(linear_phi_model(), dense, {rep.dimension == 3 ? 0.69 : 0.87, 0.25});
    law.phi0 = rep.phi_of_mu->params[0];
    law.phi_slope = rep.phi_of_mu->params[1];
  } catch (const InputError&) {
    rep.phi_of_mu.reset();
  }

  // Local slopes of f in the regimes of Eq. 3.
  const double edges[4] = {1e-4, std::pow(10.0, -2.5), 1e-1, 1.0};
  for (int r = 0; r < 3; ++r)
    rep.regime_slopes[r] = (std::log(law.f(edges[r + 1])) - std::log(law.f(edges[r]))) / std::log(edges[r + 1] / edges[r]);
  return rep;
}

std::string report_to_json(const RheologyFitReport& rep) {
  nlohmann::ordered_json j;
  j["rheology"] = nlohmann::ordered_json::parse(rheology_to_json(rep.rheology));
  const CollapseResult& c = rep.collapse;
  j["collapse"] = {
      {"p_best_chi2", {{"value", c.p_best_fit}, {"error", c.p_best_fit_err}}},
      {"chi2_weights", chi2_weights_name(c.chi2_weights)},
      {"chi2_errors", chi2_errors_name(c.chi2_errors)},
      {"p_best_fit_free", {{"value", c.p_best_free}, {"error", c.p_best_free_err}}},
      {"fit_free_measure", "Bhattacharjee & Seno, J. Phys. A 34, 6375 (2001): mean |ln y - ln E_r(I)| between runs"},
      {"uncertainty", "standard deviation of the minimising exponent over bootstrap resamples of whole runs"},
      {"quality_at_best_p", c.quality_mu_rescaled},
      {"minimum_at_edge_of_scan", c.minimum_at_edge},
      {"rescaled_I_alternative", {{"q_best", c.q_best_free}, {"q_error", c.q_best_free_err}, {"quality_at_best_q", c.quality_i_rescaled}}},
      {"profile", {{"p", c.mu_rescaled.p}, {"chi2_per_dof", c.mu_rescaled.chi2_per_dof}, {"fit_free", c.mu_rescaled.fit_free}}},
      {"profile_rescaled_I", {{"q", c.i_rescaled.p}, {"fit_free", c.i_rescaled.fit_free}}},
      {"fit_failures", c.mu_rescaled.failures},
  };
  j["f"] = fit_json(c.master_curve, master_curve_model().parameter_names);
  if (rep.local.fit) {
    j["mu_loc"] = fit_json(*rep.local.fit, rep.local.parameter_names);
    j["mu_loc"]["form"] = rep.local.form;
    j["mu_loc"]["simple_shear_runs"] = rep.local.runs;
    j["mu_loc"]["distinct_shear_rates"] = rep.local.shear_rates;
  } else {
    j["mu_loc"] = nullptr;
  }
  j["mu_loc_note"] = rep.local.note;
  if (rep.phi_of_mu) {
    j["phi_of_mu"] = fit_json(*rep.phi_of_mu, linear_phi_model().parameter_names);
    j["phi_of_mu"]["range"] = "phi > " + std::to_string(rep.phi_threshold);
  } else {
    j["phi_of_mu"] = nullptr;
  }
  j["regime_slopes"] = {{"1e-4..10^-2.5", rep.regime_slopes[0]}, {"10^-2.5..0.1", rep.regime_slopes[1]},
                        {"0.1..1", rep.regime_slopes[2]}, {"paper", {0.25, 1.0 / 3.0, 0.5}}};
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  std::vector<std::size_t> counts(rep.data.runs.size(), 0);
  for (const auto& q : rep.data.points) ++counts[q.run];
  for (std::size_t r = 0; r < rep.data.runs.size(); ++r)
    runs.push_back({{"source", rep.data.runs[r].source}, {"geometry", rep.data.runs[r].geometry}, {"points", counts[r]}});
  j["data"] = {{"family", rep.family}, {"theta_dataset", rep.data.theta_dataset}, {"max_relative_I_error", rep.data.max_relative_I_error}, {"runs", runs}, {"points", rep.data.points.size()}, {"skipped", rep.data.skipped}};
  // Recorded only when set, so that a fit without it (the golden files') is unchanged.
  if (rep.data.I_min > 0 || std::isfinite(rep.data.I_max))
    j["data"]["I_range"] = {rep.data.I_min, std::isfinite(rep.data.I_max) ? nlohmann::ordered_json(rep.data.I_max)
                                                                          : nlohmann::ordered_json(nullptr)};
  // The unit of every quantity above (docs/file-formats.md): all dimensionless.
  j["units"] = {
      {"about", "unit strings of docs/file-formats.md; every number in this file is dimensionless (\"1\"): the "
                "rheology relates the inertial number I, the friction mu, the temperature Theta = rho_s T / P and "
                "the packing fraction phi"},
      {"rheology", "1"},
      {"collapse", "1"},
      {"f", "1"},
      {"mu_loc", "1"},
      {"phi_of_mu", "1"},
      {"regime_slopes", "1"},
      {"data.points", "1"},
  };
  return j.dump(2) + "\n";
}

std::string points_csv(const RheologyFitReport& rep) {
  std::ostringstream o;
  o << "run,source,geometry,I,I_err,mu,mu_err,Theta,Theta_err,phi,phi_err,mu_Theta_p,g_tilde\n";
  // Units of the columns (docs/file-formats.md); the text columns have none.
  o << "# 1,,,1,1,1,1,1,1,1,1,1,1\n";
  o.precision(9);
  const double p = rep.rheology.p;
  auto num = [](double x) { return x == 0 ? 0.0 : x; };  // no -0 in the file
  for (const auto& q : rep.data.points) {
    const RunInfo& r = rep.data.runs[q.run];
    o << q.run << "," << r.source << "," << r.geometry << "," << num(q.I) << "," << num(q.I_err) << "," << num(q.mu)
      << "," << num(q.mu_err) << "," << num(q.theta) << "," << num(q.theta_err) << "," << num(q.phi) << ","
      << num(q.phi_err) << "," << num(q.mu * std::pow(q.theta, p)) << ","
      << num(q.I / (q.mu * std::sqrt(3.0 * q.theta))) << "\n";
  }
  return o.str();
}

}  // namespace gr::fit
