// fv-chute from the command line: a solve writes its file; impossible input
// and non-convergence end with their own exit codes and say why, writing
// nothing.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/hdf5_file.hpp"
#include "support/subprocess.hpp"

namespace {

using gr::testing::run_process;
using gr::testing::ScratchDir;

TEST(FvChuteCli, ThetaModelSolvesAndWritesTheFields) {
  ScratchDir dir("fv");
  const auto r = run_process({GR_FV_CHUTE, "--mu-model", "theta", "--theta-constant", "1e-3", "-o", "c.h5"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  gr::h5::File f((dir / "c.h5").string(), gr::h5::Mode::ReadOnly);
  std::vector<hsize_t> dims;
  const auto v = gr::h5::read_array<double>(f.id(), "velocity", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{41, 50}));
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
  EXPECT_EQ(run_process({GR_FV_CHUTE, "--mu-model", "theta"}, dir.path()).exit_code, 2);
}

}  // namespace
