// fv-chute: steady inclined-chute flow on the cross-section under a chosen
// rheology (SPEC section 6). A thin shell over continuum/: parse, check that a
// steady state can exist, solve (Picard on CHOLMOD), write chute.h5.
#include <fmt/core.h>

#include <cmath>

#include "common/atomic_file.hpp"
#include "common/command_line.hpp"
#include "common/errors.hpp"
#include "common/hdf5_file.hpp"
#include "common/program_main.hpp"
#include "common/version.hpp"
#include "continuum/chute_flow.hpp"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"fv-chute: steady chute flow under mu(I), mu(I, Theta), Newtonian or power-law rheology"};
  std::string model = "local", rheology_file, builtin = "3d-mup0.4", output = "chute.h5";
  gr::continuum::ChuteProblem pr;
  std::size_t ny = 41, nz = 50;
  double W = 20, H = 20, theta_constant = 0, eta = 1, K = 1, n = 0.5;
  gr::continuum::PicardOptions o;
  o.max_iterations = 5000;  // Picard is slow where mu_loc creeps (paper grid, tan 0.5: ~2000)
  app.add_option("--mu-model", model, "local | theta | newtonian | power-law")
      ->check(CLI::IsMember({"local", "theta", "newtonian", "power-law"}));
  app.add_option("--rheology", rheology_file, "rheology.json from `fit` (default: --builtin)");
  app.add_option("--builtin", builtin, "the paper's published fit: 3d-mup0.4, 3d-mup0.1, 2d-mup0.4, 2d-mup0.1");
  app.add_option("--tan-theta", pr.tan_theta, "slope tan(theta)")->check(CLI::PositiveNumber);
  app.add_option("--G", pr.G, "gravity in P0/(rho_s d) (paper S5: 64/50)")->check(CLI::PositiveNumber);
  app.add_option("--phi", pr.phi, "packing fraction of the weight term (paper: 0.60)")->check(CLI::Range(0.01, 1.0));
  app.add_option("--ny", ny, "velocity nodes across y (paper: 41)")->check(CLI::Range(3, 100000));
  app.add_option("--nz", nz, "velocity nodes across z (paper: 50)")->check(CLI::Range(2, 100000));
  app.add_option("--W", W, "width between the no-slip planes, d (paper: 20)")->check(CLI::PositiveNumber);
  app.add_option("--H", H, "depth, d (paper: 20)")->check(CLI::PositiveNumber);
  app.add_option("--theta-constant", theta_constant, "theta model: a uniform Theta (the DEM field input is not in yet)");
  app.add_option("--eta", eta, "newtonian: viscosity")->check(CLI::PositiveNumber);
  app.add_option("--K", K, "power-law: consistency")->check(CLI::PositiveNumber);
  app.add_option("--n", n, "power-law: exponent")->check(CLI::PositiveNumber);
  app.add_option("--relaxation", o.relaxation, "Picard relaxation")->check(CLI::Range(0.01, 1.0));
  app.add_option("--tolerance", o.tolerance, "relative velocity change that ends the iteration")->check(CLI::PositiveNumber);
  app.add_option("--max-iterations", o.max_iterations, "Picard iterations at most");
  app.add_option("-o,--output", output, "output HDF5 file");
  if (const auto code = gr::parse_command_line(app, "fv-chute", argc, argv)) return *code;
  pr.grid = gr::continuum::ChuteGrid(ny, nz, W, H);
  const gr::fit::Rheology rheology =
      rheology_file.empty() ? gr::fit::builtin_rheology(builtin) : gr::fit::load_rheology_json(rheology_file);
  gr::continuum::ViscosityLaw law;
  if (model == "newtonian") {
    law = gr::continuum::newtonian_law(eta);
  } else if (model == "power-law") {
    law = gr::continuum::power_law(K, n);
  } else if (model == "local") {
    if (!rheology.mu_loc) throw gr::InputError("--rheology", 0, rheology.name, "has no mu_loc(I) for --mu-model local");
    // A steady state needs tan(theta) below the largest friction of the law.
    double mu_max = 0;
    for (double lg = -8; lg <= 3; lg += 0.01) mu_max = std::max(mu_max, (*rheology.mu_loc)(std::pow(10.0, lg)));
    if (pr.tan_theta > mu_max)
      throw gr::NoSteadyState(fmt::format("tan(theta) = {} exceeds the largest mu_loc(I) = {:.4f} of {}: the layer "
                                          "accelerates without bound", pr.tan_theta, mu_max, rheology.name));
    law = gr::continuum::local_law(rheology, rheology.dimension);
  } else {
    if (!(theta_constant > 0)) throw gr::InputError("--theta-constant", 0, "theta", "the theta model needs Theta > 0");
    law = gr::continuum::theta_law(rheology, std::vector<double>(pr.grid.cells(), theta_constant), rheology.dimension);
  }
  const gr::continuum::ChuteSolution s = gr::continuum::solve_chute_picard(pr, law, o);
  for (const auto& h : s.history)
    if (h.iteration % 20 == 1 || &h == &s.history.back())
      fmt::print(stderr, "picard {:4d}  change {:.3e}  residual {:.3e}\n", h.iteration, h.change, h.residual);
  if (!s.converged)
    throw gr::NotConverged(fmt::format("Picard stopped after {} iterations at a relative change of {:.3e} (tolerance {:.1e})",
                                       s.history.size(), s.history.back().change, o.tolerance));
  {
    gr::h5::File f(gr::partial_name(output), gr::h5::Mode::Truncate);
    const hid_t root = f.id();
    gr::h5::write_attribute(root, "program", std::string("fv-chute"));
    gr::h5::write_attribute(root, "version", std::string(gr::kGitDescribe));
    gr::h5::write_attribute(root, "mu_model", model);
    gr::h5::write_attribute(root, "rheology", gr::fit::rheology_to_json(rheology));
    gr::h5::write_attribute(root, "tan_theta", pr.tan_theta);
    gr::h5::write_attribute(root, "G", pr.G);
    gr::h5::write_attribute(root, "phi", pr.phi);
    gr::h5::write_attribute(root, "units", std::string("d = rho_s = P0 = 1"));
    std::vector<double> y(ny), z(nz);
    for (std::size_t j = 0; j < ny; ++j) y[j] = pr.grid.y(j);
    for (std::size_t k = 0; k < nz; ++k) z[k] = pr.grid.z(k);
    gr::h5::write_array(root, "y", y, {ny});
    gr::h5::write_array(root, "z", z, {nz});
    gr::h5::write_array(root, "velocity", s.v, {ny, nz});
    const std::size_t cy = pr.grid.cells_y(), cz = pr.grid.cells_z();
    std::vector<double> I(s.gamma_dot.size()), mu(s.gamma_dot.size());
    for (std::size_t c = 0; c < I.size(); ++c) {
      I[c] = s.gamma_dot[c] / std::sqrt(s.pressure[c]);
      mu[c] = s.eta[c] * s.gamma_dot[c] / s.pressure[c];
    }
    gr::h5::write_array(root, "cells/gamma_dot", s.gamma_dot, {cy, cz});
    gr::h5::write_array(root, "cells/eta", s.eta, {cy, cz});
    gr::h5::write_array(root, "cells/P", s.pressure, {cy, cz});
    gr::h5::write_array(root, "cells/I", I, {cy, cz});
    gr::h5::write_array(root, "cells/mu", mu, {cy, cz});
    std::vector<double> change, residual;
    for (const auto& h : s.history) {
      change.push_back(h.change);
      residual.push_back(h.residual);
    }
    gr::h5::write_array(root, "history/change", change, {change.size()});
    gr::h5::write_array(root, "history/residual", residual, {residual.size()});
  }
  gr::commit_partial(output);
  double vmax = 0;
  for (double v : s.v) vmax = std::max(vmax, v);
  fmt::print("converged in {} Picard iterations; max velocity {:.6g}\noutput: {}\n", s.history.size(), vmax, output);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return gr::program_main("fv-chute", run, argc, argv); }
