// The slope sweep (`fv-chute --tan-theta first:last:step` or a,b,c): the
// parser's values and refusals, the section measures, and that a warm-started
// sweep gives each slope the flow a separate run gives it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/errors.hpp"
#include "common/hdf5_file.hpp"
#include "continuum/chute_sweep.hpp"
#include "continuum/slope_list.hpp"
#include "support/subprocess.hpp"

namespace {

using gr::continuum::parse_slopes;
using gr::testing::run_process;
using gr::testing::ScratchDir;

TEST(SlopeList, RangeIncludesItsEndDespiteRoundOff) {
  const auto s = parse_slopes("0.40:0.60:0.01");
  ASSERT_EQ(s.size(), 21u);
  EXPECT_DOUBLE_EQ(s.front(), 0.40);
  EXPECT_NEAR(s.back(), 0.60, 1e-15);
  EXPECT_NEAR(s[7], 0.47, 1e-15);
  EXPECT_EQ(parse_slopes("0.5:0.5:0.1"), std::vector<double>{0.5});
}

TEST(SlopeList, ListAndSingleValue) {
  EXPECT_EQ(parse_slopes("0.45,0.5,0.55"), (std::vector<double>{0.45, 0.5, 0.55}));
  EXPECT_EQ(parse_slopes("0.5"), std::vector<double>{0.5});
}

TEST(SlopeList, BadTextNamesTheOptionAndSaysWhy) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"0.4:0.6:0", "step must be > 0"},   {"0.4:0.6:-0.01", "step must be > 0"},
      {"0.6:0.4:0.01", "is below its start"}, {"a:0.6:0.01", "'a' is not a number"},
      {"0.4:0.6:x", "'x' is not a number"}, {"0.4:0.6", "first:last:step"},
      {"0.4,0.5x", "'0.5x' is not a number"}, {"0.4,,0.5", "is empty"},
      {"nan", "not a finite number"},       {"0.4:inf:0.1", "not a finite number"},
      {"0", "must be > 0"},                 {"-0.1:0.5:0.1", "must be > 0"},
      {"0.4,0.5:0.6:0.1", "mixes a range"}, {"0.1:1000:1e-9", "more than"},
  };
  for (const auto& [text, why] : bad) {
    try {
      parse_slopes(text);
      ADD_FAILURE() << text << " was accepted";
    } catch (const gr::InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("--tan-theta: ", 0), 0u) << m;
      EXPECT_NE(m.find(why), std::string::npos) << text << ": " << m;
    }
  }
}

// A uniform field of 1 has flux W H; a field v = y z, (W H)^2 / 4, exactly by
// the trapezoidal rule on a bilinear field.
TEST(SectionMeasures, FluxAndSurfaceSpeed) {
  const gr::continuum::ChuteGrid g(5, 7, 2.0, 3.0);
  std::vector<double> one(g.nodes(), 1.0), yz(g.nodes());
  for (std::size_t j = 0; j < g.ny; ++j)
    for (std::size_t k = 0; k < g.nz; ++k) yz[g.node(j, k)] = g.y(j) * g.z(k);
  EXPECT_NEAR(gr::continuum::section_flux(g, one), 6.0, 1e-12);
  EXPECT_NEAR(gr::continuum::section_flux(g, yz), 9.0, 1e-12);
  EXPECT_DOUBLE_EQ(gr::continuum::surface_speed(g, yz), 1.0 * 3.0);
}

// The sweep's per-slope answer is the separate run's within the solver
// tolerance, though it starts from another flow (the previous slope's).
TEST(FvChuteSweep, ThreeSlopesMatchThreeSeparateRuns) {
  ScratchDir dir("sweep");
  const std::vector<std::string> slopes = {"0.45", "0.5", "0.55"};
  const auto r = run_process({GR_FV_CHUTE, "--tan-theta", "0.45,0.5,0.55", "--sweep-csv", "s.csv", "-o", "s.h5"},
                             dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  gr::h5::File f((dir / "s.h5").string(), gr::h5::Mode::ReadOnly);
  std::vector<gr::h5::Size> dims;
  const auto v = gr::h5::read_array<double>(f.id(), "sweep/velocity", &dims);
  ASSERT_EQ(dims, (std::vector<gr::h5::Size>{3, 41, 50}));
  const auto tan = gr::h5::read_array<double>(f.id(), "sweep/tan_theta");
  const auto flux = gr::h5::read_array<double>(f.id(), "sweep/flux");
  const auto iterations = gr::h5::read_array<double>(f.id(), "sweep/iterations");
  const auto coarse = gr::h5::read_array<double>(f.id(), "sweep/coarse_iterations");
  EXPECT_EQ(tan, (std::vector<double>{0.45, 0.5, 0.55}));
  // Warm starts skip grid sequencing and need fewer iterations than the cold
  // first slope on all its grids (on the fine grid alone the sequenced cold
  // start needs about as many: measured 9 against 11 and 10).
  EXPECT_GT(coarse[0], 0.0);
  EXPECT_EQ(coarse[1], 0.0);
  EXPECT_LT(iterations[2], iterations[0] + coarse[0]);
  const gr::continuum::ChuteGrid grid(41, 50, 20, 20);
  for (std::size_t i = 0; i < slopes.size(); ++i) {
    const std::string out = "one" + std::to_string(i) + ".h5";
    const auto one = run_process({GR_FV_CHUTE, "--tan-theta", slopes[i], "-o", out}, dir.path());
    ASSERT_EQ(one.exit_code, 0) << one.err;
    gr::h5::File fo((dir / out).string(), gr::h5::Mode::ReadOnly);
    const auto vo = gr::h5::read_array<double>(fo.id(), "velocity");
    double diff = 0, ref = 0;
    for (std::size_t n = 0; n < vo.size(); ++n) {
      diff += std::pow(v[i * vo.size() + n] - vo[n], 2);
      ref += vo[n] * vo[n];
    }
    EXPECT_GT(ref, 0.0);
    // Both stop at a relative change of 1e-8 and a relative residual of 1e-6.
    EXPECT_LT(std::sqrt(diff / ref), 1e-6) << "tan " << slopes[i];
    EXPECT_NEAR(flux[i], gr::continuum::section_flux(grid, vo), 1e-6 * flux[i]);
    if (i + 1 == slopes.size()) {
      EXPECT_EQ(gr::h5::read_array<double>(f.id(), "velocity"),
                std::vector<double>(v.begin() + 2 * vo.size(), v.end()));
    }
  }
  const std::string csv = gr::testing::slurp(dir / "s.csv");
  EXPECT_EQ(csv.rfind("tan_theta,flux,surface_speed,", 0), 0u) << csv;
  EXPECT_NE(csv.find("\n0.55,"), std::string::npos) << csv;
}

TEST(FvChuteSweep, BadRangesAreBadInputNamingTheOption) {
  ScratchDir dir("sweep");
  for (const char* text : {"0.4:0.6:0", "0.6:0.4:0.01", "0.4:0.6:-1", "x:0.6:0.1", "0.4,abc"}) {
    const auto r = run_process({GR_FV_CHUTE, "--tan-theta", text, "-o", "c.h5"}, dir.path());
    EXPECT_EQ(r.exit_code, 2) << text << ": " << r.err;
    EXPECT_NE(r.err.find("--tan-theta: "), std::string::npos) << r.err;
  }
  // Sweep-only options without a sweep, and a DEM comparison of a sweep.
  EXPECT_EQ(run_process({GR_FV_CHUTE, "--no-warm-start", "-o", "c.h5"}, dir.path()).exit_code, 2);
  const auto cmp = run_process({GR_FV_CHUTE, "--tan-theta", "0.4,0.5", "--compare", "x.h5", "-o", "c.h5"}, dir.path());
  EXPECT_EQ(cmp.exit_code, 2) << cmp.err;
  EXPECT_NE(cmp.err.find("--compare"), std::string::npos) << cmp.err;
  // A slope of the sweep above the law's largest friction: no steady state, before any solve.
  const auto steep = run_process({GR_FV_CHUTE, "--tan-theta", "0.5,2", "-o", "c.h5"}, dir.path());
  EXPECT_EQ(steep.exit_code, 5) << steep.err;
  EXPECT_NE(steep.err.find("tan(theta) = 2"), std::string::npos) << steep.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "c.h5"));
}

}  // namespace
