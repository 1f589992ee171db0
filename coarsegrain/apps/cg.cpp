// cg: offline coarse-graining of a dem-run's particle dumps into fields.h5
// (+ CSV), or a readable summary of a fields file. A thin shell over the
// coarsegrain library; the same code computes dem-run's in-situ fields.
#include <fmt/core.h>

#include <cstdio>
#include <filesystem>

#include "coarsegrain/dump_reader.hpp"
#include "coarsegrain/fields_checks.hpp"
#include "coarsegrain/fields_file.hpp"
#include "coarsegrain/planar_profiles.hpp"
#include "common/atomic_file.hpp"
#include "common/file_seal.hpp"
#include "common/command_line.hpp"
#include "common/errors.hpp"
#include "common/program_main.hpp"
#include "common/hdf5_file.hpp"
#include "common/version.hpp"

namespace {

namespace fs = std::filesystem;

// The dump that belongs to a run file (PREFIX.run.h5 -> PREFIX.dump.h5), or
// the input itself when it is a dump.
std::string dump_path_for(const std::string& input) {
  const std::string suffix = ".run.h5";
  if (input.size() > suffix.size() && input.compare(input.size() - suffix.size(), suffix.size(), suffix) == 0)
    return input.substr(0, input.size() - suffix.size()) + ".dump.h5";
  return input;
}

// The run file that belongs to a dump (PREFIX.dump.h5 -> PREFIX.run.h5), or
// the input itself when it is not a dump.
std::string run_path_for(const std::string& input) {
  const std::string suffix = ".dump.h5";
  if (input.size() > suffix.size() && input.compare(input.size() - suffix.size(), suffix.size(), suffix) == 0)
    return input.substr(0, input.size() - suffix.size()) + ".run.h5";
  return input;
}

// The output's provenance: program, version, source, units at the root, and
// the run's /case copied verbatim from the run file (of a dump: its
// PREFIX.run.h5). Without a run file the output has no /case, and says so.
void write_provenance(const std::string& input, gr::h5::Location out) {
  gr::h5::write_attribute(out, "program", std::string("cg"));
  gr::h5::write_attribute(out, "version", std::string(gr::kGitDescribe));
  gr::h5::write_attribute(out, "format", gr::kFieldsFormat);
  gr::h5::mark_checksummed(out);
  gr::h5::write_attribute(out, "source", input);
  gr::h5::write_attribute(out, "units",
                          std::string("d = 1, rho_s = 1, P0 = 1; t0 = d sqrt(rho_s/P0); units per dataset"));
  const std::string run_file = run_path_for(input);
  if (fs::exists(run_file)) {
    gr::verify_seal(run_file, "run file");
    gr::h5::File in(run_file, gr::h5::Mode::ReadOnly);
    gr::h5::check_format(in.id(), "run file", gr::kFieldsFormat);
    if (gr::h5::exists(in.id(), gr::kCaseGroup)) {
      gr::coarsegrain::copy_case_group(in.id(), out);
      return;
    }
  }
  fmt::print(stderr, "cg: warning: no run file with /case beside {}: the output has no /case (fit, fv-planar and "
                     "fv-chute need it)\n", input);
}

// The inclined chute's (y, z) fields: written to group /fields/lines of the output.
int run_lines(const std::string& input, const std::string& output, std::size_t ny, std::size_t nz, bool in_situ,
              const gr::coarsegrain::ProfileOptions& options, bool with_series) {
  gr::coarsegrain::LineSeries series;
  if (in_situ) {
    gr::verify_seal(input, "fields file");
    gr::h5::File f(input, gr::h5::Mode::ReadOnly);
    gr::coarsegrain::check_fields_file(f.id());
    series = gr::coarsegrain::read_line_series(f.id(), gr::coarsegrain::kLinesGroup);
  } else {
    const std::string dump = dump_path_for(input);
    if (!fs::exists(dump)) throw gr::InputError(dump, 0, "input", "no particle dump (output.dump_every > 0), or use --in-situ");
    gr::coarsegrain::DumpReader reader(dump);
    if (reader.frames() < 2) throw gr::InputError(dump, 0, "input", "fewer than two frames to average");
    for (std::size_t k = 0; k < reader.frames(); ++k) {
      const gr::coarsegrain::ParticleFrame& frame = reader.frame(k);
      if (k == 0) series = gr::coarsegrain::make_line_series(frame, ny, nz);
      gr::coarsegrain::add_line_snapshot(series, frame);
    }
  }
  const gr::coarsegrain::LineFields fields = gr::coarsegrain::line_fields(series, options);
  gr::PartialFile partial(output);  // removes the .part unless committed
  {
    gr::h5::File out(partial.part(), gr::h5::Mode::Truncate, gr::kSealBytes);
    write_provenance(input, out.id());
    gr::coarsegrain::write_line_group(out.id(), gr::coarsegrain::kLinesGroup, fields, series, with_series);
    out.close();
  }
  gr::seal_file(partial.part());  // readers verify it before HDF5 parses the file
  partial.commit();
  std::size_t kept = 0;
  for (auto c : fields.cut) kept += c == 0;
  // The grid used: with --in-situ it is the run's, whatever --lines asked.
  fmt::print("lines: {} x {}, steady from snapshot {} ({}), {} of {} points kept\nfields: {}\n", fields.grid.ny,
             fields.grid.nz, fields.start, fields.start_indicator, kept, fields.cut.size(), output);
  return 0;
}

int run(int argc, char** argv) {
  CLI::App app{"cg: coarse-grain dem-run particle dumps into planar profiles of phi, v, T, sigma, mu, I, Theta"};
  std::string input, output, summary;
  double spacing = 0.25;
  long long start = -1;
  bool in_situ = false, no_series = false;
  std::vector<std::size_t> lines;
  app.add_option("input", input, "PREFIX.run.h5 (its PREFIX.dump.h5 is read) or a dump file");
  app.add_option("-o,--output", output, "fields file to write (a CSV is written beside it)");
  app.add_option("--spacing", spacing, "plane spacing in d (at most 0.5)")->check(gr::kFinite)->check(CLI::Range(1e-6, 0.5));
  app.add_option("--start", start, "first snapshot to average (default: detected, Chodera 2016)");
  app.add_option("--lines", lines, "two-dimensional fields on NY x NZ lines along x (inclined chute; paper: 50 60)")
      ->expected(2);
  app.add_flag("--in-situ", in_situ, "re-derive from the series dem-run stored in the run file instead of the dumps");
  app.add_flag("--no-series", no_series, "leave the snapshot series out of the output (small files; --summary then cannot re-derive)");
  app.add_option("--summary", summary, "print a short table of a fields file, then exit");
  if (const auto code = gr::parse_command_line(app, "cg", argc, argv)) return *code;
  gr::coarsegrain::ProfileOptions options;
  if (start >= 0) options.start = static_cast<std::size_t>(start);
  if (!summary.empty()) {
    if (!fs::exists(summary)) throw gr::InputError(summary, 0, "--summary", "no such file");
    gr::verify_seal(summary, "fields file");
    gr::h5::File f(summary, gr::h5::Mode::ReadOnly);
    gr::coarsegrain::check_fields_file(f.id());
    if (!gr::coarsegrain::has_planar_fields(f.id()))
      throw gr::InputError(summary, 0, "--summary",
                           std::string("no planar profiles (") + gr::coarsegrain::kPlanarGroup + ") in this file");
    fmt::print("{}", gr::coarsegrain::planar_summary(
                         gr::coarsegrain::read_planar_profiles(f.id(), gr::coarsegrain::kPlanarGroup)));
    return 0;
  }
  if (input.empty() || output.empty()) throw gr::InputError("cg", 0, "", "needs an input and -o fields.h5 (see --help)");
  if (!fs::exists(input)) throw gr::InputError(input, 0, "input", "no such file");
  gr::require_output_directory(output);  // before reading a whole dump, not after it

  if (!lines.empty()) return run_lines(input, output, lines[0], lines[1], in_situ, options, !no_series);
  gr::coarsegrain::PlanarSeries series;
  if (in_situ) {
    gr::verify_seal(input, "fields file");
    gr::h5::File f(input, gr::h5::Mode::ReadOnly);
    gr::coarsegrain::check_fields_file(f.id());
    series = gr::coarsegrain::read_planar_series(f.id(), gr::coarsegrain::kPlanarGroup);
  } else {
    const std::string dump = dump_path_for(input);
    if (!fs::exists(dump))
      throw gr::InputError(dump, 0, "input", "no particle dump: run dem-run with output.dump_every > 0, or use --in-situ");
    gr::coarsegrain::DumpReader reader(dump);
    if (reader.frames() < 2) throw gr::InputError(dump, 0, "input", "fewer than two frames to average");
    for (std::size_t k = 0; k < reader.frames(); ++k) {
      const gr::coarsegrain::ParticleFrame& frame = reader.frame(k);
      if (k == 0) series = gr::coarsegrain::make_planar_series(frame, spacing);
      gr::coarsegrain::add_planar_snapshot(series, frame);
    }
  }
  const gr::coarsegrain::PlanarProfiles profiles = gr::coarsegrain::planar_profiles(series, options);
  gr::PartialFile partial(output);  // removes the .part unless committed
  {
    gr::h5::File out(partial.part(), gr::h5::Mode::Truncate, gr::kSealBytes);
    write_provenance(input, out.id());
    gr::coarsegrain::write_planar_group(out.id(), gr::coarsegrain::kPlanarGroup, profiles, series, !no_series);
    out.close();
  }
  gr::seal_file(partial.part());  // readers verify it before HDF5 parses the file
  partial.commit();
  const std::string csv = fs::path(output).replace_extension(".csv").string();
  gr::coarsegrain::write_planar_csv(csv, profiles);
  fmt::print("{}fields: {}\ncsv: {}\n", gr::coarsegrain::planar_summary(profiles), output, csv);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return gr::program_main("cg", run, argc, argv); }
