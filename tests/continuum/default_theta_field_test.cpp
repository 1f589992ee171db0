// Where fv-chute looks for its default Theta field, and in which order: beside
// the executable first (build tree and install alike), then the compiled-in
// build-tree and install directories; the first file that exists wins.
#include "continuum/default_theta_field.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/subprocess.hpp"

namespace {

using namespace gr::continuum;

TEST(DefaultThetaField, CandidatesStartBesideTheExecutable) {
  const auto c = default_theta_field_candidates("/opt/gr/bin");
  ASSERT_GE(c.size(), 2u);
  EXPECT_EQ(c[0], std::string("/opt/gr/share/granular-rheology/") + kDefaultThetaFieldName);
  // The build tree's copy (this test binary was built in it) is the second.
  const std::string build_tree = std::filesystem::path(GR_FV_CHUTE).parent_path().parent_path().string();
  EXPECT_EQ(c[1], build_tree + "/share/granular-rheology/" + kDefaultThetaFieldName);
  // Without an executable directory the compiled-in ones remain.
  EXPECT_EQ(default_theta_field_candidates("").front(), c[1]);
}

TEST(DefaultThetaField, TheFirstExistingFileWins) {
  gr::testing::ScratchDir dir("theta-default");
  const std::string a = (dir / "a.h5").string(), b = (dir / "b.h5").string(), sub = (dir / "sub").string();
  std::filesystem::create_directory(sub);  // a directory is not a field file
  std::ofstream(b) << "x";
  EXPECT_EQ(first_existing_file({a, sub, b}), b);
  std::ofstream(a) << "x";
  EXPECT_EQ(first_existing_file({a, sub, b}), a);
  EXPECT_FALSE(first_existing_file({sub, (dir / "none").string()}).has_value());
}

TEST(DefaultThetaField, TheBuildTreeHoldsACopyOfTheCommittedField) {
  const std::string copy = default_theta_field_candidates("")[0];
  ASSERT_TRUE(std::filesystem::is_regular_file(copy)) << copy;
  const auto committed = std::filesystem::path(GR_SOURCE_DIR) / "results/inclined-chute/tan0.5/lines.fields.h5";
  EXPECT_EQ(std::filesystem::file_size(copy), std::filesystem::file_size(committed));
}

}  // namespace
