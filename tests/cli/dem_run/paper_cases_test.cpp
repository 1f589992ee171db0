// Every case file in cases/ parses and validates, and every one of the 107
// paper cases (and their reduced variants) starts: the full preparation
// (walls, insertion of all N particles, pair list) and a few time steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "dem/case_config.hpp"
#include "dem/simulation.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> case_files(const std::string& folder) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(GR_SOURCE_DIR) / "cases" / folder))
    if (e.path().extension() == ".ini") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(PaperCases, AllOneHundredSevenExistAndValidate) {
  const auto paper = case_files("paper");
  ASSERT_EQ(paper.size(), 107u);
  for (const auto& p : paper) {
    const auto c = gr::dem::load_case_file(p.string(), {});
    EXPECT_EQ(c.config.kappa, 3.2e6) << p;
    EXPECT_EQ(c.config.restitution, 0.24) << p;
    EXPECT_EQ(c.config.dt_over_tc, 0.06) << p;
  }
  EXPECT_EQ(case_files("reduced").size(), 107u);
  for (const auto& p : case_files("reduced")) EXPECT_NO_THROW(gr::dem::load_case_file(p.string(), {})) << p;
  for (const auto& p : case_files("small")) EXPECT_NO_THROW(gr::dem::load_case_file(p.string(), {})) << p;
}

// Starting is the expensive part of a check (insertion of up to 115619
// particles); two steps then exercise the force loop on the prepared state.
void expect_starts(const fs::path& p) {
  const auto c = gr::dem::load_case_file(p.string(), {});
  gr::dem::Simulation sim(c.config, 1);
  for (int k = 0; k < 2; ++k) sim.step();
  std::size_t free = 0;
  for (auto kind : sim.state().particles.kind) free += kind == gr::dem::Free;
  EXPECT_EQ(static_cast<std::int64_t>(free), c.config.n_particles) << p;
  EXPECT_GT(sim.state().pairs.size(), 0u) << p;
}

TEST(PaperCases, EveryPaperCaseStarts) {
  for (const auto& p : case_files("paper")) {
    SCOPED_TRACE(p.filename().string());
    expect_starts(p);
  }
}

TEST(PaperCases, EveryReducedAndSmallCaseStarts) {
  for (const char* folder : {"reduced", "small"}) {
    for (const auto& p : case_files(folder)) {
      SCOPED_TRACE(p.filename().string());
      expect_starts(p);
    }
  }
}

}  // namespace
