// dem-run: runs one DEM case. A thin shell over the dem library: parse the
// command line, load and validate the case, run, print the fingerprint, and
// turn typed errors into distinct exit codes (README.md, "Exit codes").
#include <fmt/core.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <thread>

#include "common/atomic_file.hpp"
#include "common/command_line.hpp"
#include "common/errors.hpp"
#include "common/program_main.hpp"
#include "common/params.hpp"
#include "common/prefix_lock.hpp"
#include "dem/checkpoint.hpp"
#include "dem/case_config.hpp"
#include "dem/run_driver.hpp"
#include "insitu_lines.hpp"
#include "insitu_planar.hpp"
#include "progress_line.hpp"

namespace {

// Every file a run of this prefix writes (or a restart needs).
std::vector<std::string> prefix_files(const gr::dem::RunPaths& p) {
  return {p.run_file,
          p.checkpoint_file,
          gr::dem::previous_checkpoint_name(p.checkpoint_file),
          p.dump_file,
          gr::partial_name(p.dump_file),
          p.dump_file + ".xdmf"};
}

// A new run (no --restart) must not destroy an earlier run of the same
// prefix: refuse unless --overwrite, which removes the old files first (so
// no old checkpoint or dump is mixed with the new run's).
void protect_prefix(const gr::dem::RunPaths& p, const std::string& prefix, bool overwrite) {
  namespace fs = std::filesystem;
  for (const std::string& f : prefix_files(p)) {
    std::error_code ec;
    if (!fs::exists(f, ec)) continue;
    if (!overwrite) {
      throw gr::InputError(f, 0, "-o",
                           "an earlier run of prefix '" + prefix +
                               "' exists; continue it with --restart, replace it with --overwrite, or choose "
                               "another -o");
    }
    fs::remove(f, ec);
    if (ec) throw gr::IoError(f + ": cannot remove it for --overwrite: " + ec.message());
  }
}

// --seed: a decimal integer in [0, 2^63 - 1] (the files store it as a signed
// 64-bit integer, README "Running a case").
std::uint64_t parse_seed(const std::string& text) {
  constexpr std::uint64_t kMax = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || ec != std::errc() || ptr != end ||
      v > kMax)
    throw gr::InputError("--seed", 0, "", "'" + text + "' is not an integer in [0, 2^63 - 1 = " + std::to_string(kMax) + "]");
  return v;
}

// --threads: at most 4 x the hardware threads (and at most 1024).
int thread_limit() {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  return static_cast<int>(std::min<unsigned>(1024u, 4u * hw));
}

struct DemRunArguments {
  std::string case_path;
  std::string seed_text = "1";
  std::vector<std::string> overrides;
  int threads = 0;
  bool restart = false, overwrite = false, quiet = false, print_params = false;
  std::string output;
  double log_interval = 10;
  std::int64_t max_steps = 0;
};

void add_options(CLI::App& app, DemRunArguments& a) {
  app.add_option("case", a.case_path, "case file (INI); every key is listed by --print-params");
  app.add_option("--seed", a.seed_text,
                 "random seed in [0, 2^63 - 1]: particle sizes, walls and insertion (default 1)");
  app.add_option("--set", a.overrides,
                 "override a case key: --set section.key=value (repeatable; before or after the case file)")
      ->allow_extra_args(false);
  app.add_option("--threads", a.threads,
                 "OpenMP threads, at most 4 x the hardware threads and 1024 (default: OMP_NUM_THREADS or all "
                 "cores); results do not depend on it");
  app.add_option("--max-steps", a.max_steps,
                 "stop after this many steps, leaving a checkpoint that --restart continues (0: run to the end)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--restart", a.restart, "continue from the run's last checkpoint (same case, seed and --set)");
  app.add_flag("--overwrite", a.overwrite,
               "start a new run even if files of this output prefix exist (they are removed first); without it "
               "a new run refuses to replace them");
  app.add_option("-o,--output", a.output,
                 "output prefix; writes PREFIX.run.h5, PREFIX.dump.h5 (+.xdmf) and PREFIX.ckpt.h5 "
                 "(default: the case file's stem followed by .seedN, in the current directory)");
  app.add_flag("-q,--quiet", a.quiet, "no progress line");
  app.add_option("--log-interval", a.log_interval, "seconds between progress lines when stderr is not a terminal");
  app.add_flag("--print-params", a.print_params, "print a case file documenting every key, then exit");
}

void check_threads(int threads) {
  if (threads < 0 || threads > thread_limit())
    throw gr::InputError("--threads", 0, "",
                         std::to_string(threads) + " is out of range [0, " + std::to_string(thread_limit()) +
                             "] (4 x the hardware threads, at most 1024; 0: the default)");
}

void print_params_template() {
  gr::ParamSet p(gr::dem::dem_param_specs());
  fmt::print("# dem-run case file: every key, with its default, range, unit and meaning.\n{}",
             p.documented_template());
}

// The case, the seed and the output prefix's files (the prefix defaults to
// the case file's stem followed by .seedN).
gr::dem::RunRequest make_request(DemRunArguments& a, std::uint64_t seed) {
  gr::dem::RunRequest req;
  req.dem_case = gr::dem::load_case_file(a.case_path, a.overrides);
  req.seed = seed;
  req.restart = a.restart;
  req.max_steps = a.max_steps;
  if (a.output.empty()) a.output = std::filesystem::path(a.case_path).stem().string() + ".seed" + std::to_string(seed);
  req.paths = {a.output + ".run.h5", a.output + ".dump.h5", a.output + ".ckpt.h5"};
  return req;
}

void print_banner(const DemRunArguments& a, const gr::dem::DemConfig& c, std::uint64_t seed) {
  fmt::print(stderr, "dem-run: {} ({}D {}, N = {}), seed {}, dt = {:.4g} t0 = {} tau_c, {} threads\n", a.case_path,
             c.dimension, gr::dem::to_string(c.geometry), c.n_particles, seed, c.dt, c.dt_over_tc,
             omp_get_max_threads());
}

void print_result(const gr::dem::RunRequest& req, const gr::dem::RunResult& result) {
  if (result.resumed_from_checkpoint) fmt::print("resumed: from step {}\n", result.resumed_at_step);
  fmt::print("steps: {}\noutputs: {}\nrun file: {}\n", result.steps, result.outputs, req.paths.run_file);
  if (!result.finished) {
    fmt::print("stopped: after --max-steps; continue with --restart (checkpoint {})\n", req.paths.checkpoint_file);
  }
  fmt::print("fingerprint: {}\n", result.fingerprint);
}

int run(int argc, char** argv) {
  CLI::App app{"dem-run: deterministic spring-dashpot DEM for disks and spheres (granular-rheology)"};
  DemRunArguments a;
  add_options(app, a);
  if (const auto code = gr::parse_command_line(app, "dem-run", argc, argv)) return *code;
  const std::uint64_t seed = parse_seed(a.seed_text);
  check_threads(a.threads);
  if (a.print_params) {
    print_params_template();
    return 0;
  }
  if (a.case_path.empty()) {
    fmt::print(stderr, "dem-run: a case file is required (see --help)\n");
    return gr::kExitBadInput;
  }

  gr::dem::RunRequest req = make_request(a, seed);
  if (a.restart && a.overwrite) throw gr::InputError("--overwrite", 0, "", "cannot be combined with --restart");
  // One run per prefix at a time; held until this function returns or the
  // process ends.
  const gr::PrefixLock lock(a.output + ".lock");
  if (!a.restart) protect_prefix(req.paths, a.output, a.overwrite);
  if (a.threads > 0) omp_set_num_threads(a.threads);

  gr::dem::ProgressLine line(isatty(STDERR_FILENO) != 0, a.log_interval);
  if (!a.quiet) req.progress = [&](const gr::dem::Progress& p) { line.update(p); };
  const auto& c = req.dem_case.config;
  if (!a.quiet) print_banner(a, c, seed);
  // The in-situ coarse-graining: observers of every output step.
  const std::size_t bin_length = gr::coarsegrain::bin_length_for(static_cast<std::size_t>(c.n_out),
                                                        static_cast<std::size_t>(c.cg_series_bins));
  gr::dem::InSituPlanar planar(c.cg_plane_spacing, bin_length);
  if (c.cg_planar) req.observers.push_back(&planar);
  gr::dem::InSituLines lines(static_cast<std::size_t>(c.cg_lines_y), static_cast<std::size_t>(c.cg_lines_z),
                             bin_length);
  if (c.cg_lines) req.observers.push_back(&lines);
  const gr::dem::RunResult result = gr::dem::run_case(req);
  line.finish();
  print_result(req, result);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return gr::program_main("dem-run", run, argc, argv); }
