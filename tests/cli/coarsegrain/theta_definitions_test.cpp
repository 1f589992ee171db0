// The temperature definitions against the exact Lees-Edwards reference
// (docs/coarse-graining.md, "Temperature: two definitions"): a real
// 2D Lees-Edwards run of cases/small/lees-edwards2d-small.ini (I ~ 0.3, a box
// 80 d long so that each plane holds ~70 disks), coarse-grained from its
// dumps by theta-check, the same library as dem-run's in-situ fields.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "cli_support.hpp"

namespace {

using namespace gr::testing;
using namespace gr::testing::cg;

// The one data row of theta-check's CSV, by column name (line 2 is the units).
std::map<std::string, std::string> read_row(const std::string& path) {
  std::ifstream in(path);
  std::string header, units, row;
  std::getline(in, header);
  std::getline(in, units);
  std::getline(in, row);
  EXPECT_EQ(units.rfind("# ", 0), 0u) << units;
  std::map<std::string, std::string> out;
  std::stringstream h(header), r(row);
  std::string name, value;
  while (std::getline(h, name, ',') && std::getline(r, value, ',')) out[name] = value;
  return out;
}

TEST(ThetaDefinitions, TheCentreDefinitionIsCloserToTheImposedProfileThanThePapers) {
  ScratchDir dir("theta-le");
  const std::string c = std::string(GR_SOURCE_DIR) + "/cases/small/lees-edwards2d-small.ini";
  const auto run = dem_run(dir, c, "le",
                           {"--set", "output.dump_every=1", "--set", "run.n_out=80", "--set",
                            "prepare.compaction_time=8"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto check = run_process({GR_THETA_CHECK, "le.run.h5", "-o", "row.csv"}, dir.path());
  ASSERT_EQ(check.exit_code, 0) << check.err;
  auto row = read_row((dir / "row.csv").string());
  auto num = [&](const std::string& k) {
    EXPECT_TRUE(row.count(k)) << k;
    return std::stod(row[k]);
  };
  const double I = num("I"), ref = num("Theta_imposed"), paper = num("Theta_paper"), centre = num("Theta_centre");
  const double excess = num("predicted_paper_excess");
  SCOPED_TRACE(check.out);
  // The regime of the claim: dense, fast enough that the mean-flow difference
  // across a disk matters, and sheared long enough to be averaged.
  EXPECT_GT(I, 0.2);
  EXPECT_LT(I, 0.4);
  EXPECT_GT(num("strain"), 4.0);
  // The paper's definition is biased high against the imposed profile ...
  EXPECT_GT(paper, ref);
  // ... by the mean-flow difference across a disk: its excess over the centre
  // definition is gamma_dot^2 <dz^2> / P (r^2/4 for a disk) within 20%.
  EXPECT_NEAR((paper - centre) / excess, 1.0, 0.2);
  // The centre definition is the closer one (in this box; in a box half as
  // long the finite plane mean takes as much off: results/theta-definitions).
  EXPECT_LT(std::fabs(centre - ref), std::fabs(paper - ref));
}

TEST(ThetaDefinitions, RefusesARunThatIsNotLeesEdwards) {
  ScratchDir dir("theta-no-le");
  const std::string c = write_case(dir, "shear.ini",
                                   case_2d("simple_shear", "P_wall_over_P0 = 1\nV_wall_over_V0 = 0.2\n", 100, 3,
                                           "[prepare]\ncompaction_time = 2\n[output]\ndump_every = 1\n"));
  ASSERT_EQ(dem_run(dir, c, "s").exit_code, 0);
  const auto check = run_process({GR_THETA_CHECK, "s.run.h5"}, dir.path());
  EXPECT_EQ(check.exit_code, 2) << check.err;
  EXPECT_NE(check.err.find("not a lees_edwards run"), std::string::npos) << check.err;
}

}  // namespace
