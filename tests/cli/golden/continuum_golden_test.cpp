// Golden regression of the continuum programs (docs/golden-files.md):
// every entry of golden/continuum/manifest.json is rerun and its listed
// datasets compared with the golden file, to the manifest's stated tolerance
// (relative L2 1e-7 per dataset; NaN must stay NaN where the golden has it).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/hdf5_file.hpp"
#include "support/subprocess.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kRoot = fs::path(GR_SOURCE_DIR);
const fs::path kGolden = kRoot / "golden" / "continuum";
constexpr double kRelTol = 1e-7;

std::string program_path(const std::string& name) {
  if (name == "continuum/fv-chute") return GR_FV_CHUTE;
  if (name == "continuum/fv-planar") return GR_FV_PLANAR;
  throw std::invalid_argument("unknown program " + name);
}

TEST(ContinuumGolden, EveryEntryReproducesItsGoldenFile) {
  const auto manifest = nlohmann::json::parse(std::ifstream(kGolden / "manifest.json"));
  ASSERT_GE(manifest.at("entries").size(), 2u);
  gr::testing::ScratchDir dir("cgolden");
  for (const auto& e : manifest.at("entries")) {
    const std::string name = e.at("name"), output = e.at("output");
    SCOPED_TRACE(name);
    std::vector<std::string> argv = {program_path(e.at("program"))};
    for (const auto& a : e.at("args")) {
      std::string s = a.get<std::string>();
      if (s == "{out}") s = (dir / output).string();
      argv.push_back(s);
    }
    const auto r = gr::testing::run_process(argv, kRoot);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    gr::h5::File fresh((dir / output).string(), gr::h5::Mode::ReadOnly);
    gr::h5::File golden((kGolden / output).string(), gr::h5::Mode::ReadOnly);
    for (const auto& ds : e.at("datasets")) {
      const std::string path = ds;
      const auto a = gr::h5::read_array<double>(fresh.id(), path), b = gr::h5::read_array<double>(golden.id(), path);
      ASSERT_EQ(a.size(), b.size()) << path;
      double num = 0, den = 0;
      for (std::size_t i = 0; i < a.size(); ++i) {
        if (std::isnan(b[i])) {
          EXPECT_TRUE(std::isnan(a[i])) << path << "[" << i << "]";
          continue;
        }
        num += (a[i] - b[i]) * (a[i] - b[i]);
        den += b[i] * b[i];
      }
      EXPECT_LE(std::sqrt(num), kRelTol * std::sqrt(den) + 1e-300) << path;
    }
  }
}

}  // namespace
