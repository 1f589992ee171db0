// fit: from coarse-grained fields of many runs, the rheology of one family:
// p, f(I), mu_loc(I), phi(mu), with errors, into rheology.json (+ a points CSV
// for the figures, workflow/plot_rheology.py). A thin shell over fit/.
#include <fmt/core.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/atomic_file.hpp"
#include "common/command_line.hpp"
#include "common/errors.hpp"
#include "common/program_main.hpp"
#include "fit/rheology_fit.hpp"

namespace {

void write_text(const std::string& path, const std::string& text) {
  gr::PartialFile partial(path);  // removes the .part unless committed
  {
    std::ofstream o(partial.part());
    if (!o) throw gr::IoError(path + ": cannot create " + partial.part() + ": " + gr::errno_text(errno));
    o << text;
    gr::close_checked(o, path);
  }
  partial.commit();
}

int run(int argc, char** argv) {
  CLI::App app{"fit: the power-law rheology mu Theta^p = f(I) of one family of runs, with errors"};
  std::vector<std::string> inputs;
  std::string family, output = "rheology.json";
  gr::fit::CollapseOptions o;
  app.add_option("fields", inputs, "run files of dem-run or fields files of cg");
  app.add_option("--family", family, "which runs: DIMd-mupMU, e.g. 3d-mup0.4");
  app.add_option("-o,--output", output, "rheology JSON (a .points.csv is written beside it)");
  app.add_option("--p-max", o.p_max, "largest exponent scanned")->check(gr::kFinite);
  app.add_option("--p-step", o.p_step, "exponent grid step")->check(gr::kFinite)->check(CLI::PositiveNumber);
  app.add_option("--bootstrap", o.bootstrap, "bootstrap resamples of whole runs (fit-free minimum)");
  app.add_option("--bootstrap-fits", o.bootstrap_fits, "of those, how many also refit f(I) at every p");
  app.add_option("--seed", o.seed, "seed of the bootstrap resampling");
  std::string weights = "points";
  app.add_option("--chi2-weights", weights,
                 "how the chi^2 of f weighs the runs: points (each point by its error, default) or runs (each run "
                 "alike, whatever its number of planes); docs/rheology.md")
      ->check(CLI::IsMember({"points", "runs"}));
  std::string errors = "y";
  app.add_option("--chi2-errors", errors,
                 "which errors the chi^2 of f uses: y (of mu Theta^p alone, default) or xy (also the error of I, "
                 "through f's slope: effective variance); docs/rheology.md")
      ->check(CLI::IsMember({"y", "xy"}));
  std::string theta = "Theta";
  app.add_option("--theta", theta,
                 "which temperature: Theta (the paper's, default), Theta_centre (about the mean flow at each "
                 "particle's centre) or Theta_collective (that plus the plane velocity's variance); docs/rheology.md")
      ->check(CLI::IsMember(gr::fit::theta_dataset_names()));
  double max_i_error = 0;
  app.add_option("--max-I-error", max_i_error,
                 "leave out points whose I standard error exceeds this fraction of I (default 0: none; not a cut "
                 "of the paper, a diagnostic for unresolved shear rates; docs/rheology.md)")
      ->check(gr::kFinite)
      ->check(CLI::NonNegativeNumber);
  std::vector<double> i_range;
  app.add_option("--I-range", i_range,
                 "MIN MAX: leave out points whose I lies outside [MIN, MAX] (default: none; a diagnostic, e.g. for "
                 "where the geometries overlap in I; docs/rheology.md)")
      ->expected(2)
      ->check(gr::kFinite)
      ->check(CLI::NonNegativeNumber);
  if (const auto code = gr::parse_command_line(app, "fit", argc, argv)) return *code;
  if (!i_range.empty() && !(i_range[0] < i_range[1]))
    throw gr::InputError("fit", 0, "--I-range", "MIN must be below MAX");
  o.chi2_weights = weights == "runs" ? gr::fit::Chi2Weights::Runs : gr::fit::Chi2Weights::Points;
  o.chi2_errors = errors == "xy" ? gr::fit::Chi2Errors::EffectiveVariance : gr::fit::Chi2Errors::Y;
  if (inputs.empty() || family.empty()) throw gr::InputError("fit", 0, "", "needs fields files and --family (see --help)");
  gr::require_output_directory(output);  // before minutes of fitting, not after
  int dim = 0;
  double mu_p = 0;
  gr::fit::parse_family(family, &dim, &mu_p);
  gr::fit::FieldsInput all;
  all.theta_dataset = theta;
  all.max_relative_I_error = max_i_error;
  if (!i_range.empty()) {
    all.I_min = i_range[0];
    all.I_max = i_range[1];
  }
  for (const auto& f : inputs) {
    if (!std::filesystem::exists(f)) throw gr::InputError(f, 0, "input", "no such file");
    gr::fit::read_fields_file(f, all);
  }
  const gr::fit::FieldsInput fam = gr::fit::select_family(all, dim, mu_p);
  const gr::fit::RheologyFitReport rep = gr::fit::fit_rheology(fam, family, o);
  write_text(output, gr::fit::report_to_json(rep));
  const std::string csv = std::filesystem::path(output).replace_extension(".points.csv").string();
  write_text(csv, gr::fit::points_csv(rep));
  const auto& c = rep.collapse;
  fmt::print("family {}: {} runs, {} points, temperature {}\n", family, fam.runs.size(), fam.points.size(),
             fam.theta_dataset);
  for (const auto& s : fam.skipped) fmt::print("skipped: {}\n", s);
  fmt::print("p (min chi2/dof of f)   = {:.4f} +- {:.4f}  (weights: {}, errors: {})\n", c.p_best_fit,
             c.p_best_fit_err, gr::fit::chi2_weights_name(c.chi2_weights), gr::fit::chi2_errors_name(c.chi2_errors));
  fmt::print("p (fit-free, B&S 2001)  = {:.4f} +- {:.4f}  quality {:.4g}\n", c.p_best_free, c.p_best_free_err,
             c.quality_mu_rescaled);
  if (c.minimum_at_edge) fmt::print("WARNING: a collapse minimum lies on the edge of the scanned p range: p is not determined\n");
  fmt::print("rescaled I instead: q   = {:.4f} +- {:.4f}  quality {:.4g}\n", c.q_best_free, c.q_best_free_err,
             c.quality_i_rescaled);
  const auto& f = c.master_curve;
  fmt::print("f(I) = ({:.3g}+-{:.2g}) I^({:.3g}+-{:.2g}) + ({:.3g}+-{:.2g}) I^({:.3g}+-{:.2g}),  chi2/dof {:.3g}\n",
             f.params[0], f.errors[0], f.params[1], f.errors[1], f.params[2], f.errors[2], f.params[3], f.errors[3],
             f.chi2_per_dof);
  const auto& loc = rep.local;
  if (loc.fit) {
    std::string params;
    for (std::size_t k = 0; k < loc.parameter_names.size(); ++k)
      params += fmt::format("{}{} = {:.3g}+-{:.2g}", k ? ", " : "", loc.parameter_names[k], loc.fit->params[k],
                            loc.fit->errors[k]);
    fmt::print("{} from {} simple-shear runs at {} shear rates: {},  chi2/dof {:.3g}\n", loc.form, loc.runs,
               loc.shear_rates, params, loc.fit->chi2_per_dof);
  }
  if (!loc.note.empty()) fmt::print("mu_loc: {}\n", loc.note);
  fmt::print("rheology: {}\npoints: {}\n", output, csv);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return gr::program_main("fit", run, argc, argv); }
