// fv-planar from the command line, on a golden fields file (golden/fit: a
// reduced 2D shear-with-gravity run at the paper's simulated time, cg output,
// group /planar), under the paper's law and under our own fit of the golden
// runs (golden/fit/rheology.json): it writes the
// prediction, all finite, with the two errors as attributes; a missing file is
// an I/O error (4), a bad rheology or input without planar profiles bad input
// (2), and nothing is written on failure.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/hdf5_file.hpp"
#include "support/subprocess.hpp"

namespace {

using gr::testing::run_process;
using gr::testing::ScratchDir;

const std::string kGolden = std::string(GR_SOURCE_DIR) + "/golden/fit/S3-16-2d-mup0.4-shear_gravity.seed1.fields.h5";

void expect_finite(gr::h5::Location f, const std::string& name, std::size_t n) {
  const auto v = gr::h5::read_array<double>(f, name);
  ASSERT_EQ(v.size(), n) << name;
  for (double x : v) ASSERT_TRUE(std::isfinite(x)) << name;
}

TEST(FvPlanarCli, PredictsTheGoldenShearGravityProfile) {
  ScratchDir dir("fvp");
  const auto r = run_process({GR_FV_PLANAR, kGolden, "-o", "p.h5", "--csv", "p.csv"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("mu Theta^p = f(I)"), std::string::npos) << r.out;
  ASSERT_TRUE(std::filesystem::exists(dir / "p.h5"));
  ASSERT_TRUE(std::filesystem::exists(dir / "p.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "p.h5.part"));
  gr::h5::File f((dir / "p.h5").string(), gr::h5::Mode::ReadOnly);
  const auto z = gr::h5::read_array<double>(f.id(), "z");
  ASSERT_GT(z.size(), 100u);
  for (const char* name : {"v_dem", "v_dem_error", "v_theta", "I_theta", "gamma_dot_theta"})
    expect_finite(f.id(), name, z.size());
  EXPECT_EQ(gr::h5::read_array<std::uint8_t>(f.id(), "cut").size(), z.size());
  EXPECT_EQ(gr::h5::read_string_attribute(f.id(), "rheology"), "kim-kamrin-2020/2d-mup0.4");  // the run's family
  // The paper's 2D fits have no mu_loc: the local law is said to be absent.
  EXPECT_NE(gr::h5::read_string_attribute(f.id(), "local_law").find("unavailable"), std::string::npos);
  EXPECT_FALSE(gr::h5::exists(f.id(), "v_local"));
  // Regression: measured on this golden file with the paper's 2D f(I)
  // (0.1172, 2026-12-24, S3-16 at the paper's time).
  const double e = gr::h5::read_double_attribute(f.id(), "theta_relative_l2_error");
  EXPECT_NEAR(e, 0.1172, 0.002);
  EXPECT_EQ(gr::h5::read_integer_attribute(f.id(), "uncut_planes"), 171);
}

TEST(FvPlanarCli, BothLawsUnderOurOwnFitOfTheGoldenRuns) {
  ScratchDir dir("fvp");
  // golden/fit/rheology.json: `fit` of the eight golden runs, this one among
  // them, with a determined p > 0 (which the loader requires) and a mu_loc(I).
  const std::string law = std::string(GR_SOURCE_DIR) + "/golden/fit/rheology.json";
  const auto r = run_process({GR_FV_PLANAR, kGolden, "--rheology", law, "-o", "p.h5"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  gr::h5::File f((dir / "p.h5").string(), gr::h5::Mode::ReadOnly);
  const std::size_t n = gr::h5::read_array<double>(f.id(), "z").size();
  for (const char* name : {"v_theta", "v_local", "I_local", "gamma_dot_local"}) expect_finite(f.id(), name, n);
  EXPECT_EQ(gr::h5::read_string_attribute(f.id(), "rheology"), "fit/2d-mup0.4");
  // Regression (2026-12-24): our law, fitted to this run among others,
  // predicts it better than the paper's (0.0402 against 0.1172 above). Our
  // mu_loc(I) = 0.257 + 0.773 I^0.781 (three simple-shear runs) says that
  // the slow lower layer does not flow (mu below mu_s: 390 planes), where
  // the DEM creeps: 0.45, the paper's point about mu(I). (The five-parameter
  // fit of the same three runs, with a maximum of its own making, gave 0.995.)
  const double e_theta = gr::h5::read_double_attribute(f.id(), "theta_relative_l2_error");
  EXPECT_NEAR(e_theta, 0.0402, 0.002);
  const double e_local = gr::h5::read_double_attribute(f.id(), "local_relative_l2_error");
  EXPECT_NEAR(e_local, 0.450, 0.01);
  EXPECT_LT(e_theta, 0.2 * e_local);
}

TEST(FvPlanarCli, MissingFileIsAnIoError) {
  ScratchDir dir("fvp");
  const auto r = run_process({GR_FV_PLANAR, "no-such-file.h5", "-o", "p.h5"}, dir.path());
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "p.h5"));
}

TEST(FvPlanarCli, BadRheologyOrInputIsBadInput) {
  ScratchDir dir("fvp");
  auto run = [&](const std::vector<std::string>& args) {
    std::vector<std::string> argv = {GR_FV_PLANAR};
    argv.insert(argv.end(), args.begin(), args.end());
    return run_process(argv, dir.path());
  };
  EXPECT_EQ(run({kGolden, "--builtin", "5d-magic", "-o", "p.h5"}).exit_code, 2);
  // A 3D law for a 2D run.
  const auto mismatch = run({kGolden, "--builtin", "3d-mup0.4", "-o", "p.h5"});
  EXPECT_EQ(mismatch.exit_code, 2);
  EXPECT_NE(mismatch.err.find("2D run"), std::string::npos) << mismatch.err;
  // --rheology and --builtin exclude each other; no input at all.
  EXPECT_EQ(run({kGolden, "--builtin", "2d-mup0.4", "--rheology", "r.json"}).exit_code, 2);
  EXPECT_EQ(run({}).exit_code, 2);
  // A run file with only the inclined chute's line fields.
  EXPECT_EQ(run({std::string(GR_SOURCE_DIR) + "/golden/dem/inclined3d.run.h5", "-o", "p.h5"}).exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "p.h5"));
}

}  // namespace

// Non-finite numbers on the command lines of fv-planar, fit and cg
// are bad input (exit 2), not an internal error.
TEST(ContinuumCli, NonFiniteOptionsOfFvPlanarFitAndCgAreBadInput) {
  gr::testing::ScratchDir dir("nonfinite");
  const std::vector<std::vector<std::string>> calls = {
      {GR_FV_PLANAR, "x.run.h5", "--anchor-z", "inf"},
      {GR_FIT, "x.run.h5", "--p-max", "nan"},
      {GR_FIT, "x.run.h5", "--p-step", "inf"},
      {GR_CG, "x.run.h5", "--spacing", "nan"},
  };
  for (const auto& argv : calls) {
    const auto r = gr::testing::run_process(argv, dir.path());
    EXPECT_EQ(r.exit_code, 2) << argv[2] << " " << argv[3] << ": " << r.err;
    EXPECT_NE(r.err.find(argv[2]), std::string::npos) << r.err;
  }
}
