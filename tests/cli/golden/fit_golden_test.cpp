// Golden regression of the rheology fit (docs/golden-files.md):
// `fit` on the golden fields files must reproduce golden/fit/rheology.json.
// The computation is deterministic (fixed bootstrap seed, fixed grid), so the
// stated tolerance is a relative 1e-9 on every number: room for a different
// libm or GSL build, none for a change of method.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/subprocess.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kGolden = fs::path(GR_SOURCE_DIR) / "golden" / "fit";
constexpr double kRelTol = 1e-9;

void expect_close(const nlohmann::json& a, const nlohmann::json& b, const std::string& where) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    EXPECT_LE(std::fabs(x - y), kRelTol * std::max({std::fabs(x), std::fabs(y), 1e-300})) << where << ": " << x << " vs " << y;
  } else if (a.is_object() && b.is_object()) {
    for (auto it = b.begin(); it != b.end(); ++it) {
      ASSERT_TRUE(a.contains(it.key())) << where << "." << it.key();
      expect_close(a.at(it.key()), it.value(), where + "." + it.key());
    }
  } else if (a.is_array() && b.is_array()) {
    ASSERT_EQ(a.size(), b.size()) << where;
    for (std::size_t k = 0; k < a.size(); ++k) expect_close(a[k], b[k], where + "[" + std::to_string(k) + "]");
  } else {
    EXPECT_EQ(a, b) << where;
  }
}

// The golden fields files' names, sorted.
std::vector<std::string> golden_fields_files() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(kGolden))
    if (e.path().string().size() > 10 && e.path().string().rfind(".fields.h5") == e.path().string().size() - 10)
      files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(FitGolden, RefitMatchesGoldenRheology) {
  ASSERT_TRUE(fs::exists(kGolden / "rheology.json")) << "run golden/regenerate_fit.sh";
  const std::vector<std::string> files = golden_fields_files();
  ASSERT_GE(files.size(), 2u);
  gr::testing::ScratchDir dir("fitgolden");
  std::vector<std::string> argv = {GR_FIT};
  argv.insert(argv.end(), files.begin(), files.end());
  for (const char* a : {"--family", "2d-mup0.4", "--p-step", "0.01", "--bootstrap", "20", "--bootstrap-fits", "3",
                        "--seed", "7", "--max-I-error", "0.5", "-o"})
    argv.push_back(a);
  argv.push_back((dir / "rheology.json").string());
  const auto r = gr::testing::run_process(argv, kGolden);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto fresh = nlohmann::json::parse(std::ifstream(dir / "rheology.json"));
  const auto golden = nlohmann::json::parse(std::ifstream(kGolden / "rheology.json"));
  for (const char* key : {"rheology", "collapse", "f", "mu_loc", "phi_of_mu", "regime_slopes"})
    expect_close(fresh.at(key), golden.at(key), key);
  EXPECT_EQ(fresh.at("data").at("points"), golden.at("data").at("points"));
}

// The golden runs are the eight paper-time rows of the 2D mu_p = 0.4 subset
// (every geometry of Table S3): on them p is determined, so the regression
// above pins a resolved exponent, not a scan edge. Both collapse measures
// have their minimum inside the scan, at a positive p, and the law is one
// the continuum loader accepts (it refuses p <= 0).
TEST(FitGolden, GoldenRunsDetermineP) {
  const auto golden = nlohmann::json::parse(std::ifstream(kGolden / "rheology.json"));
  const auto& c = golden.at("collapse");
  EXPECT_FALSE(c.at("minimum_at_edge_of_scan").get<bool>());
  const double chi2 = c.at("p_best_chi2").at("value").get<double>();
  const double fit_free = c.at("p_best_fit_free").at("value").get<double>();
  const auto& scan = c.at("profile").at("p");
  const double lo = scan.front().get<double>(), hi = scan.back().get<double>();
  for (double p : {chi2, fit_free}) {
    EXPECT_GT(p, 0.0);
    EXPECT_GT(p, lo + 0.02) << "minimum at the scan's lower end";
    EXPECT_LT(p, hi - 0.02) << "minimum at the scan's upper end";
  }
  EXPECT_GT(golden.at("rheology").at("p").get<double>(), 0.0);
}

// A choice of how the chi^2 of f is formed (OPTION VALUE): a bad value is
// bad input naming the option, and each good value is recorded in
// rheology.json (collapse.KEY) and changes the chi^2 profile on the golden
// runs (the choice reaches the fit), not the fit-free one.
void check_chi2_choice(const std::string& option, const std::string& key, const std::string& bad,
                       const std::string& value, const std::string& default_value) {
  const std::vector<std::string> files = golden_fields_files();
  ASSERT_GE(files.size(), 2u);
  gr::testing::ScratchDir dir("fit" + key);
  auto fit = [&](const std::string& v, const std::string& out) {
    std::vector<std::string> argv = {GR_FIT};
    argv.insert(argv.end(), files.begin(), files.end());
    for (const char* a : {"--family", "2d-mup0.4", "--p-step", "0.05", "--bootstrap", "2", "--bootstrap-fits", "1",
                          "--max-I-error", "0.5"})
      argv.push_back(a);
    argv.push_back(option);
    argv.push_back(v);
    argv.push_back("-o");
    argv.push_back((dir / out).string());
    return gr::testing::run_process(argv, kGolden);
  };
  auto r = fit(bad, "bad.json");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad.json"));
  r = fit(value, "value.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = fit(default_value, "default.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto chosen = nlohmann::json::parse(std::ifstream(dir / "value.json"));
  const auto by_default = nlohmann::json::parse(std::ifstream(dir / "default.json"));
  EXPECT_EQ(chosen.at("collapse").at(key), value);
  EXPECT_EQ(by_default.at("collapse").at(key), default_value);
  EXPECT_NE(chosen.at("collapse").at("profile").at("chi2_per_dof"),
            by_default.at("collapse").at("profile").at("chi2_per_dof"));
  EXPECT_EQ(chosen.at("collapse").at("profile").at("fit_free"), by_default.at("collapse").at("profile").at("fit_free"));
}

TEST(FitCli, Chi2WeightsAreCheckedRecordedAndUsed) {
  check_chi2_choice("--chi2-weights", "chi2_weights", "bogus", "runs", "points");
}

TEST(FitCli, Chi2ErrorsAreCheckedRecordedAndUsed) {
  check_chi2_choice("--chi2-errors", "chi2_errors", "x", "xy", "y");
}

// --I-range MIN MAX: MIN >= MAX is bad input naming the option, with nothing
// written; a range is recorded (data.I_range) and leaves out the points
// outside it, counted under data.skipped; without it the key is absent.
TEST(FitCli, IRangeIsCheckedRecordedAndLeavesPointsOut) {
  const std::vector<std::string> files = golden_fields_files();
  ASSERT_GE(files.size(), 2u);
  gr::testing::ScratchDir dir("fitrange");
  auto fit = [&](const std::vector<std::string>& range, const std::string& out) {
    std::vector<std::string> argv = {GR_FIT};
    argv.insert(argv.end(), files.begin(), files.end());
    for (const char* a : {"--family", "2d-mup0.4", "--p-step", "0.05", "--bootstrap", "2", "--bootstrap-fits", "1",
                          "--max-I-error", "0.5"})
      argv.push_back(a);
    if (!range.empty()) {
      argv.push_back("--I-range");
      argv.insert(argv.end(), range.begin(), range.end());
    }
    argv.push_back("-o");
    argv.push_back((dir / out).string());
    return gr::testing::run_process(argv, kGolden);
  };
  auto r = fit({"0.01", "0.001"}, "bad.json");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--I-range"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad.json"));
  r = fit({"1e-4", "0.06"}, "range.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = fit({}, "all.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto range = nlohmann::json::parse(std::ifstream(dir / "range.json"));
  const auto all = nlohmann::json::parse(std::ifstream(dir / "all.json"));
  EXPECT_EQ(range.at("data").at("I_range"), nlohmann::json::array({1e-4, 0.06}));
  EXPECT_FALSE(all.at("data").contains("I_range"));
  EXPECT_LT(range.at("data").at("points").get<int>(), all.at("data").at("points").get<int>());
  bool counted = false;
  for (const auto& line : range.at("data").at("skipped"))
    counted = counted || line.get<std::string>().find("I outside [0.0001, 0.06]") != std::string::npos;
  EXPECT_TRUE(counted) << range.at("data").at("skipped");
}

TEST(FitCli, OneRunIsNotACollapse) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(kGolden))
    if (e.path().extension() == ".h5") files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  gr::testing::ScratchDir dir("fitone");
  const auto r = gr::testing::run_process(
      {GR_FIT, files.front(), "--family", "2d-mup0.4", "-o", (dir / "x.json").string()}, kGolden);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("at least two runs"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "x.json"));
}

TEST(FitCli, WrongFamilyAndMissingFileAreBadInput) {
  gr::testing::ScratchDir dir("fitbad");
  auto r = gr::testing::run_process({GR_FIT, "nothing.h5", "--family", "2d-mup0.4"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nothing.h5"), std::string::npos) << r.err;
  r = gr::testing::run_process({GR_FIT, "x.h5", "--family", "4d-mup0.4"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("expected DIMd-mupMU"), std::string::npos) << r.err;
}

}  // namespace
