// fv-chute from the command line: a solve writes its file; impossible input
// and non-convergence end with their own exit codes and say why, writing
// nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/file_seal.hpp"
#include "common/hdf5_file.hpp"
#include "continuum/relative_l2.hpp"
#include "support/subprocess.hpp"

namespace {

using gr::testing::run_process;
using gr::testing::ScratchDir;

TEST(FvChuteCli, ThetaModelSolvesAndWritesTheFields) {
  ScratchDir dir("fv");
  const auto r = run_process({GR_FV_CHUTE, "--mu-model", "theta", "--theta-constant", "1e-3", "-o", "c.h5"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  gr::h5::File f((dir / "c.h5").string(), gr::h5::Mode::ReadOnly);
  std::vector<gr::h5::Size> dims;
  const auto v = gr::h5::read_array<double>(f.id(), "velocity", &dims);
  EXPECT_EQ(dims, (std::vector<gr::h5::Size>{41, 50}));
  double vmax = 0;
  for (double x : v) vmax = std::max(vmax, x);
  EXPECT_GT(vmax, 0.0);
  EXPECT_TRUE(gr::h5::exists(f.id(), "history/change"));
}

TEST(FvChuteCli, SlopeAboveTheLargestFrictionHasNoSteadyState) {
  ScratchDir dir("fv");
  const auto r = run_process({GR_FV_CHUTE, "--mu-model", "local", "--tan-theta", "2", "-o", "c.h5"}, dir.path());
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("no steady state"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "c.h5"));
}

TEST(FvChuteCli, NonConvergenceIsReportedNotWritten) {
  ScratchDir dir("fv");
  const auto r = run_process({GR_FV_CHUTE, "--mu-model", "local", "--max-iterations", "5", "-o", "c.h5"}, dir.path());
  EXPECT_EQ(r.exit_code, 6) << r.err;
  EXPECT_NE(r.err.find("not converged"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "c.h5"));
}

TEST(FvChuteCli, BadOptionIsBadInput) {
  ScratchDir dir("fv");
  EXPECT_EQ(run_process({GR_FV_CHUTE, "--mu-model", "magic"}, dir.path()).exit_code, 2);
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--theta-constant", "0"},
        std::vector<std::string>{"--theta-constant", "1e-3", "--theta-file", "x.h5"}}) {
    std::vector<std::string> argv = {GR_FV_CHUTE, "--mu-model", "theta", "-o", "c.h5"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    const auto r = run_process(argv, dir.path());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--theta-constant"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "c.h5"));
}

// `fv-chute --mu-model theta` alone runs on the default Theta
// field, the committed tan 0.5 DEM line fields copied into the build tree
// beside the program, and says so; it is the same flow as naming that file.
TEST(FvChuteCli, ThetaModelWithNoOtherOptionRunsOnTheDefaultDemField) {
  ScratchDir dir("fv");
  const auto r = run_process({GR_FV_CHUTE, "--mu-model", "theta", "-o", "default.h5"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string build_tree = std::filesystem::path(GR_FV_CHUTE).parent_path().parent_path().string();
  const std::string expected = build_tree + "/share/granular-rheology/chute-tan0.5.lines.fields.h5";
  const std::string said = gr::testing::field(r.out, "theta field");
  EXPECT_EQ(said.rfind(expected + " (the default: ", 0), 0u) << r.out;
  const std::string committed = std::string(GR_SOURCE_DIR) + "/results/inclined-chute/tan0.5/lines.fields.h5";
  const auto named = run_process({GR_FV_CHUTE, "--mu-model", "theta", "--theta-file", committed, "-o", "named.h5"},
                                 dir.path());
  ASSERT_EQ(named.exit_code, 0) << named.err;
  EXPECT_EQ(gr::testing::field(named.out, "theta field"), committed + " (--theta-file)");
  gr::h5::File a((dir / "default.h5").string(), gr::h5::Mode::ReadOnly);
  gr::h5::File b((dir / "named.h5").string(), gr::h5::Mode::ReadOnly);
  EXPECT_EQ(gr::h5::read_string_attribute(a.id(), "theta_source"), "default");
  EXPECT_EQ(gr::h5::read_string_attribute(a.id(), "theta_file"), expected);
  EXPECT_EQ(gr::h5::read_string_attribute(b.id(), "theta_source"), "--theta-file");
  const auto va = gr::h5::read_array<double>(a.id(), "velocity");
  EXPECT_EQ(va, gr::h5::read_array<double>(b.id(), "velocity"));
  EXPECT_EQ(gr::h5::read_array<double>(a.id(), "cells/Theta"), gr::h5::read_array<double>(b.id(), "cells/Theta"));
  double vmax = 0;
  for (double v : va) vmax = std::max(vmax, v);
  EXPECT_GT(vmax, 0.0);
}

// The default field's slope is tan 0.5: another --tan-theta is refused like a
// named file's, and the message says the field was the default.
TEST(FvChuteCli, DefaultThetaFieldAtAnotherSlopeIsRefused) {
  ScratchDir dir("fv");
  const auto r = run_process({GR_FV_CHUTE, "--mu-model", "theta", "--tan-theta", "0.6", "-o", "c.h5"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("the default Theta field"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--allow-slope-mismatch"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "c.h5"));
}

// The install rules put the program and its default field under a prefix, and
// the installed program finds its own copy (PREFIX/share/granular-rheology).
TEST(FvChuteCli, InstalledProgramFindsItsInstalledThetaField) {
  ScratchDir dir("fv");
  const std::string build_tree = std::filesystem::path(GR_FV_CHUTE).parent_path().parent_path().string();
  const std::string prefix = (dir / "prefix").string();
  const auto install = run_process({GR_CMAKE, "--install", build_tree, "--prefix", prefix}, dir.path());
  ASSERT_EQ(install.exit_code, 0) << install.out << install.err;
  const std::string field_path = prefix + "/share/granular-rheology/chute-tan0.5.lines.fields.h5";
  ASSERT_TRUE(std::filesystem::is_regular_file(field_path));
  const auto r = run_process({prefix + "/bin/fv-chute", "--mu-model", "theta", "--ny", "11", "--nz", "11", "-o", "c.h5"},
                             dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(gr::testing::field(r.out, "theta field").rfind(field_path + " (the default: ", 0), 0u) << r.out;
}

// The golden inclined-chute run (Ly = 20, so W = 10): Theta from its line
// fields, and the comparison with its velocity.
const std::string kGoldenChute = std::string(GR_SOURCE_DIR) + "/golden/dem/inclined3d.run.h5";

TEST(FvChuteCli, ThetaFromTheDemAndTheComparison) {
  ScratchDir dir("fv");
  const auto r = run_process({GR_FV_CHUTE, "--mu-model", "theta", "--theta-file", kGoldenChute, "--compare", kGoldenChute,
                              "--W", "10", "-o", "c.h5"},
                             dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("relative L2 error"), std::string::npos) << r.out;
  gr::h5::File f((dir / "c.h5").string(), gr::h5::Mode::ReadOnly);
  const auto theta = gr::h5::read_array<double>(f.id(), "cells/Theta");
  ASSERT_EQ(theta.size(), 40u * 49u);
  for (double t : theta) ASSERT_TRUE(std::isfinite(t) && t > 0);
  {
    gr::h5::Handle g = gr::h5::open_group(f.id(), "compare");
    EXPECT_TRUE(std::isfinite(gr::h5::read_double_attribute(g.id(), "relative_l2")));
  }
  const auto centre = gr::h5::read_array<double>(f.id(), "compare/centre_v_model");
  EXPECT_EQ(centre.size(), 50u);
}

TEST(FvChuteCli, ThetaFromACgLinesFileWithoutSeriesGivesTheSameFlow) {
  ScratchDir dir("fv");
  ASSERT_EQ(run_process({GR_CG, kGoldenChute, "--lines", "20", "20", "--in-situ", "--no-series", "-o", "lines.h5"},
                        dir.path())
                .exit_code,
            0);
  for (const std::string& src : {kGoldenChute, (dir / "lines.h5").string()})
    ASSERT_EQ(run_process({GR_FV_CHUTE, "--mu-model", "theta", "--theta-file", src, "--W", "10", "-o",
                           src == kGoldenChute ? "a.h5" : "b.h5"},
                          dir.path())
                  .exit_code,
              0);
  gr::h5::File a((dir / "a.h5").string(), gr::h5::Mode::ReadOnly), b((dir / "b.h5").string(), gr::h5::Mode::ReadOnly);
  EXPECT_EQ(gr::h5::read_array<double>(a.id(), "velocity"), gr::h5::read_array<double>(b.id(), "velocity"));
}

TEST(FvChuteCli, SectionWiderThanTheDemHalfIsBadInput) {
  ScratchDir dir("fv");
  const auto r = run_process({GR_FV_CHUTE, "--mu-model", "theta", "--theta-file", kGoldenChute, "-o", "c.h5"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--W 10"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "c.h5"));
}

// The DEM run's slope (tan_theta = 0.5, from /case) must be the solve's: a
// different --tan-theta is refused, naming the file, both slopes and the
// override, for --theta-file and for --compare; --allow-slope-mismatch lets it through.
TEST(FvChuteCli, SlopeThatDiffersFromTheDemRunIsRefusedUnlessOverridden) {
  ScratchDir dir("fv");
  for (const std::vector<std::string>& dem : {std::vector<std::string>{"--mu-model", "theta", "--theta-file", kGoldenChute},
                                              std::vector<std::string>{"--mu-model", "local", "--compare", kGoldenChute}}) {
    std::vector<std::string> argv = {GR_FV_CHUTE, "--W", "10", "--tan-theta", "0.45", "-o", "c.h5"};
    argv.insert(argv.end(), dem.begin(), dem.end());
    const auto r = run_process(argv, dir.path());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    for (const std::string& part : {kGoldenChute, std::string("tan_theta = 0.5"), std::string("--tan-theta is 0.45"),
                                    std::string("--allow-slope-mismatch"), dem[2]})
      EXPECT_NE(r.err.find(part), std::string::npos) << part << " not in: " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "c.h5"));
  }
  // The same slope as the DEM's, given or by default, passes.
  EXPECT_EQ(run_process({GR_FV_CHUTE, "--mu-model", "theta", "--theta-file", kGoldenChute, "--W", "10", "--tan-theta",
                         "0.5", "--ny", "11", "--nz", "11", "-o", "same.h5"},
                        dir.path())
                .exit_code,
            0);
  const auto r = run_process({GR_FV_CHUTE, "--mu-model", "theta", "--theta-file", kGoldenChute, "--W", "10",
                              "--tan-theta", "0.45", "--allow-slope-mismatch", "--ny", "11", "--nz", "11", "-o",
                              "override.h5"},
                             dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "override.h5"));
}

TEST(FvChuteCli, FieldsFileWithoutLinesIsAnIoError) {
  ScratchDir dir("fv");
  const std::string planar = std::string(GR_SOURCE_DIR) + "/golden/dem/shear2d.run.h5";
  const auto r = run_process({GR_FV_CHUTE, "--mu-model", "theta", "--theta-file", planar, "-o", "c.h5"}, dir.path());
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("line fields"), std::string::npos) << r.err;
}

TEST(FvChuteCli, PicardAndNewtonGiveTheSameFlow) {
  ScratchDir dir("fv");
  for (const char* m : {"picard", "newton"})
    ASSERT_EQ(run_process({GR_FV_CHUTE, "--mu-model", "theta", "--theta-constant", "1e-3", "--method", m, "--ny", "21",
                           "--nz", "25", "--tolerance", "1e-10", "-o", std::string(m) + ".h5"},
                          dir.path())
                  .exit_code,
              0);
  gr::h5::File a((dir / "picard.h5").string(), gr::h5::Mode::ReadOnly), b((dir / "newton.h5").string(), gr::h5::Mode::ReadOnly);
  const auto va = gr::h5::read_array<double>(a.id(), "velocity"), vb = gr::h5::read_array<double>(b.id(), "velocity");
  EXPECT_LT(gr::continuum::relative_l2_error(va, vb), 1e-7);
}

// The paper's claim on our own DEM (results/inclined-chute): with Theta from
// the DEM, mu(I, Theta) predicts the inclined-chute velocity and mu(I) does not
// (measured relative L2 on the 41 x 50 grid: 0.084 and 0.359 at the DEM's
// mass-equivalent depth 21.15 d, the default with a DEM file; 0.121 and 0.884
// at --H 20).
TEST(FvChuteCli, ThetaLawPredictsTheDemChuteAndTheLocalLawDoesNot) {
  ScratchDir dir("fv");
  const std::string lines = std::string(GR_SOURCE_DIR) + "/results/inclined-chute/tan0.5/lines.fields.h5";
  auto error_of = [&](const std::string& model, const std::vector<std::string>& extra) {
    std::vector<std::string> argv = {GR_FV_CHUTE, "--mu-model", model, "--compare", lines, "-o", model + ".h5"};
    if (model == "theta") argv.insert(argv.end(), {"--theta-file", lines});
    argv.insert(argv.end(), extra.begin(), extra.end());
    const auto r = run_process(argv, dir.path());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    gr::h5::File f((dir / (model + ".h5")).string(), gr::h5::Mode::ReadOnly);
    gr::h5::Handle g = gr::h5::open_group(f.id(), "compare");
    return gr::h5::read_double_attribute(g.id(), "relative_l2");
  };
  const double theta = error_of("theta", {}), local = error_of("local", {});
  EXPECT_LT(theta, 0.12);
  EXPECT_GT(local, 0.25);
  EXPECT_GT(local, 3 * theta);
  // At the paper's 20 d the surface sits ~1 d below the DEM's: both laws do worse.
  const double theta20 = error_of("theta", {"--H", "20"}), local20 = error_of("local", {"--H", "20"});
  EXPECT_GT(theta20, theta);
  EXPECT_GT(local20, 1.5 * local);
}

// With a DEM file and no --H, H is the DEM layer's
// mass-equivalent depth (its integral of phi over z over the continuum's phi,
// recomputed here from the file); --H overrides; without a DEM file it is 20 d.
// The output says which.
TEST(FvChuteCli, DepthComesFromTheDemUnlessGiven) {
  ScratchDir dir("fv");
  const std::string lines = std::string(GR_SOURCE_DIR) + "/results/inclined-chute/tan0.5/lines.fields.h5";
  double expected = 0;
  {
    gr::h5::File f(lines, gr::h5::Mode::ReadOnly);
    std::vector<gr::h5::Size> dims;
    const auto phi = gr::h5::read_array<double>(f.id(), "fields/lines/phi", &dims);
    const auto z = gr::h5::read_array<double>(f.id(), "fields/lines/z");
    double sum = 0;
    for (double p : phi) sum += p;
    expected = sum / static_cast<double>(dims[0]) * (z[1] - z[0]) / 0.6;
  }
  auto run = [&](const std::vector<std::string>& extra, const std::string& out, const std::string& model = "local") {
    std::vector<std::string> argv = {GR_FV_CHUTE, "--mu-model", model, "--ny", "11", "--nz", "11", "-o", out};
    argv.insert(argv.end(), extra.begin(), extra.end());
    const auto r = run_process(argv, dir.path());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    gr::h5::File f((dir / out).string(), gr::h5::Mode::ReadOnly);
    const auto z = gr::h5::read_array<double>(f.id(), "z");
    EXPECT_DOUBLE_EQ(z.back(), gr::h5::read_double_attribute(f.id(), "H"));
    return std::pair{gr::h5::read_double_attribute(f.id(), "H"), gr::testing::field(r.out, "depth")};
  };
  const auto [h_dem, said_dem] = run({"--compare", lines}, "dem.h5");
  EXPECT_NEAR(h_dem, expected, 1e-9 * expected);
  EXPECT_GT(h_dem, 21.0);  // the DEM layer is about 1 d deeper than the paper's 20 d
  EXPECT_NE(said_dem.find("mass-equivalent depth"), std::string::npos) << said_dem;
  EXPECT_NE(said_dem.find(lines), std::string::npos) << said_dem;
  const auto [h_given, said_given] = run({"--compare", lines, "--H", "20"}, "given.h5");
  EXPECT_EQ(h_given, 20.0);
  EXPECT_EQ(said_given, "H = 20 d (--H)");
  const auto [h_default, said_default] = run({}, "default.h5");
  EXPECT_EQ(h_default, 20.0);
  EXPECT_NE(said_default.find("the default"), std::string::npos) << said_default;
  // The default Theta field is a DEM file too.
  const auto [h_theta, said_theta] = run({}, "theta.h5", "theta");
  EXPECT_NEAR(h_theta, expected, 1e-9 * expected);
}

}  // namespace

// No input ends in exit 1. Non-finite numbers, a grid too large
// for memory, a fields file without usable Theta and a comparison without
// usable DEM nodes are bad input (exit 2), naming the option or the file.
TEST(FvChuteCli, NonFiniteNumbersAreBadInput) {
  ScratchDir dir("fv");
  for (const char* opt : {"--H", "--W", "--tan-theta", "--G", "--phi", "--tolerance", "--relaxation", "--eta", "--K",
                          "--n", "--theta-constant", "--time-limit"}) {
    for (const char* value : {"nan", "inf", "-inf"}) {
      const auto r = run_process({GR_FV_CHUTE, opt, value, "-o", "c.h5"}, dir.path());
      EXPECT_EQ(r.exit_code, 2) << opt << " " << value << ": " << r.err;
      EXPECT_NE(r.err.find(opt), std::string::npos) << r.err;
    }
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "c.h5"));
}

TEST(FvChuteCli, GridTooLargeForMemoryIsRefusedUpFront) {
  ScratchDir dir("fv");
  const auto r = run_process({GR_FV_CHUTE, "--ny", "100000", "--nz", "100000", "-o", "c.h5"}, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--ny: a 100000 x 100000 grid needs about"), std::string::npos) << r.err;
}

// A copy of the golden chute run with one line-field dataset set to `value`.
std::string damaged_lines(const ScratchDir& dir, const std::string& dataset, double value) {
  const auto path = dir / "lines.run.h5";
  std::filesystem::copy_file(kGoldenChute, path, std::filesystem::copy_options::overwrite_existing);
  gr::h5::File f(path.string(), gr::h5::Mode::ReadWrite);
  std::vector<gr::h5::Size> dims;
  auto v = gr::h5::read_array<double>(f.id(), "fields/lines/" + dataset, &dims);
  for (double& x : v) x = value;
  gr::h5::write_array(f.id(), "fields/lines/" + dataset, v, dims);
  f.close();
  // Sealed again, as if dem-run had written these values: the test is about
  // the values, not about a damaged file (which the seal would report).
  gr::seal_file(path.string());
  return path.string();
}

TEST(FvChuteCli, FieldsWithoutUsableThetaAreBadInputNamingTheFile) {
  ScratchDir dir("fv");
  const std::string file = damaged_lines(dir, "Theta", 0.0);
  const auto r = run_process({GR_FV_CHUTE, "--mu-model", "theta", "--theta-file", file, "--W", "10", "-o", "c.h5"},
                             dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(file + ": --theta-file: no usable Theta"), std::string::npos) << r.err;
}

TEST(FvChuteCli, ComparisonWithoutUsableDemNodesIsBadInput) {
  ScratchDir dir("fv");
  const std::string file = damaged_lines(dir, "vx", 0.0);
  const auto r = run_process({GR_FV_CHUTE, "--mu-model", "theta", "--theta-constant", "1e-3", "--compare", file, "--W",
                              "10", "-o", "c.h5"},
                             dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(file + ": --compare: no usable DEM velocity"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "c.h5"));
}

// Newton's stop includes a residual test: a loose --tolerance cannot report
// convergence at a short line-search step far from the solution (it once
// stopped 54% below the converged maximum velocity).
TEST(FvChuteCli, LooseToleranceStillStopsNearTheSolution) {
  ScratchDir dir("fv");
  auto vmax = [&](const std::vector<std::string>& extra, const std::string& out) {
    std::vector<std::string> argv = {GR_FV_CHUTE, "--mu-model", "local", "-o", out};
    argv.insert(argv.end(), extra.begin(), extra.end());
    const auto r = run_process(argv, dir.path());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    gr::h5::File f((dir / out).string(), gr::h5::Mode::ReadOnly);
    double m = 0;
    for (double v : gr::h5::read_array<double>(f.id(), "velocity")) m = std::max(m, v);
    return m;
  };
  const double tight = vmax({}, "tight.h5");
  const double loose = vmax({"--tolerance", "3e-3"}, "loose.h5");
  EXPECT_NEAR(loose, tight, 3e-3 * tight);
}

// /history/energy says how often it was recorded, and where it holds NaN its
// nan_means says why; --energy-every 1 gives a Picard history an energy at
// every iteration and then no NaN and no nan_means.
TEST(FvChuteCli, PicardEnergyHistoryIsCompleteOrSaysWhyNot) {
  ScratchDir dir("fv");
  for (const std::string every : {"", "1"}) {
    std::vector<std::string> argv = {GR_FV_CHUTE, "--mu-model", "theta", "--theta-constant", "1e-3", "--method",
                                     "picard", "--relaxation", "0.3", "--ny", "21", "--nz", "25", "-o",
                                     "p" + every + ".h5"};
    if (!every.empty()) argv.insert(argv.end(), {"--energy-every", every});
    const auto r = run_process(argv, dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    gr::h5::File f((dir / ("p" + every + ".h5")).string(), gr::h5::Mode::ReadOnly);
    const auto energy = gr::h5::read_array<double>(f.id(), "history/energy");
    std::size_t nans = 0;
    for (double e : energy) nans += std::isnan(e) ? 1 : 0;
    const gr::h5::Handle d = gr::h5::open_dataset(f.id(), "history/energy");
    EXPECT_EQ(gr::h5::read_integer_attribute(d.id(), "recorded_every"), every.empty() ? 50 : 1);
    ASSERT_TRUE(std::isfinite(energy.back()));
    if (every.empty()) {
      EXPECT_GT(nans, 0u);
      EXPECT_NE(gr::h5::read_string_attribute(d.id(), "nan_means").find("every 50th iteration"), std::string::npos);
    } else {
      EXPECT_EQ(nans, 0u);
      EXPECT_FALSE(gr::h5::has_attribute(d.id(), "nan_means"));
    }
  }
}
