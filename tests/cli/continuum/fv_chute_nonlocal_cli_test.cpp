// fv-chute --mu-model nonlocal from the command line: the fluidity fields and
// parameters are written, bad parameters are bad input naming the option, and
// a warm-started sweep (from the previous slope's fluidity) gives each slope
// the separate run's flow.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/hdf5_file.hpp"
#include "support/subprocess.hpp"

namespace {

using gr::testing::run_process;
using gr::testing::ScratchDir;

TEST(FvChuteNonlocalCli, WritesTheFluidityAndItsParameters) {
  ScratchDir dir("ngf");
  const auto r = run_process({GR_FV_CHUTE, "--mu-model", "nonlocal", "--ngf-A", "0.4", "-o", "n.h5"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  gr::h5::File f((dir / "n.h5").string(), gr::h5::Mode::ReadOnly);
  std::vector<gr::h5::Size> dims;
  const auto g = gr::h5::read_array<double>(f.id(), "cells/fluidity", &dims);
  EXPECT_EQ(dims, (std::vector<gr::h5::Size>{40, 49}));
  const auto gamma = gr::h5::read_array<double>(f.id(), "cells/gamma_dot");
  const auto mu = gr::h5::read_array<double>(f.id(), "cells/mu");
  // The model's kinematics: gamma_dot = g mu in every cell.
  for (std::size_t c = 0; c < g.size(); ++c) EXPECT_NEAR(gamma[c], g[c] * mu[c], 1e-9 * (gamma[c] + 1e-12));
  EXPECT_TRUE(gr::h5::exists(f.id(), "cells/g_loc"));
  EXPECT_TRUE(gr::h5::exists(f.id(), "cells/xi"));
  const auto rg = gr::h5::read_array<double>(f.id(), "history/fluidity_residual");
  ASSERT_FALSE(rg.empty());
  EXPECT_LT(rg.back(), 1e-6);
  EXPECT_EQ(gr::h5::read_string_attribute(f.id(), "mu_model"), "nonlocal");
  EXPECT_EQ(gr::h5::read_string_attribute(f.id(), "method"), "splitting");
  EXPECT_EQ(gr::h5::read_double_attribute(f.id(), "ngf_A"), 0.4);
  EXPECT_EQ(gr::h5::read_double_attribute(f.id(), "ngf_mu_s"), 0.3819);
}

TEST(FvChuteNonlocalCli, BadParametersAreBadInputNamingTheOption) {
  ScratchDir dir("ngf");
  for (const auto& [opt, value] : std::vector<std::pair<std::string, std::string>>{
           {"--ngf-A", "-1"}, {"--ngf-A", "nan"}, {"--ngf-mu-s", "0"}, {"--ngf-b", "inf"},
           {"--ngf-delta-mu", "0"}, {"--ngf-relaxation", "2"}, {"--ngf-anderson", "-3"}}) {
    const auto r = run_process({GR_FV_CHUTE, "--mu-model", "nonlocal", opt, value, "-o", "n.h5"}, dir.path());
    EXPECT_EQ(r.exit_code, 2) << opt << " " << value << ": " << r.err;
    EXPECT_NE(r.err.find(opt), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "n.h5"));
}

TEST(FvChuteNonlocalCli, WarmSweepMatchesSeparateRuns) {
  ScratchDir dir("ngf");
  const std::vector<std::string> grid = {"--ny", "21", "--nz", "25"};
  std::vector<std::string> argv = {GR_FV_CHUTE, "--mu-model", "nonlocal", "--tan-theta", "0.45:0.55:0.05", "-o", "s.h5"};
  argv.insert(argv.end(), grid.begin(), grid.end());
  const auto r = run_process(argv, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  gr::h5::File f((dir / "s.h5").string(), gr::h5::Mode::ReadOnly);
  const auto v = gr::h5::read_array<double>(f.id(), "sweep/velocity");
  const auto iterations = gr::h5::read_array<double>(f.id(), "sweep/iterations");
  const std::vector<std::string> slopes = {"0.45", "0.5", "0.55"};
  double cold_iterations = 0;
  for (std::size_t i = 0; i < slopes.size(); ++i) {
    std::vector<std::string> one = {GR_FV_CHUTE, "--mu-model", "nonlocal", "--tan-theta", slopes[i], "-o", "one.h5"};
    one.insert(one.end(), grid.begin(), grid.end());
    const auto ro = run_process(one, dir.path());
    ASSERT_EQ(ro.exit_code, 0) << ro.err;
    gr::h5::File fo((dir / "one.h5").string(), gr::h5::Mode::ReadOnly);
    const auto vo = gr::h5::read_array<double>(fo.id(), "velocity");
    cold_iterations += static_cast<double>(gr::h5::read_array<double>(fo.id(), "history/change").size());
    double diff = 0, ref = 0;
    for (std::size_t n = 0; n < vo.size(); ++n) {
      diff += std::pow(v[i * vo.size() + n] - vo[n], 2);
      ref += vo[n] * vo[n];
    }
    EXPECT_LT(std::sqrt(diff / ref), 1e-6) << "tan " << slopes[i];
  }
  EXPECT_LT(iterations[0] + iterations[1] + iterations[2], cold_iterations);
}

}  // namespace
