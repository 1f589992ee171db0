// fv-planar: the algebraic prediction of a planar DEM flow (docs/continuum.md,
// last paragraph). Reads the coarse-grained planar profiles of a dem-run run
// file or a cg fields file (/fields/planar in both), turns P, sigma_xz and
// Theta into I(z) under mu Theta^p = f(I) and under mu_loc(I), integrates the
// shear rate into v(z) and compares with the DEM's <v_x>(z) over the uncut
// planes. A thin shell over continuum/planar_predictor.
#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "coarsegrain/fields_checks.hpp"
#include "common/file_seal.hpp"
#include "coarsegrain/fields_file.hpp"
#include "coarsegrain/planar_profiles.hpp"
#include "common/atomic_file.hpp"
#include "common/command_line.hpp"
#include "common/errors.hpp"
#include "common/hdf5_file.hpp"
#include "common/program_main.hpp"
#include "common/version.hpp"
#include "continuum/planar_predictor.hpp"

namespace {

namespace gc = gr::continuum;

std::string string_attr(gr::h5::Location obj, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (gr::h5::has_attribute(obj, n)) return gr::h5::read_string_attribute(obj, n);
  return "";
}

// A dataset with its unit and description. A NaN is written only where
// nan_means says what it stands for; any other non-finite value is a bug.
void put(gr::h5::Location root, const std::string& name, const std::vector<double>& data, const std::string& unit,
         const std::string& description, const std::string& nan_means = "") {
  for (double x : data)
    if (!std::isfinite(x) && (nan_means.empty() || !std::isnan(x)))
      throw std::logic_error("fv-planar: non-finite value in " + name);  // never written
  gr::h5::write_array(root, name, data, {data.size()});
  const gr::h5::Handle d = gr::h5::open_dataset(root, name);
  gr::h5::write_attribute(d.id(), "unit", unit);
  gr::h5::write_attribute(d.id(), "description", description);
  if (!nan_means.empty()) gr::h5::write_attribute(d.id(), "nan_means", nan_means);
}

void put_flags(gr::h5::Location root, const std::string& name, const std::vector<std::uint8_t>& data,
               const std::string& description) {
  gr::h5::write_array(root, name, data, {data.size()});
  const gr::h5::Handle d = gr::h5::open_dataset(root, name);
  gr::h5::write_attribute(d.id(), "unit", std::string("1"));
  gr::h5::write_attribute(d.id(), "description", description);
}

// The DEM profiles are copied as read: NaN (if the fields file has any) stays NaN.
const char* kDemNanMeans = "NaN in the source fields file (see that dataset's nan_means there): copied as read";

const char* kStatusDoc =
    "per plane: 0 flowing, 1 no stress (P <= 0 or Theta <= 0: gamma_dot = 0), 2 below the law's range (no flow: "
    "gamma_dot = 0), 3 above the law's range (no steady state at this stress: gamma_dot set to 0)";

void write_law(gr::h5::Location root, const std::string& tag, const std::string& law, const gc::LawPrediction& p) {
  put(root, "v_" + tag, p.v, "d t0-1", "predicted <v_x> under " + law + ", v = v_dem at the anchor plane");
  put(root, "I_" + tag, p.I, "1", "inertial number from " + law + " (0 where the plane does not flow)");
  put(root, "gamma_dot_" + tag, p.gamma_dot, "t0-1", "predicted dv_x/dz under " + law + ", signed like sigma_xz");
  put_flags(root, "status_" + tag, p.status, kStatusDoc);
  gr::h5::write_attribute(root, tag + "_relative_l2_error", p.relative_l2_error);
  gr::h5::write_attribute(root, tag + "_planes_below_range", static_cast<long long>(p.below_range));
  gr::h5::write_attribute(root, tag + "_planes_above_range", static_cast<long long>(p.above_range));
  gr::h5::write_attribute(root, tag + "_planes_above_range_uncut", static_cast<long long>(p.above_range_uncut));
}

// One row per plane: a header of column names, then a `#` line of their units.
void write_csv(const std::string& path, const std::vector<double>& z, const gr::coarsegrain::PlanarProfiles& prof,
               const gc::PlanarPrediction& pr) {
  gr::PartialFile partial(path);  // removes the .part unless committed
  {
    std::ofstream o(partial.part());
    if (!o) throw gr::IoError(path + ": cannot create " + partial.part() + ": " + gr::errno_text(errno));
    const bool loc = pr.local.available;
    o << "z,v_dem,v_dem_error,v_theta" << (loc ? ",v_local" : "") << ",I_theta" << (loc ? ",I_local" : "")
      << ",gamma_dot_theta" << (loc ? ",gamma_dot_local" : "") << ",status_theta" << (loc ? ",status_local" : "")
      << ",cut\n";
    o << "# d,d t0-1,d t0-1,d t0-1" << (loc ? ",d t0-1" : "") << ",1" << (loc ? ",1" : "") << ",t0-1"
      << (loc ? ",t0-1" : "") << ",1" << (loc ? ",1" : "") << ",1\n";
    const auto& v = prof.field("vx");
    auto num = [](const char* format, double x) {  // no -0 in the file
      const double y = x == 0 ? 0.0 : x;
      return fmt::vformat(format, fmt::make_format_args(y));
    };
    for (std::size_t k = 0; k < z.size(); ++k) {
      o << num("{:.6g}", z[k]) << num(",{:.9g}", v.value[k]) << num(",{:.3g}", v.error[k])
        << num(",{:.9g}", pr.theta.v[k]);
      if (loc) o << num(",{:.9g}", pr.local.v[k]);
      o << num(",{:.9g}", pr.theta.I[k]);
      if (loc) o << num(",{:.9g}", pr.local.I[k]);
      o << num(",{:.9g}", pr.theta.gamma_dot[k]);
      if (loc) o << num(",{:.9g}", pr.local.gamma_dot[k]);
      o << "," << static_cast<int>(pr.theta.status[k]);
      if (loc) o << "," << static_cast<int>(pr.local.status[k]);
      o << "," << static_cast<int>(prof.cut[k]) << "\n";
    }
    gr::close_checked(o, path);
  }
  partial.commit();
}

struct PlanarArguments {
  std::string input, rheology_file, builtin, output = "planar.h5", csv;
  double anchor_z = std::nan("");
};

// What fv-planar takes from the fields file: the run's dimension and mu_p,
// its planar profiles and the version of the program that wrote it.
struct PlanarSource {
  int dimension = 0;
  double mu_p = 0;
  gr::coarsegrain::PlanarProfiles profiles;
  std::string version;
};

const std::string kGroup = gr::coarsegrain::kPlanarGroup;

PlanarSource read_source(const std::string& input) {
  gr::verify_seal(input, "fields file");  // before HDF5 parses a byte of it
  gr::h5::File in(input, gr::h5::Mode::ReadOnly);  // IoError (exit 4) when missing or not HDF5
  const gr::h5::Location root = in.id();
  gr::coarsegrain::check_fields_file(root);  // format, shapes, finite values (exit 4 when damaged)
  const gr::CaseInfo run_case = gr::coarsegrain::read_case_info(root);  // the run's dimension and mu_p
  PlanarSource src;
  src.dimension = run_case.dimension;
  src.mu_p = run_case.mu_p;
  if (!gr::coarsegrain::has_planar_fields(root))
    throw gr::InputError(input, 0, "", "no planar profiles (/" + kGroup + "): fv-planar needs a planar flow");
  if (gr::h5::exists(root, "run")) {
    const gr::h5::Handle g = gr::h5::open_group(root, "run");
    if (gr::h5::has_attribute(g.id(), "finished") && gr::h5::read_integer_attribute(g.id(), "finished") == 0)
      fmt::print(stderr, "fv-planar: warning: {}: the run has not finished: its fields are partial averages\n", input);
  }
  src.profiles = gr::coarsegrain::read_planar_profiles(root, kGroup);
  src.version = string_attr(root, {"version"});
  in.close();
  return src;
}

// --rheology, --builtin, or the paper's fit of the run's dimension and mu_p.
gr::fit::Rheology choose_rheology(PlanarArguments& a, const PlanarSource& src) {
  if (a.builtin.empty() && a.rheology_file.empty()) a.builtin = fmt::format("{}d-mup{:g}", src.dimension, src.mu_p);
  gr::fit::Rheology rheology =
      a.rheology_file.empty() ? gr::fit::builtin_rheology(a.builtin) : gr::fit::load_rheology_json(a.rheology_file);
  if (rheology.dimension != src.dimension)
    throw gr::InputError(a.rheology_file.empty() ? "--builtin" : a.rheology_file, 0, rheology.name,
                         fmt::format("a {}D rheology for a {}D run", rheology.dimension, src.dimension));
  return rheology;
}

// The predictor's input, checked: profiles of one length, at least two
// increasing planes, and at least one uncut plane to compare with.
gc::PlanarInput planar_input(const std::string& input, const PlanarSource& src) {
  const gr::coarsegrain::PlanarProfiles& prof = src.profiles;
  gc::PlanarInput pin;
  pin.dimension = src.dimension;
  pin.z = prof.z;
  pin.P = prof.field("P").value;
  pin.sigma_xz = prof.field("sigma_xz").value;  // signed: its sign is that of d<v_x>/dz
  pin.theta = prof.field("Theta").value;
  pin.v_dem = prof.field("vx").value;
  pin.cut = prof.cut;
  const std::size_t n = pin.z.size();
  for (const auto* v : {&pin.P, &pin.sigma_xz, &pin.theta, &pin.v_dem})
    if (v->size() != n) throw gr::InputError(input, 0, kGroup, "profiles of different lengths");
  if (pin.cut.size() != n) throw gr::InputError(input, 0, kGroup + "/cut", "length differs from z");
  if (n < 2) throw gr::InputError(input, 0, kGroup, "fewer than two planes");
  for (std::size_t k = 1; k < n; ++k)
    if (!(pin.z[k] > pin.z[k - 1])) throw gr::InputError(input, 0, kGroup + "/z", "plane positions do not increase");
  std::size_t uncut = 0;
  for (auto c : pin.cut) uncut += c == 0 ? 1 : 0;
  if (uncut == 0)
    throw gr::InputError(input, 0, kGroup + "/cut",
                         "every plane is cut (too short a run, or no trusted plane): nothing to compare the prediction "
                         "with");
  return pin;
}

// --anchor-z: the plane nearest to it; else the predictor's default.
gc::PlanarOptions planar_options(double anchor_z, const std::vector<double>& z) {
  gc::PlanarOptions opt;
  if (!std::isnan(anchor_z)) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < z.size(); ++k)
      if (std::fabs(z[k] - anchor_z) < std::fabs(z[best] - anchor_z)) best = k;
    opt.anchor = best;
  }
  return opt;
}

void write_prediction(const PlanarArguments& a, const PlanarSource& src, const gr::fit::Rheology& rheology,
                      const gc::PlanarInput& pin, const gc::PlanarOptions& opt, const gc::PlanarPrediction& pr) {
  const gr::coarsegrain::PlanarProfiles& prof = src.profiles;
  gr::PartialFile partial(a.output);  // removes the .part unless committed
  {
    gr::h5::File f(partial.part(), gr::h5::Mode::Truncate);
    const gr::h5::Location out = f.id();
    gr::h5::write_attribute(out, "program", std::string("fv-planar"));
    gr::h5::mark_checksummed(out);  // every dataset carries checksum_fnv1a
    gr::h5::write_attribute(out, "version", std::string(gr::kGitDescribe));
    gr::h5::write_attribute(out, "source", a.input);
    gr::h5::write_attribute(out, "source_group", kGroup);
    gr::h5::write_attribute(out, "source_version", src.version);
    gr::h5::write_attribute(out, "units",
                            std::string("simulation units: d = 1 (mean diameter), rho_s = 1, P0 = 1 (force/area in "
                                        "3D, force/length in 2D), t0 = d sqrt(rho_s/P0); every dataset has a `unit` "
                                        "attribute (docs/file-formats.md); a dimensional numeric attribute NAME has "
                                        "its unit in NAME_unit"));
    gr::h5::write_attribute(out, "description",
                            std::string("fv-planar: the velocity profile of a planar DEM flow predicted from its "
                                        "coarse-grained P, sigma_xz and Theta, one entry per plane z (docs/continuum.md)"));
    gr::h5::write_attribute(out, "dimension", static_cast<long long>(src.dimension));
    gr::h5::write_attribute(out, "rheology", rheology.name);
    gr::h5::write_attribute(out, "rheology_json", gr::fit::rheology_to_json(rheology));
    gr::h5::write_attribute(out, "anchor_index", static_cast<long long>(pr.anchor));
    gr::h5::write_attribute(out, "anchor_z", pin.z[pr.anchor]);
    gr::h5::write_attribute(out, "anchor_z_unit", std::string("d"));
    gr::h5::write_attribute(out, "anchor_rule", std::string(opt.anchor ? "--anchor-z (nearest plane)"
                                                                        : "lowest uncut plane"));
    gr::h5::write_attribute(out, "uncut_planes", static_cast<long long>(pr.uncut));
    gr::h5::write_attribute(out, "error_definition",
                            std::string("relative L2 error sqrt(sum (v - v_dem)^2 / sum v_dem^2) over the uncut "
                                        "planes (cut == 0) only; every plane is predicted"));
    put(out, "z", pin.z, "d", "plane position");
    put(out, "v_dem", pin.v_dem, "d t0-1", "DEM <v_x>", kDemNanMeans);
    put(out, "v_dem_error", prof.field("vx").error, "d t0-1", "standard error of <v_x> (block jackknife)",
        kDemNanMeans);
    put(out, "P", pin.P, "P0", "DEM pressure -sigma_zz", kDemNanMeans);
    put(out, "sigma_xz", pin.sigma_xz, "P0", "DEM signed shear stress (tension positive)", kDemNanMeans);
    put(out, "Theta", pin.theta, "1", "DEM rho_s T_xx / P", kDemNanMeans);
    put(out, "I_dem", prof.field("I").value, "1", "DEM inertial number", kDemNanMeans);
    put(out, "gamma_dot_dem", prof.field("gamma_dot").value, "t0-1", "DEM |d<v_x>/dz|", kDemNanMeans);
    put_flags(out, "cut", pin.cut, "coarsegrain cut flags: 1 low total shear, 2 phi < 0.4, 4 within 3 d of a wall, "
                                   "8 P <= 0; 0 = trusted plane");
    write_law(out, "theta", "mu Theta^p = f(I)", pr.theta);
    gr::h5::write_attribute(out, "local_law",
                            pr.local.available ? std::string("available") : "unavailable: " + pr.local.unavailable_reason);
    if (pr.local.available) write_law(out, "local", "mu = mu_loc(I)", pr.local);
    f.close();
  }
  partial.commit();
}

// The table of both laws' errors on stdout, the warnings on stderr.
void print_report(const PlanarArguments& a, const PlanarSource& src, const gr::fit::Rheology& rheology,
                  const gc::PlanarInput& pin, const gc::PlanarOptions& opt, const gc::PlanarPrediction& pr) {
  fmt::print("fv-planar: {} ({}), {}D, rheology {}\n", a.input, kGroup, src.dimension, rheology.name);
  fmt::print("{} planes, {} uncut (errors over these only); anchor v = v_dem at z = {:.4g} ({})\n", pin.z.size(),
             pr.uncut, pin.z[pr.anchor], opt.anchor ? "--anchor-z" : "lowest uncut plane");
  fmt::print("{:<20} {:>22} {:>15} {:>20}\n", "law", "rel. L2 error (uncut)", "no-flow planes",
             "above range (uncut)");
  auto row = [&](const char* name, const gc::LawPrediction& p) {
    if (!p.available) {
      fmt::print("{:<20} {:>22}   ({})\n", name, "unavailable", p.unavailable_reason);
      return;
    }
    fmt::print("{:<20} {:>22.4g} {:>15} {:>20}\n", name, p.relative_l2_error, p.below_range,
               fmt::format("{} ({})", p.above_range, p.above_range_uncut));
  };
  row("mu Theta^p = f(I)", pr.theta);
  row("mu_loc(I)", pr.local);
  for (const auto* p : {&pr.theta, &pr.local})
    if (p->available && p->above_range_uncut > 0)
      fmt::print(stderr,
                 "fv-planar: warning: {} uncut planes lie above the {} law's range (no steady state there); their "
                 "shear rate was set to 0\n",
                 p->above_range_uncut, p == &pr.theta ? "theta" : "local");
  fmt::print("output: {}{}\n", a.output, a.csv.empty() ? "" : "\ncsv: " + a.csv);
}

int run(int argc, char** argv) {
  CLI::App app{"fv-planar: predict a planar DEM flow's velocity profile from its coarse-grained stress and Theta "
               "under mu Theta^p = f(I) and mu_loc(I)"};
  PlanarArguments a;
  app.add_option("FIELDS", a.input, "dem-run run file or cg fields file (/fields/planar)")->required();
  auto* rh = app.add_option("--rheology", a.rheology_file, "rheology.json from `fit`");
  app.add_option("--builtin", a.builtin,
                 "the paper's published fit: 3d-mup0.4, 3d-mup0.1, 2d-mup0.4, 2d-mup0.1 (default: the run's dimension "
                 "and mu_p)")
      ->excludes(rh);
  app.add_option("--anchor-z", a.anchor_z,
                 "z of the plane where v_pred = v_dem (nearest plane; default: the lowest uncut plane)")
      ->check(gr::kFinite);
  app.add_option("-o,--output", a.output, "output HDF5 file");
  app.add_option("--csv", a.csv, "also write a CSV, one row per plane");
  if (const auto code = gr::parse_command_line(app, "fv-planar", argc, argv)) return *code;
  gr::require_output_directory(a.output);  // before the solve, not after it

  const PlanarSource src = read_source(a.input);
  const gr::fit::Rheology rheology = choose_rheology(a, src);
  const gc::PlanarInput pin = planar_input(a.input, src);
  const gc::PlanarOptions opt = planar_options(a.anchor_z, pin.z);
  const gc::PlanarPrediction pr = gc::predict_planar(pin, rheology, opt);
  write_prediction(a, src, rheology, pin, opt, pr);
  if (!a.csv.empty()) write_csv(a.csv, pin.z, src.profiles, pr);
  print_report(a, src, rheology, pin, opt, pr);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return gr::program_main("fv-planar", run, argc, argv); }
