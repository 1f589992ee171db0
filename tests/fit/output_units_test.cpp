// fit's outputs state their units (docs/file-formats.md): rheology.json has a
// top-level "units" map over its sections, rheology.points.csv a `#` units line
// under its header.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/conventions.hpp"

namespace {

namespace fs = std::filesystem;

TEST(FitOutputs, JsonUnitsAndCsvUnitsLine) {
  const fs::path golden = fs::path(GR_SOURCE_DIR) / "golden" / "fit";
  std::vector<std::string> argv = {GR_FIT};
  for (const auto& e : fs::directory_iterator(golden))
    if (e.path().filename().string().find(".fields.h5") != std::string::npos) argv.push_back(e.path().string());
  std::sort(argv.begin() + 1, argv.end());
  gr::testing::ScratchDir dir("fitunits");
  for (const char* a : {"--family", "2d-mup0.4", "--p-step", "0.05", "--bootstrap", "2", "--bootstrap-fits", "0",
                        "-o", "r.json"})
    argv.push_back(a);
  const auto r = gr::testing::run_process(argv, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(std::ifstream(dir / "r.json"));
  ASSERT_TRUE(j.contains("units"));
  const auto& units = j.at("units");
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it.key() == "units" || it.key() == "mu_loc_note") continue;  // the map itself; a text
    if (it.key() == "data") {
      EXPECT_EQ(units.at("data.points"), "1");
      continue;
    }
    ASSERT_TRUE(units.contains(it.key())) << it.key();
    EXPECT_EQ(units.at(it.key()), "1") << it.key();  // every quantity of the rheology is dimensionless
  }
  gr::testing::expect_csv_units_line(dir / "r.points.csv");
}

// A -o into a directory that does not exist fails at once (exit 4, naming
// the path), before the fit, and leaves nothing behind.
TEST(FitOutputs, MissingOutputDirectoryFailsBeforeTheFit) {
  const fs::path golden = fs::path(GR_SOURCE_DIR) / "golden" / "fit";
  std::vector<std::string> argv = {GR_FIT};
  for (const auto& e : fs::directory_iterator(golden))
    if (e.path().filename().string().find(".fields.h5") != std::string::npos) argv.push_back(e.path().string());
  gr::testing::ScratchDir dir("fitnodir");
  for (const char* a : {"--family", "2d-mup0.4", "-o", "no/such/dir/r.json"}) argv.push_back(a);
  const auto r = gr::testing::run_process(argv, dir.path());
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("no/such/dir/r.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not an existing directory"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("family"), std::string::npos) << r.out;  // no fit was reported
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

}  // namespace
