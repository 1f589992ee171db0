// fv-chute: steady inclined-chute flow on the cross-section under a chosen
// rheology (docs/continuum.md). A thin shell over continuum/: parse, check that a
// steady state can exist, solve (Newton or Picard on CHOLMOD), optionally
// compare with the DEM, write chute.h5 (written under a temporary name,
// renamed when complete).
#include <fmt/core.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <memory>
#include <chrono>
#include <limits>
#include <optional>

#include "common/atomic_file.hpp"
#include "common/command_line.hpp"
#include "common/errors.hpp"
#include "common/hdf5_file.hpp"
#include "common/program_main.hpp"
#include "common/version.hpp"
#include "continuum/chute_energy.hpp"
#include "continuum/chute_flow.hpp"
#include "continuum/chute_sweep.hpp"
#include "continuum/dem_section.hpp"
#include "continuum/default_theta_field.hpp"
#include "continuum/nonlocal_fluidity.hpp"
#include "continuum/slope_list.hpp"
#include "continuum/spd_solver.hpp"

namespace {

using namespace gr::continuum;

struct Arguments {
  std::string model = "local", method = "newton", rheology_file, builtin = "3d-mup0.4", output = "chute.h5";
  std::string theta_file, compare_file;
  // Where the theta law's Theta comes from: "--theta-file", "--theta-constant",
  // "default" (the installed DEM field) or "" (another law).
  std::string theta_source;
  ChuteProblem problem;
  std::size_t ny = 41, nz = 50;
  double W = 20, H = 20, theta_constant = 0, eta = 1, K = 1, n = 0.5;
  SolverOptions solver;
  bool no_sequencing = false;
  bool tan_theta_given = false, allow_slope_mismatch = false, theta_constant_given = false, H_given = false;
  std::string H_source;  // how H was chosen, for the output line and attribute
  // --tan-theta as given: one slope, a list or a range (slope_list.hpp); more
  // than one slope is a sweep.
  std::string tan_theta_text;
  std::vector<double> slopes{0.5};
  bool no_warm_start = false;
  NonlocalParameters ngf;   // --mu-model nonlocal
  NonlocalOptions ngf_solver;
  std::string sweep_csv;
};

// The theta law's Theta: --theta-file, --theta-constant, or, with neither, the
// default DEM field installed with the program (default_theta_field.hpp).
void choose_theta_source(Arguments& a) {
  if (a.model != "theta") return;
  if (!a.theta_file.empty() && a.theta_constant_given)
    throw gr::InputError("--theta-constant", 0, "theta", "give either --theta-file or --theta-constant, not both");
  if (a.theta_constant_given) {
    if (!(a.theta_constant > 0))
      throw gr::InputError("--theta-constant", 0, "theta", fmt::format("must be > 0 (got {})", a.theta_constant));
    a.theta_source = "--theta-constant";
    return;
  }
  if (!a.theta_file.empty()) {
    a.theta_source = "--theta-file";
    return;
  }
  const std::vector<std::string> candidates = default_theta_field_candidates(executable_directory());
  const std::optional<std::string> found = first_existing_file(candidates);
  if (!found) {
    std::string where;
    for (const auto& c : candidates) where += (where.empty() ? "" : ", ") + c;
    throw gr::InputError("--theta-file", 0, "theta",
                         fmt::format("not given, and the default Theta field ({}) is not installed: looked for {}; "
                                     "pass --theta-file FIELDS.h5 or --theta-constant THETA",
                                     kDefaultThetaFieldDescription, where));
  }
  a.theta_file = *found;
  a.theta_source = "default";
}

// H: --H if given; else, with a DEM file, the DEM layer's mass-equivalent
// depth (the --compare run's, the flow being predicted, else the
// --theta-file's); else the 20 d default. a.H_source says which.
void choose_depth(Arguments& a, const DemLineFields* theta_dem, const DemLineFields* compare_dem) {
  if (a.H_given) {
    a.H_source = fmt::format("H = {} d (--H)", a.H);
    return;
  }
  const DemLineFields* dem = compare_dem ? compare_dem : theta_dem;
  if (!dem) {
    a.H_source = fmt::format("H = {} d (the default; no DEM file to take it from)", a.H);
    return;
  }
  const char* flag = compare_dem ? "--compare" : "--theta-file";
  a.H = mass_equivalent_depth(*dem, a.problem.phi, flag);
  a.H_source = fmt::format("H = {:.4f} d, the mass-equivalent depth of the DEM layer of {} ({}): its integral of "
                           "phi over z divided by --phi {} (--H sets H)",
                           a.H, dem->path, flag, a.problem.phi);
}

std::string theta_source_sentence(const Arguments& a) {
  if (a.theta_source == "default") return fmt::format("{} (the default: {})", a.theta_file, kDefaultThetaFieldDescription);
  if (a.theta_source == "--theta-file") return fmt::format("{} (--theta-file)", a.theta_file);
  return fmt::format("uniform Theta = {} (--theta-constant)", a.theta_constant);
}

// The section spans one DEM half, between two planes of zero mean velocity.
void check_width(const Arguments& a, const DemLineFields& dem) {
  if (std::fabs(dem.Ly / 2 - a.W) > 1e-9 * dem.Ly)
    throw gr::InputError(dem.path, 0, "--W",
                         fmt::format("is {}, but the DEM halves are Ly/2 = {} wide; pass --W {}", a.W,
                                     dem.Ly / 2, dem.Ly / 2));
}

// The slope must be the DEM run's (from its /case), unless overridden.
void check_slope(const Arguments& a, const DemLineFields& dem, std::string flag) {
  if (a.allow_slope_mismatch) return;
  if (flag == "--theta-file" && a.theta_source == "default") flag = "--theta-file not given, the default Theta field";
  const std::string given = a.tan_theta_given ? "" : " (the default; --tan-theta not given)";
  for (double t : a.slopes) {  // a sweep's every slope
    if (!dem.run_case.tan_theta)
      throw gr::InputError(dem.path, 0, flag,
                           fmt::format("the DEM run ({} geometry) has no tan_theta in /case to check --tan-theta {}{} "
                                       "against; pass --allow-slope-mismatch to use it anyway",
                                       dem.run_case.geometry, t, given));
    const double d = *dem.run_case.tan_theta;
    if (std::fabs(t - d) > 1e-12 * std::max(1.0, std::fabs(d)))
      throw gr::InputError(dem.path, 0, flag,
                           fmt::format("the DEM run's slope is tan_theta = {}, but --tan-theta is {}{}{}; pass "
                                       "--tan-theta {}, or --allow-slope-mismatch to use the DEM fields at another "
                                       "slope",
                                       d, t, given, a.slopes.size() > 1 ? " (a slope of the sweep)" : "", d));
  }
}

// The law on a given grid (grid sequencing solves on coarser ones too); the
// Theta of the output grid is kept for the output.
LawFactory make_law(const Arguments& a, const gr::fit::Rheology& rheology,
                    const std::shared_ptr<const DemLineFields>& theta_dem, std::vector<double>* theta_cells) {
  if (a.model == "newtonian") return [eta = a.eta](const ChuteGrid&) { return newtonian_law(eta); };
  // The nonlocal model has no ViscosityLaw (its viscosity P / g is a field of its own); never called.
  if (a.model == "nonlocal") return [](const ChuteGrid&) -> ViscosityLaw { throw std::logic_error("no law"); };
  if (a.model == "power-law") return [K = a.K, n = a.n](const ChuteGrid&) { return power_law(K, n); };
  if (a.model == "local") {
    if (!rheology.mu_loc) throw gr::InputError("--rheology", 0, rheology.name, "has no mu_loc(I) for --mu-model local");
    const double mu_max = largest_local_friction(rheology);
    // Every slope of a sweep is checked before the first is solved.
    for (double t : a.slopes)
      if (t > mu_max)
        throw gr::NoSteadyState(fmt::format("tan(theta) = {} exceeds the largest mu_loc(I) = {:.4f} of {}: the layer "
                                            "accelerates without bound{}",
                                            t, mu_max, rheology.name,
                                            a.slopes.size() > 1 ? " (a slope of the --tan-theta sweep)" : ""));
    return [rheology](const ChuteGrid&) { return local_law(rheology); };
  }
  // theta: from a DEM fields file (given or the default), or uniform (choose_theta_source).
  if (theta_dem) {
    *theta_cells = theta_at_cells(*theta_dem, a.problem.grid);
    return [rheology, theta_dem](const ChuteGrid& g) { return theta_law(rheology, theta_at_cells(*theta_dem, g)); };
  }
  theta_cells->assign(a.problem.grid.cells(), a.theta_constant);
  return [rheology, t = a.theta_constant](const ChuteGrid& g) {
    return theta_law(rheology, std::vector<double>(g.cells(), t));
  };
}

void print_history(const ChuteSolution& s, Method method) {
  if (!s.fluidity.empty()) {  // the nonlocal splitting: both equations' measures
    fmt::print(stderr, "{:>6} {:>11} {:>11} {:>11} {:>11} {:>8}\n", "iter", "residual", "change", "g change",
               "g residual", "relax");
    for (std::size_t i = 0; i < s.history.size(); ++i)
      if (i % 50 == 0 || i + 1 == s.history.size())
        fmt::print(stderr, "{:6d} {:11.3e} {:11.3e} {:11.3e} {:11.3e} {:8.4f}\n", s.history[i].iteration,
                   s.history[i].residual, s.history[i].change, s.fluidity_change[i], s.fluidity_residual[i],
                   s.history[i].step);
    return;
  }
  fmt::print(stderr, "{:>6} {:>11} {:>11} {:>16} {:>8} {:>4}\n", "iter", "residual", "change", "energy", "step", "ls");
  const std::size_t every = method == Method::Newton ? 1 : 50;  // lines printed
  for (const auto& h : s.history)
    if (h.iteration % every == 1 || every == 1 || &h == &s.history.back())
      // The energy is evaluated every --energy-every iterations (NaN in between):
      // the log shows "-" there, not "nan".
      fmt::print(stderr, "{:6d} {:11.3e} {:11.3e} {:>16} {:8.4f} {:4d}\n", h.iteration, h.residual, h.change,
                 std::isnan(h.energy) ? std::string("-") : fmt::format("{:16.9e}", h.energy), h.step,
                 h.line_search_evaluations);
}

// A dataset with its unit and description (and, when it may hold NaN, what NaN means).
void put(gr::h5::Location root, const std::string& path, const std::vector<double>& data, const gr::h5::Dims& dims,
         const std::string& unit, const std::string& description, const std::string& nan_means = "") {
  gr::h5::write_array(root, path, data, dims);
  const gr::h5::Handle d = gr::h5::open_dataset(root, path);
  gr::h5::write_attribute(d.id(), "unit", unit);
  gr::h5::write_attribute(d.id(), "description", description);
  if (!nan_means.empty()) gr::h5::write_attribute(d.id(), "nan_means", nan_means);
}

void describe_group(gr::h5::Location root, const std::string& path, const std::string& description) {
  const gr::h5::Handle g = gr::h5::ensure_group(root, path);
  gr::h5::write_attribute(g.id(), "description", description);
}

// Why /history/energy has NaN where it has (the energy's quadrature costs
// about 50 law evaluations per cell, several Newton and many Picard steps).
std::string energy_nan_means(std::size_t every) {
  return fmt::format("not evaluated at this iteration: the energy costs about 50 law evaluations per cell, more than "
                     "a Newton iteration and many Picard ones, so it is evaluated only every {}th iteration and at "
                     "the last (--energy-every N, default 50; 1 for every iteration)",
                     every);
}
const char* kNoDemNanMeans =
    "no DEM data at this node: it lies outside the DEM's z range, or none of its four mirror images in the DEM "
    "section has a usable line (lines with phi < 0.4 or P <= 0 are not used)";

// The sweep's table, one row per slope: /sweep in the output file and --sweep-csv.
struct SweepColumn {
  const char* name;
  const char* unit;
  const char* description;
  std::function<double(const SweepPoint&)> value;
};
const std::vector<SweepColumn>& sweep_columns() {
  static const std::vector<SweepColumn> columns = {
      {"tan_theta", "1", "the slope", [](const SweepPoint& p) { return p.tan_theta; }},
      {"flux", "d+3 t0-1",
       "Q = int v dy dz over the section (one half of the DEM cell), trapezoidal rule over the nodes",
       [](const SweepPoint& p) { return p.flux; }},
      {"surface_speed", "d t0-1", "velocity at the free surface on the centre plane, node (ny/2, nz-1)",
       [](const SweepPoint& p) { return p.surface_speed; }},
      {"iterations", "1", "iterations on the output grid",
       [](const SweepPoint& p) { return static_cast<double>(p.solution.history.size()); }},
      {"coarse_iterations", "1", "grid sequencing's iterations on coarser grids (0 when warm-started)",
       [](const SweepPoint& p) { return static_cast<double>(p.coarse_iterations); }},
      {"factorizations", "1", "numeric factorisations on the output grid",
       [](const SweepPoint& p) { return static_cast<double>(p.solution.factorizations); }},
      {"cpu_seconds", "s", "process CPU seconds of the slope's solve, coarser grids included",
       [](const SweepPoint& p) { return p.cpu_seconds; }},
  };
  return columns;
}

void write_sweep_group(gr::h5::Location root, const ChuteGrid& g, const std::vector<SweepPoint>& points,
                       bool warm_start) {
  describe_group(root, "sweep",
                 "the --tan-theta sweep, one entry per slope in the order solved; attribute warm_start: 1 when each "
                 "slope started from the previous slope's solution, 0 for cold starts (--no-warm-start); the root "
                 "datasets are the last slope's");
  const std::size_t n = points.size();
  for (const SweepColumn& c : sweep_columns()) {
    std::vector<double> col;
    for (const SweepPoint& p : points) col.push_back(c.value(p));
    put(root, std::string("sweep/") + c.name, col, {n}, c.unit, c.description);
  }
  std::vector<double> v;
  for (const SweepPoint& p : points) v.insert(v.end(), p.solution.v.begin(), p.solution.v.end());
  put(root, "sweep/velocity", v, {n, g.ny, g.nz}, "d t0-1", "velocity at node (y[j], z[k]) for slope tan_theta[i]");
  const gr::h5::Handle grp = gr::h5::open_group(root, "sweep");
  gr::h5::write_attribute(grp.id(), "warm_start", static_cast<long long>(warm_start ? 1 : 0));
}

void write_sweep_csv(const std::string& path, const std::vector<SweepPoint>& points, bool warm_start) {
  gr::PartialFile partial(path);
  std::ofstream o(partial.part());
  if (!o) throw gr::IoError(partial.part() + ": cannot open for writing (--sweep-csv)");
  std::string names, units;
  for (const SweepColumn& c : sweep_columns()) {
    names += std::string(names.empty() ? "" : ",") + c.name;
    units += std::string(units.empty() ? "# " : ",") + c.unit;
  }
  o << names << "\n" << units << (warm_start ? " (warm start)" : " (cold starts)") << "\n";
  for (const SweepPoint& p : points) {
    std::string row;
    for (const SweepColumn& c : sweep_columns()) row += (row.empty() ? "" : ",") + fmt::format("{:.10g}", c.value(p));
    o << row << "\n";
  }
  gr::close_checked(o, path);
  partial.commit();
}

// The root's attributes: the program, the problem, the law and the units.
void write_root_attributes(gr::h5::Location root, const Arguments& a, const gr::fit::Rheology& rheology,
                           double elapsed_s) {
  gr::h5::write_attribute(root, "program", std::string("fv-chute"));
  gr::h5::mark_checksummed(root);  // every dataset carries checksum_fnv1a
  gr::h5::write_attribute(root, "version", std::string(gr::kGitDescribe));
  gr::h5::write_attribute(root, "description",
                          std::string("steady inclined-chute flow on the cross-section (docs/continuum.md): nodes "
                                      "(y[j], z[k]), cells between them; root attributes: mu_model, method, rheology "
                                      "(JSON), tan_theta, G (unit G_unit), phi, theta_file, theta_source "
                                      "(--theta-file, --theta-constant, default: the installed DEM field), H (the depth, unit H_unit), H_source (--H, "
                                      "the DEM's mass-equivalent depth, or the default), solve_seconds "
                                      "(the solve's wall-clock time)"));
  gr::h5::write_attribute(root, "mu_model", a.model);
  gr::h5::write_attribute(root, "method", a.method);
  gr::h5::write_attribute(root, "rheology", gr::fit::rheology_to_json(rheology));
  gr::h5::write_attribute(root, "tan_theta", a.problem.tan_theta);
  gr::h5::write_attribute(root, "G", a.problem.G);
  gr::h5::write_attribute(root, "G_unit", std::string("d t0-2"));
  gr::h5::write_attribute(root, "phi", a.problem.phi);
  gr::h5::write_attribute(root, "theta_file", a.theta_file);
  gr::h5::write_attribute(root, "theta_source", a.theta_source);
  gr::h5::write_attribute(root, "H", a.H);
  gr::h5::write_attribute(root, "H_unit", std::string("d"));
  gr::h5::write_attribute(root, "H_source", a.H_source);
  gr::h5::write_attribute(root, "units",
                          std::string("simulation units: d = 1 (mean diameter), rho_s = 1, P0 = 1, t0 = d "
                                      "sqrt(rho_s/P0); every dataset has a `unit` attribute (docs/file-formats.md); a "
                                      "dimensional numeric attribute NAME has its unit in NAME_unit"));
  gr::h5::write_attribute(root, "solve_seconds", elapsed_s);
  gr::h5::write_attribute(root, "solve_seconds_unit", std::string("s (wall clock)"));
}

std::vector<double> node_heights(const ChuteGrid& g) {
  std::vector<double> z(g.nz);
  for (std::size_t k = 0; k < g.nz; ++k) z[k] = g.z(k);
  return z;
}

// The node positions and the velocity on the nodes.
void write_node_fields(gr::h5::Location root, const ChuteGrid& g, const ChuteSolution& s) {
  std::vector<double> y(g.ny);
  for (std::size_t j = 0; j < g.ny; ++j) y[j] = g.y(j);
  const std::vector<double> z = node_heights(g);
  put(root, "y", y, {g.ny}, "d", "node positions across the chute, from the side wall y = 0 to y = W");
  put(root, "z", z, {g.nz}, "d", "node heights above the floor, from z = 0 to the free surface z = H");
  put(root, "velocity", s.v, {g.ny, g.nz}, "d t0-1",
      "downslope velocity v_x at node (y[j], z[k]); 0 on the no-slip walls y = 0, y = W and the floor z = 0");
}

// The fields at the cell centres: shear rate, viscosity, P, I, mu and the theta law's Theta.
void write_cell_fields(gr::h5::Location root, const Arguments& a, const gr::fit::Rheology& rheology,
                       const ChuteSolution& s, const std::vector<double>& theta_cells) {
  const ChuteGrid& g = a.problem.grid;
  const std::size_t cy = g.cells_y(), cz = g.cells_z();
  std::vector<double> I(s.gamma_dot.size()), mu(s.gamma_dot.size());
  for (std::size_t c = 0; c < I.size(); ++c) {
    I[c] = inertial_number(s.gamma_dot[c], s.pressure[c], rheology.dimension);
    mu[c] = s.eta[c] * s.gamma_dot[c] / s.pressure[c];
  }
  describe_group(root, "cells", "fields at the cell centres (y[j] + hy/2, z[k] + hz/2), [j][k]");
  put(root, "cells/gamma_dot", s.gamma_dot, {cy, cz}, "t0-1", "shear rate |grad v_x|");
  put(root, "cells/eta", s.eta, {cy, cz}, "P0 t0", "viscosity eta = mu P / gamma_dot of the law at the solution");
  put(root, "cells/P", s.pressure, {cy, cz}, "P0", "lithostatic pressure rho_s phi G cos(theta) (H - z)");
  put(root, "cells/I", I, {cy, cz}, "1", "inertial number of gamma_dot and P");
  put(root, "cells/mu", mu, {cy, cz}, "1", "friction coefficient eta gamma_dot / P");
  if (!theta_cells.empty())
    put(root, "cells/Theta", theta_cells, {cy, cz}, "1",
        a.theta_source == "--theta-constant" ? "Theta of the theta law: the uniform --theta-constant"
                             : "Theta of the theta law, from the DEM line fields of theta_file (cells without usable "
                               "DEM data take the nearest usable value of their column)");
}

// The nonlocal model's fluidity fields, its iteration history and its parameters.
void write_nonlocal_fields(gr::h5::Location root, const Arguments& a, const ChuteSolution& s) {
  const std::size_t cy = a.problem.grid.cells_y(), cz = a.problem.grid.cells_z();
  put(root, "cells/fluidity", s.fluidity, {cy, cz}, "t0-1",
      "granular fluidity g of the nonlocal model (gamma_dot = g mu, eta = P / g)");
  put(root, "cells/g_loc", s.local_fluidity, {cy, cz}, "t0-1",
      "local fluidity sqrt(P) (mu - mu_s) / (b mu) for mu > mu_s, else 0, at the solution's mu");
  put(root, "cells/xi", s.cooperativity_length, {cy, cz}, "d",
      "cooperativity length A d / sqrt(max(|mu - mu_s|, delta_mu)) at the solution's mu");
  put(root, "history/fluidity_residual", s.fluidity_residual, {s.fluidity_residual.size()}, "1",
      "relative residual of the fluidity equation at (v, g) after the iteration");
  put(root, "history/fluidity_change", s.fluidity_change, {s.fluidity_change.size()}, "1",
      "relative change ||g_new - g|| / ||g_new|| of the fluidity solve (before relaxation)");
  gr::h5::write_attribute(root, "ngf_A", a.ngf.A);
  gr::h5::write_attribute(root, "ngf_mu_s", a.ngf.mu_s);
  gr::h5::write_attribute(root, "ngf_b", a.ngf.b);
  gr::h5::write_attribute(root, "ngf_delta_mu", a.ngf.delta_mu);
  gr::h5::write_attribute(root, "ngf_relaxation", a.ngf_solver.relaxation);
  gr::h5::write_attribute(root, "ngf_boundary_conditions",
                          std::string("dg/dn = 0 on every side: the planes y = 0, W by symmetry, the floor and the "
                                      "free surface (docs/continuum.md)"));
}


// One entry per iteration of the solve on the output grid.
void write_history(gr::h5::Location root, const Arguments& a, const ChuteSolution& s) {
  std::vector<double> residual, change, energy, step, evaluations;
  for (const auto& h : s.history) {
    residual.push_back(h.residual);
    change.push_back(h.change);
    energy.push_back(h.energy);
    step.push_back(h.step);
    evaluations.push_back(static_cast<double>(h.line_search_evaluations));
  }
  describe_group(root, "history",
                 "one entry per iteration of the solve on this grid (grid sequencing's coarser solves not included)");
  put(root, "history/residual", residual, {residual.size()}, "1",
      "||grad E(v)|| / ||b||, the relative residual at the iterate the step starts from");
  put(root, "history/change", change, {change.size()}, "1", "relative velocity change of the step ||v_new - v|| / ||v_new||");
  const std::size_t every = a.solver.energy_every ? a.solver.energy_every : 50;
  bool energy_has_nan = false;
  for (double e : energy) energy_has_nan = energy_has_nan || std::isnan(e);
  put(root, "history/energy", energy, {energy.size()}, "P0 d+2 t0-1",
      "discrete energy E(v) after the step (dissipation potential minus the work of gravity, per unit length "
      "downslope); the solution minimises it; attribute recorded_every: evaluated at every recorded_every-th "
      "iteration and the last",
      !energy_has_nan ? ""
      : a.model == "nonlocal" ? "the nonlocal model's coupled equations have no energy to minimise: not evaluated"
                              : energy_nan_means(every));
  {
    const gr::h5::Handle d = gr::h5::open_dataset(root, "history/energy");
    gr::h5::write_attribute(d.id(), "recorded_every", static_cast<long long>(every));
  }
  put(root, "history/step", step, {step.size()}, "1",
      "Newton: the line-search step length along the Newton direction; Picard: the relaxation");
  put(root, "history/line_search_evaluations", evaluations, {evaluations.size()}, "1",
      "energy evaluations of the line search (0 for Picard)");
}

// The DEM velocity on the grid, the error against it and the centre-plane profiles.
void write_comparison(gr::h5::Location root, const Arguments& a, const ChuteSolution& s,
                      const SectionComparison& cmp) {
  const ChuteGrid& g = a.problem.grid;
  const std::vector<double> z = node_heights(g);
  describe_group(root, "compare",
                 "the DEM velocity of compare_file on this grid; attributes: dem_file, relative_l2 (relative L2 "
                 "error of velocity against v_dem over the nodes with DEM data; NaN when there are none), "
                 "nodes_compared, centre_y (the y of the centre-plane profiles, unit centre_y_unit)");
  put(root, "compare/v_dem", cmp.v_dem, {g.ny, g.nz}, "d t0-1",
      "DEM <v_x> at node (y[j], z[k]): mean of the four mirror images of the section in the DEM's two halves",
      kNoDemNanMeans);
  put(root, "compare/v_dem_error", cmp.v_dem_error, {g.ny, g.nz}, "d t0-1",
      "standard error of v_dem (the images' block-jackknife errors combined as if independent)",
      std::string(kNoDemNanMeans) + "; or no DEM error there");
  gr::h5::Handle grp = gr::h5::open_group(root, "compare");
  gr::h5::write_attribute(grp.id(), "relative_l2", cmp.relative_l2);
  gr::h5::write_attribute(grp.id(), "nodes_compared", static_cast<long long>(cmp.nodes_compared));
  gr::h5::write_attribute(grp.id(), "dem_file", a.compare_file);
  // Centre plane y = W/2 (the node nearest to it).
  const std::size_t jc = g.ny / 2;
  std::vector<double> vm(g.nz), vd(g.nz), ve(g.nz);
  for (std::size_t k = 0; k < g.nz; ++k) {
    vm[k] = s.v[g.node(jc, k)];
    vd[k] = cmp.v_dem[g.node(jc, k)];
    ve[k] = cmp.v_dem_error[g.node(jc, k)];
  }
  put(root, "compare/centre_z", z, {g.nz}, "d", "node heights of the centre-plane profiles (= z)");
  put(root, "compare/centre_v_model", vm, {g.nz}, "d t0-1", "velocity on the centre plane y = centre_y");
  put(root, "compare/centre_v_dem", vd, {g.nz}, "d t0-1", "v_dem on the centre plane y = centre_y", kNoDemNanMeans);
  put(root, "compare/centre_v_dem_error", ve, {g.nz}, "d t0-1", "v_dem_error on the centre plane y = centre_y",
      std::string(kNoDemNanMeans) + "; or no DEM error there");
  gr::h5::write_attribute(grp.id(), "centre_y", g.y(jc));
  gr::h5::write_attribute(grp.id(), "centre_y_unit", std::string("d"));
}


void write_output(const Arguments& a, const gr::fit::Rheology& rheology, const ChuteSolution& s,
                  const std::vector<double>& theta_cells, const SectionComparison* cmp, double elapsed_s,
                  const std::vector<SweepPoint>* sweep) {
  gr::h5::File f(gr::partial_name(a.output), gr::h5::Mode::Truncate);
  const gr::h5::Location root = f.id();
  write_root_attributes(root, a, rheology, elapsed_s);
  write_node_fields(root, a.problem.grid, s);
  write_cell_fields(root, a, rheology, s, theta_cells);
  if (!s.fluidity.empty()) write_nonlocal_fields(root, a, s);
  write_history(root, a, s);
  if (cmp) write_comparison(root, a, s, *cmp);
  if (sweep) write_sweep_group(root, a.problem.grid, *sweep, !a.no_warm_start);
  f.close();
}

// The options a later step asks about: whether they were given at all.
struct GivenOptions {
  CLI::Option* tan_theta = nullptr;
  CLI::Option* H = nullptr;
  CLI::Option* theta_constant = nullptr;
};

// The rheology and the nonlocal model's parameters.
void add_model_options(CLI::App& app, Arguments& a) {
  app.add_option("--mu-model", a.model, "local | theta | nonlocal | newtonian | power-law")
      ->check(CLI::IsMember({"local", "theta", "nonlocal", "newtonian", "power-law"}));
  app.add_option("--ngf-A", a.ngf.A, "nonlocal: amplitude A of xi = A d / sqrt(|mu - mu_s|) (Henann & Kamrin 2013: 0.48; 0: the local limit)")
      ->check(gr::kFinite)->check(CLI::NonNegativeNumber);
  app.add_option("--ngf-mu-s", a.ngf.mu_s, "nonlocal: static friction mu_s (Henann & Kamrin 2013: 0.3819)")
      ->check(gr::kFinite)->check(CLI::PositiveNumber);
  app.add_option("--ngf-b", a.ngf.b, "nonlocal: b of the local law mu = mu_s + b I (Henann & Kamrin 2013: 0.9377)")
      ->check(gr::kFinite)->check(CLI::PositiveNumber);
  app.add_option("--ngf-delta-mu", a.ngf.delta_mu, "nonlocal: xi is capped at A d / sqrt(delta_mu) near mu = mu_s (1e-4)")
      ->check(gr::kFinite)->check(CLI::PositiveNumber);
  app.add_option("--ngf-relaxation", a.ngf_solver.relaxation, "nonlocal: relaxation of the fluidity update (default 0.3; 1: none)")
      ->check(gr::kFinite)->check(CLI::Range(0.01, 1.0));
  app.add_option("--ngf-anderson", a.ngf_solver.anderson_depth,
                 "nonlocal: Anderson acceleration over this many iterations (0: plain relaxation; default 2)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{50}));
  app.add_option("--method", a.method, "newton (line search on the convex energy) | picard (relaxed)")
      ->check(CLI::IsMember({"newton", "picard"}));
  app.add_option("--rheology", a.rheology_file, "rheology.json from `fit` (default: --builtin)");
  app.add_option("--builtin", a.builtin, "the paper's published fit: 3d-mup0.4, 3d-mup0.1, 2d-mup0.4, 2d-mup0.1");
}

// The slope or sweep, the flow's geometry and the DEM files.
void add_problem_options(CLI::App& app, Arguments& a, GivenOptions& given) {
  given.tan_theta = app.add_option("--tan-theta", a.tan_theta_text,
                                   "slope tan(theta) (default 0.5); with --theta-file or --compare it must be the DEM "
                                   "run's. A list a,b,c or a range first:last:step is a sweep: each slope warm-started "
                                   "from the one before, the flux and surface speed per slope in /sweep");
  app.add_flag("--no-warm-start", a.no_warm_start,
               "sweep: solve every slope from the usual cold start (to measure what the warm start saves)");
  app.add_option("--sweep-csv", a.sweep_csv, "sweep: also write the /sweep table as CSV to this file");
  app.add_flag("--allow-slope-mismatch", a.allow_slope_mismatch,
               "accept a --tan-theta that differs from the slope of the DEM run given to --theta-file / --compare");
  app.add_option("--G", a.problem.G, "gravity in P0/(rho_s d) (paper S5: 64/50)")->check(gr::kFinite)->check(CLI::PositiveNumber);
  app.add_option("--phi", a.problem.phi, "packing fraction of the weight term (paper: 0.60)")->check(gr::kFinite)->check(CLI::Range(0.01, 1.0));
  app.add_option("--ny", a.ny, "velocity nodes across y (paper: 41)")->check(CLI::Range(3, 100000));
  app.add_option("--nz", a.nz, "velocity nodes across z (paper: 50)")->check(CLI::Range(2, 100000));
  app.add_option("--W", a.W, "width between the no-slip planes, d (paper: 20)")->check(gr::kFinite)->check(CLI::PositiveNumber);
  given.H = app.add_option("--H", a.H, "depth, d (default: the DEM layer's mass-equivalent depth with --theta-file "
                                       "or --compare, else 20 as in the paper)")
                ->check(gr::kFinite)->check(CLI::PositiveNumber);
  app.add_option("--theta-file", a.theta_file, "theta model: DEM fields file (dem-run run file or cg output) with line "
                                              "fields (default: the installed tan 0.5 DEM chute's)");
  given.theta_constant = app.add_option("--theta-constant", a.theta_constant, "theta model: a uniform Theta instead of the DEM field")
      ->check(gr::kFinite)->check(CLI::NonNegativeNumber);
  app.add_option("--compare", a.compare_file, "DEM fields file: store its velocity on the grid, the relative L2 error and "
                                              "the centre-plane profiles");
  app.add_option("--eta", a.eta, "newtonian: viscosity")->check(gr::kFinite)->check(CLI::PositiveNumber);
  app.add_option("--K", a.K, "power-law: consistency")->check(gr::kFinite)->check(CLI::PositiveNumber);
  app.add_option("--n", a.n, "power-law: exponent")->check(gr::kFinite)->check(CLI::PositiveNumber);
}

// The iteration's stop rules and start, and the output file.
void add_solver_options(CLI::App& app, Arguments& a) {
  app.add_option("--relaxation", a.solver.relaxation, "Picard relaxation")->check(gr::kFinite)->check(CLI::Range(0.01, 1.0));
  app.add_option("--tolerance", a.solver.tolerance, "relative velocity change that ends the iteration (with a relative residual below max(it, 1e-6))")
      ->check(gr::kFinite)->check(CLI::PositiveNumber);
  app.add_option("--max-iterations", a.solver.max_iterations, "iterations at most (0: 200 Newton, 5000 Picard)");
  app.add_option("--energy-every", a.solver.energy_every,
                 "record the energy in the history every N iterations and at the last (0: the default, 50; it costs "
                 "more than a Newton iteration)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{1000000000}));
  app.add_option("--time-limit", a.solver.time_limit_seconds, "seconds of iteration at most on each grid, then not converged (0: none)")
      ->check(gr::kFinite)->check(CLI::NonNegativeNumber);
  app.add_flag("--no-sequencing", a.no_sequencing,
               "start from the scaled Newtonian flow, not from the solution on a grid half as fine (used when the grid "
               "has at least 40 cells a side)");
  app.add_flag("!--no-mirror-symmetry", a.solver.mirror_symmetry,
               "Newton: always factorise the whole section (by default a law that is the same at y and W - y is "
               "solved on the half section, the same flow at about a third of the cost)");
  app.add_option("-o,--output", a.output, "output HDF5 file");
}

// The slopes, and the options that only a sweep (or only one slope) takes.
void read_slopes(Arguments& a, const GivenOptions& given) {
  a.tan_theta_given = given.tan_theta->count() > 0;
  if (a.tan_theta_given) a.slopes = parse_slopes(a.tan_theta_text, "--tan-theta");
  a.problem.tan_theta = a.slopes.front();
  const bool sweep = a.slopes.size() > 1;
  if (!sweep && (a.no_warm_start || !a.sweep_csv.empty()))
    throw gr::InputError(a.no_warm_start ? "--no-warm-start" : "--sweep-csv", 0, "",
                         "only for a sweep (--tan-theta with a list a,b,c or a range first:last:step)");
  if (sweep && !a.compare_file.empty())
    throw gr::InputError("--compare", 0, "",
                         "compares one slope's flow with the DEM run's, not a sweep; run the DEM's slope alone "
                         "with --compare (give the sweep the DEM depth with --H)");
}

// The grid must fit in memory: nodes, cells, the sparse matrix and its
// Cholesky factor (fill-in ~ 60 entries per node at these sizes, and grid
// sequencing's coarser copies) - refused before anything is allocated.
void check_grid_memory(const Arguments& a) {
  const double nodes = static_cast<double>(a.ny) * static_cast<double>(a.nz);
  const double bytes = nodes * 2000.0;
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  const double limit = pages > 0 && page > 0 ? 0.8 * static_cast<double>(pages) * static_cast<double>(page) : 64e9;
  if (bytes > limit)
    throw gr::InputError("--ny", 0, "",
                         fmt::format("a {} x {} grid needs about {:.3g} GB of memory, above the limit {:.3g} GB (80% "
                                     "of this machine's memory); use fewer nodes (--ny, --nz)",
                                     a.ny, a.nz, bytes / 1e9, limit / 1e9));
}

// The DEM files of the theta law and of --compare.
struct DemInputs {
  std::shared_ptr<const DemLineFields> theta;
  std::optional<DemLineFields> compare;
};

// The DEM files, read and checked before anything is solved: a bad file fails fast.
DemInputs read_dem_inputs(const Arguments& a) {
  DemInputs in;
  if (a.model == "theta" && a.theta_source != "--theta-constant") {
    in.theta = std::make_shared<const DemLineFields>(read_dem_line_fields(a.theta_file));
    check_width(a, *in.theta);
    check_slope(a, *in.theta, "--theta-file");
  }
  if (!a.compare_file.empty()) {
    in.compare = read_dem_line_fields(a.compare_file);
    check_width(a, *in.compare);
    check_slope(a, *in.compare, "--compare");
  }
  return in;
}

// The grid, the method, and the nonlocal model's own iteration
// (nonlocal_fluidity.hpp) under the shared stop options.
void set_up_solver(Arguments& a) {
  a.problem.grid = ChuteGrid(a.ny, a.nz, a.W, a.H);
  a.solver.method = parse_method(a.method);
  if (a.model == "nonlocal") {
    a.method = "splitting";
    a.ngf_solver.tolerance = a.solver.tolerance;
    a.ngf_solver.residual_tolerance = a.solver.residual_tolerance;
    if (a.solver.max_iterations) a.ngf_solver.max_iterations = a.solver.max_iterations;
    a.ngf_solver.time_limit_seconds = a.solver.time_limit_seconds;
  }
}

// A comparison needs DEM velocities at some node and a nonzero DEM flow to measure against.
void check_comparable(const Arguments& a, const DemLineFields& dem) {
  const SectionComparison probe = compare_with_dem(dem, a.problem.grid, std::vector<double>(a.problem.grid.nodes(), 0.0));
  if (probe.nodes_compared == 0 || !std::isfinite(probe.relative_l2))
    throw gr::InputError(a.compare_file, 0, "--compare",
                         fmt::format("no usable DEM velocity at any of the {} x {} grid nodes ({} nodes with data, "
                                     "all of them zero or none): nothing to compare against",
                                     a.ny, a.nz, probe.nodes_compared));
}

// One slope: from the previous slope's flow (a warm sweep), else the usual
// start (grid sequencing, or the scaled Newtonian flow). Holds a and law by
// reference: both outlive every solve.
SlopeSolver make_slope_solver(const Arguments& a, const LawFactory& law) {
  return [&a, &law](const ChuteProblem& problem, const ChuteSolution* previous) {
    try {
      if (a.model == "nonlocal") {
        NonlocalOptions o = a.ngf_solver;
        if (previous) o.initial_g = previous->fluidity;
        return solve_nonlocal_chute(problem, a.ngf, o);
      }
      if (previous) {
        SolverOptions o = a.solver;
        o.initial_v = previous->v;
        return solve_chute(problem, law(problem.grid), o);
      }
      return a.no_sequencing ? solve_chute(problem, law(problem.grid), a.solver)
                             : solve_chute_sequenced(problem, law, a.solver);
    } catch (const NotPositiveDefinite& e) {
      throw gr::NotConverged(std::string(e.what()) + ": the law is not monotone in the shear rate here");
    } catch (const InvalidViscosity& e) {
      throw gr::NotConverged(std::string("the iteration left the law's range: ") + e.what());
    }
  };
}

// The one slope, or the sweep (one line per slope; the root fields are then
// the last slope's).
ChuteSolution solve_slopes(Arguments& a, const SlopeSolver& solve_one, std::vector<SweepPoint>& points) {
  if (a.slopes.size() == 1) return solve_one(a.problem, nullptr);
  points = solve_sweep(a.problem, a.slopes, solve_one, !a.no_warm_start);
  for (const SweepPoint& p : points)
    fmt::print("tan theta {:.6g}: {} in {} iterations (+{} on coarser grids), {:.4f} cpu s; flux {:.6g} d^3/t0, "
               "surface speed {:.6g} d/t0\n",
               p.tan_theta, p.solution.converged ? "converged" : "NOT converged", p.solution.history.size(),
               p.coarse_iterations, p.cpu_seconds, p.flux, p.surface_speed);
  a.problem.tan_theta = points.back().tan_theta;
  return points.back().solution;
}

// On stderr: the coarser grids, the iteration history and where the time went.
void print_solve_report(const ChuteSolution& s, Method method) {
  for (const auto& l : s.coarse_levels)
    fmt::print(stderr, "grid sequencing: {} x {} nodes, {} iterations\n", l.ny, l.nz, l.iterations);
  print_history(s, method);
  if (s.mirror_folded) fmt::print(stderr, "mirror symmetry: Newton's steps solved on the half section y <= W/2\n");
  const SolveTiming& t = s.timing;
  if (!s.fluidity.empty())
    fmt::print(stderr, "cpu seconds: {:.4f} (the nonlocal splitting; not broken down by part)\n", t.total);
  else
    fmt::print(stderr,
             "cpu seconds: {:.4f} ({:.4f} coarser grids; this grid: start {:.4f}, analysis {:.4f}, assembly {:.4f}, "
             "factorisation {:.4f}, solves {:.4f}, gradients and line search {:.4f}, energy {:.4f})\n",
             t.total + t.coarse, t.coarse, t.start, t.analysis, t.assembly, t.factorisation, t.solves, t.line_search,
             t.energy);
}

void check_converged(const Arguments& a, const ChuteSolution& s) {
  if (!s.converged)
    throw gr::NotConverged(fmt::format("{} stopped after {} iterations at a relative change of {:.3e} (tolerance {:.1e}){}",
                                       a.method, s.history.size(), s.history.back().change, a.solver.tolerance,
                                       a.slopes.size() > 1
                                           ? fmt::format(" at tan theta = {} of the sweep", a.problem.tan_theta)
                                           : std::string()));
}

void print_summary(const Arguments& a, const ChuteSolution& s, const SectionComparison* cmp, double elapsed) {
  double vmax = 0;
  for (double v : s.v) vmax = std::max(vmax, v);
  fmt::print("{} converged in {} iterations ({} factorisations, {:.3f} s); max velocity {:.6g}\n", a.method,
             s.history.size(), s.factorizations, elapsed, vmax);
  if (cmp)
    fmt::print("against the DEM ({}): relative L2 error {:.4f} over {} nodes\n", a.compare_file, cmp->relative_l2,
               cmp->nodes_compared);
  fmt::print("output: {}\n", a.output);
}

int run(int argc, char** argv) {
  CLI::App app{"fv-chute: steady chute flow under mu(I), mu(I, Theta), Newtonian or power-law rheology"};
  Arguments a;
  GivenOptions given;
  add_model_options(app, a);
  add_problem_options(app, a, given);
  add_solver_options(app, a);
  if (const auto code = gr::parse_command_line(app, "fv-chute", argc, argv)) return *code;
  gr::require_output_directory(a.output);  // before the solve, not after it
  read_slopes(a, given);
  a.theta_constant_given = given.theta_constant->count() > 0;
  a.H_given = given.H->count() > 0;
  choose_theta_source(a);
  check_grid_memory(a);
  const DemInputs dem = read_dem_inputs(a);
  choose_depth(a, dem.theta.get(), dem.compare ? &*dem.compare : nullptr);
  set_up_solver(a);
  const gr::fit::Rheology rheology =
      a.rheology_file.empty() ? gr::fit::builtin_rheology(a.builtin) : gr::fit::load_rheology_json(a.rheology_file);
  std::vector<double> theta_cells;
  const LawFactory law = make_law(a, rheology, dem.theta, &theta_cells);
  if (!a.theta_source.empty()) fmt::print("theta field: {}\n", theta_source_sentence(a));
  fmt::print("depth: {}\n", a.H_source);
  if (dem.compare) check_comparable(a, *dem.compare);

  const SlopeSolver solve_one = make_slope_solver(a, law);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<SweepPoint> points;
  const ChuteSolution s = solve_slopes(a, solve_one, points);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  print_solve_report(s, a.solver.method);
  check_converged(a, s);

  std::optional<SectionComparison> cmp;
  if (dem.compare) cmp = compare_with_dem(*dem.compare, a.problem.grid, s.v);
  const bool sweep = a.slopes.size() > 1;
  gr::PartialFile partial(a.output);  // removes the .part unless committed
  write_output(a, rheology, s, theta_cells, cmp ? &*cmp : nullptr, elapsed, sweep ? &points : nullptr);
  partial.commit();
  if (!a.sweep_csv.empty()) write_sweep_csv(a.sweep_csv, points, !a.no_warm_start);
  print_summary(a, s, cmp ? &*cmp : nullptr, elapsed);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return gr::program_main("fv-chute", run, argc, argv); }
