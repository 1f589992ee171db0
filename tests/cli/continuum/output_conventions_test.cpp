// Every dataset that fv-chute and fv-planar write has a unit of the project's
// vocabulary and a description, NaN only with a `nan_means`, no -0, UTF-8
// strings (docs/file-formats.md); the fv-planar CSV has its units line.
#include <gtest/gtest.h>

#include "support/conventions.hpp"

namespace {

using gr::testing::check_h5_conventions;
using gr::testing::run_process;
using gr::testing::ScratchDir;

const std::string kChuteRun = std::string(GR_SOURCE_DIR) + "/golden/dem/inclined3d.run.h5";
const std::string kPlanarFields =
    std::string(GR_SOURCE_DIR) + "/golden/fit/S3-16-2d-mup0.4-shear_gravity.seed1.fields.h5";

void solve_and_check(const std::vector<std::string>& options) {
  ScratchDir dir("fvconv");
  std::vector<std::string> argv = {GR_FV_CHUTE};
  argv.insert(argv.end(), options.begin(), options.end());
  argv.insert(argv.end(), {"-o", "c.h5"});
  const auto r = run_process(argv, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto c = check_h5_conventions({"c.h5"}, {}, dir.path());
  EXPECT_EQ(c.exit_code, 0) << c.out << c.err;
}

TEST(FvChuteConventions, LocalNewton) { solve_and_check({"--mu-model", "local", "--ny", "21", "--nz", "25"}); }

TEST(FvChuteConventions, LocalPicard) {
  solve_and_check({"--mu-model", "local", "--method", "picard", "--ny", "21", "--nz", "25", "--tolerance", "1e-6"});
}

// Theta from the DEM and the comparison with it (compare/ holds NaN above the DEM surface).
TEST(FvChuteConventions, ThetaNewtonWithComparison) {
  solve_and_check({"--mu-model", "theta", "--theta-file", kChuteRun, "--compare", kChuteRun, "--W", "10"});
}

TEST(FvChuteConventions, ThetaPicardWithComparison) {
  solve_and_check({"--mu-model", "theta", "--method", "picard", "--theta-file", kChuteRun, "--compare", kChuteRun,
                   "--W", "10", "--ny", "21", "--nz", "25", "--tolerance", "1e-6"});
}

TEST(FvChuteConventions, ThetaConstant) { solve_and_check({"--mu-model", "theta", "--theta-constant", "1e-3"}); }

TEST(FvPlanarConventions, OutputAndCsv) {
  ScratchDir dir("fvpconv");
  const auto r = run_process({GR_FV_PLANAR, kPlanarFields, "-o", "p.h5", "--csv", "p.csv"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto c = check_h5_conventions({"p.h5"}, {}, dir.path());
  EXPECT_EQ(c.exit_code, 0) << c.out << c.err;
  gr::testing::expect_csv_units_line(dir / "p.csv");
}

}  // namespace
