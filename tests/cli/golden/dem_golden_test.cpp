// Golden regression (docs/golden-files.md): reruns every DEM golden run listed in
// golden/dem/*.json and compares bit for bit, as the determinism contract
// promises: the fingerprint of the final state and every time series of the
// run file. A failure means the physics' bytes changed: if that was intended,
// regenerate with golden/regenerate.sh and say why in the commit message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "coarsegrain/fields_file.hpp"
#include "common/hdf5_file.hpp"
#include "dem/observables.hpp"
#include "support/subprocess.hpp"

namespace {

namespace fs = std::filesystem;
using gr::testing::field;
using gr::testing::run_process;
using gr::testing::ScratchDir;

const fs::path kRoot = GR_SOURCE_DIR;

std::vector<fs::path> manifests() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kRoot / "golden" / "dem"))
    if (e.path().extension() == ".json") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(DemGolden, ThereAreGoldenRunsIn2DAnd3D) {
  int two = 0, three = 0;
  for (const auto& m : manifests()) {
    const auto j = nlohmann::json::parse(std::ifstream(m));
    const std::string c = j.at("case");
    (c.find("2d") != std::string::npos ? two : three) += 1;
  }
  EXPECT_GE(two, 1);
  EXPECT_GE(three, 1);
}

class DemGoldenRun : public ::testing::TestWithParam<fs::path> {};

TEST_P(DemGoldenRun, RerunMatchesBitForBit) {
  const auto j = nlohmann::json::parse(std::ifstream(GetParam()));
  ScratchDir dir("golden");
  std::vector<std::string> argv = {GR_DEM_RUN, "--seed", std::to_string(j.at("seed").get<int>()),
                                   (kRoot / j.at("case").get<std::string>()).string(), "-q", "-o", "run"};
  for (const auto& o : j.at("set")) {
    argv.push_back("--set");
    argv.push_back(o.get<std::string>());
  }
  const auto r = run_process(argv, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(field(r.out, "fingerprint"), j.at("fingerprint").get<std::string>());

  const fs::path golden_file = GetParam().parent_path() / j.at("run_file").get<std::string>();
  gr::h5::File golden(golden_file.string(), gr::h5::Mode::ReadOnly);
  gr::h5::File fresh((dir / "run.run.h5").string(), gr::h5::Mode::ReadOnly);
  for (const auto& col : gr::dem::series_columns()) {
    const std::string path = std::string("timeseries/") + col.name;
    EXPECT_EQ(gr::h5::read_array<double>(fresh.id(), path), gr::h5::read_array<double>(golden.id(), path)) << path;
  }
  // The in-situ coarse-grained fields: bitwise too, every dataset.
  int compared = 0;
  for (const char* group : {gr::coarsegrain::kPlanarGroup, gr::coarsegrain::kLinesGroup}) {
    if (!gr::h5::exists(golden.id(), group)) continue;
    ASSERT_TRUE(gr::h5::exists(fresh.id(), group)) << group;
    if (std::string(group) == gr::coarsegrain::kPlanarGroup) {
      const auto a = gr::coarsegrain::read_planar_series(fresh.id(), group);
      const auto b = gr::coarsegrain::read_planar_series(golden.id(), group);
      EXPECT_EQ(a.bins.means, b.bins.means) << group << "/series";
      EXPECT_EQ(a.bins.counts, b.bins.counts) << group << "/series/bin_count";
      EXPECT_EQ(a.bins.pending, b.bins.pending) << group << "/series/pending";
      EXPECT_EQ(a.time, b.time) << group << "/series/time";
    } else {
      const auto a = gr::coarsegrain::read_line_series(fresh.id(), group);
      const auto b = gr::coarsegrain::read_line_series(golden.id(), group);
      EXPECT_EQ(a.bins.means, b.bins.means) << group << "/series";
      EXPECT_EQ(a.bins.counts, b.bins.counts) << group << "/series/bin_count";
      EXPECT_EQ(a.bins.pending, b.bins.pending) << group << "/series/pending";
      EXPECT_EQ(a.time, b.time) << group << "/series/time";
    }
    for (const char* name : {"z", "phi", "vx", "Txx", "P", "tau", "gamma_dot", "mu", "I", "Theta", "mu_error",
                             "P_error", "Theta_error", "Theta_centre", "Theta_collective", "vx_variance"}) {
      const std::string path = std::string(group) + "/" + name;
      if (!gr::h5::exists(golden.id(), path)) continue;
      EXPECT_EQ(gr::h5::read_array<double>(fresh.id(), path), gr::h5::read_array<double>(golden.id(), path)) << path;
      ++compared;
    }
    EXPECT_EQ(gr::h5::read_array<std::uint8_t>(fresh.id(), std::string(group) + "/cut"),
              gr::h5::read_array<std::uint8_t>(golden.id(), std::string(group) + "/cut"));
  }
  EXPECT_GT(compared, 0) << "golden run without in-situ fields";
  // The case (/case): the same typed values as the golden run's.
  const gr::CaseInfo a = gr::coarsegrain::read_case_info(fresh.id()), b = gr::coarsegrain::read_case_info(golden.id());
  EXPECT_EQ(a.effective, b.effective);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.mu_p, b.mu_p);
  EXPECT_EQ(a.tan_theta, b.tan_theta);
  EXPECT_EQ(a.P_wall, b.P_wall);
}

INSTANTIATE_TEST_SUITE_P(Golden, DemGoldenRun, ::testing::ValuesIn(manifests()),
                         [](const auto& info) {
                           std::string n = info.param.stem().string();
                           for (auto& c : n) if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
