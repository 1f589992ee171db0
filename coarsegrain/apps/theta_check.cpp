// theta-check: the temperature definitions of the planar coarse-graining
// against the exact reference of a Lees-Edwards run (docs/coarse-graining.md,
// "Temperature: two definitions and a check"). Reads PREFIX.run.h5 (its
// shear rate) and PREFIX.dump.h5 (the frames), coarse-grains them with the
// same library as dem-run and cg, adds the fluctuation about the imposed
// profile gamma_dot z + c, and writes the bulk values of each definition.
#include <fmt/core.h>

#include <filesystem>
#include <fstream>

#include "coarsegrain/dump_reader.hpp"
#include "coarsegrain/fields_file.hpp"
#include "coarsegrain/imposed_shear.hpp"
#include "coarsegrain/planar_profiles.hpp"
#include "common/atomic_file.hpp"
#include "common/command_line.hpp"
#include "common/errors.hpp"
#include "common/program_main.hpp"

namespace {

namespace fs = std::filesystem;

// One CSV row per run: a header line, a units line (docs/file-formats.md), the values.
void write_csv(const std::string& path, const std::string& source, double Lx,
               const gr::coarsegrain::ImposedShearComparison& c) {
  gr::PartialFile partial(path);
  {
    std::ofstream o(partial.part());
    if (!o) throw gr::IoError(path + ": cannot create " + partial.part() + ": " + gr::errno_text(errno));
    o << "source,Lx,shear_rate,strain,snapshots_used,phi,phi_err,P,P_err,mu,mu_err,I,I_err,"
         "Theta_paper,Theta_paper_err,Theta_centre,Theta_centre_err,Theta_collective,Theta_collective_err,"
         "Theta_imposed,Theta_imposed_err,rel_paper,rel_paper_err,rel_centre,rel_centre_err,rel_collective,"
         "rel_collective_err,predicted_paper_excess\n";
    o << "# ,d,t0-1,1,1,1,1,P0,P0,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1\n";
    o << source << fmt::format(",{:.9g},{:.9g},{:.6g},{}", Lx, c.shear_rate, c.strain, c.snapshots_used);
    for (const auto* v : {&c.phi, &c.P, &c.mu, &c.I, &c.theta_paper, &c.theta_centre, &c.theta_collective,
                          &c.theta_imposed, &c.excess_paper, &c.excess_centre, &c.excess_collective})
      o << fmt::format(",{:.9g},{:.3g}", v->value, v->error);
    o << fmt::format(",{:.6g}\n", c.predicted_paper_excess);
    gr::close_checked(o, path);
  }
  partial.commit();
}

int run(int argc, char** argv) {
  CLI::App app{"theta-check: the paper's, the centre and the collective Theta of a Lees-Edwards run against the "
               "fluctuation about the imposed profile"};
  std::string input, output;
  double spacing = 0.25;
  app.add_option("input", input, "PREFIX.run.h5 of a lees_edwards run with dumps (output.dump_every > 0)");
  app.add_option("-o,--output", output, "CSV of the bulk values (one row)");
  app.add_option("--spacing", spacing, "plane spacing in d (at most 0.5)")->check(gr::kFinite)->check(CLI::Range(1e-6, 0.5));
  if (const auto code = gr::parse_command_line(app, "theta-check", argc, argv)) return *code;
  if (input.empty()) throw gr::InputError("theta-check", 0, "", "needs PREFIX.run.h5 (see --help)");
  if (!fs::exists(input)) throw gr::InputError(input, 0, "input", "no such file");
  gr::CaseInfo info;
  {
    gr::h5::File f(input, gr::h5::Mode::ReadOnly);
    info = gr::coarsegrain::read_case_info(f.id());
  }
  if (info.geometry != "lees_edwards" || !info.shear_rate)
    throw gr::InputError(input, 0, "input", "not a lees_edwards run (geometry " + info.geometry + "): no imposed profile");
  const std::string suffix = ".run.h5";
  if (input.size() <= suffix.size() || input.compare(input.size() - suffix.size(), suffix.size(), suffix) != 0)
    throw gr::InputError(input, 0, "input", "expected PREFIX.run.h5");
  const std::string dump = input.substr(0, input.size() - suffix.size()) + ".dump.h5";
  if (!fs::exists(dump)) throw gr::InputError(dump, 0, "input", "no particle dump (output.dump_every > 0)");

  gr::coarsegrain::DumpReader reader(dump);
  if (reader.frames() < 4) throw gr::InputError(dump, 0, "input", "fewer than four frames");
  gr::coarsegrain::PlanarSeries series;
  std::vector<std::vector<double>> imposed;
  double offset = 0;
  for (std::size_t k = 0; k < reader.frames(); ++k) {
    const gr::coarsegrain::ParticleFrame& frame = reader.frame(k);
    if (k == 0) {
      series = gr::coarsegrain::make_planar_series(frame, spacing);
      offset = gr::coarsegrain::mean_square_plane_offset(frame);
    }
    gr::coarsegrain::add_planar_snapshot(series, frame);
    imposed.push_back(gr::coarsegrain::planar_txx_about(
        series, frame, gr::coarsegrain::imposed_profile_velocity(frame, *info.shear_rate)));
  }
  // The steady part and the blocks as the fields use them.
  const gr::coarsegrain::PlanarProfiles profiles = gr::coarsegrain::planar_profiles(series);
  const gr::coarsegrain::ImposedShearComparison c =
      gr::coarsegrain::compare_with_imposed_profile(series, imposed, *info.shear_rate, offset, profiles.start,
                                                    profiles.blocks);
  fmt::print("shear rate {:.4g}, strain {:.3g} over {} snapshots ({} blocks), phi {:.4f}, I {:.4g}, mu {:.4f}\n",
             c.shear_rate, c.strain, c.snapshots_used, c.blocks, c.phi.value, c.I.value, c.mu.value);
  fmt::print("Theta_imposed    {:.5g} +- {:.2g}   (fluctuation about the imposed profile)\n", c.theta_imposed.value,
             c.theta_imposed.error);
  fmt::print("Theta (paper)    {:.5g} +- {:.2g}   {:+.1f}% +- {:.1f}%  (expected excess over centre {:.3g})\n",
             c.theta_paper.value, c.theta_paper.error, 100 * c.excess_paper.value, 100 * c.excess_paper.error,
             c.predicted_paper_excess);
  fmt::print("Theta_centre     {:.5g} +- {:.2g}   {:+.1f}% +- {:.1f}%\n", c.theta_centre.value, c.theta_centre.error,
             100 * c.excess_centre.value, 100 * c.excess_centre.error);
  fmt::print("Theta_collective {:.5g} +- {:.2g}   {:+.1f}% +- {:.1f}%\n", c.theta_collective.value,
             c.theta_collective.error, 100 * c.excess_collective.value, 100 * c.excess_collective.error);
  if (!output.empty()) {
    write_csv(output, fs::path(input).filename().string(), info.Lx, c);
    fmt::print("csv: {}\n", output);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return gr::program_main("theta-check", run, argc, argv); }
