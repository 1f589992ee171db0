// common/hdf5_file: the calls the particle dump needs beyond plain arrays
// (hard links, per-row virtual views, fixed-length ASCII and int32 attributes).
#include "common/hdf5_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/errors.hpp"
#include "support/subprocess.hpp"

namespace {

using gr::testing::ScratchDir;
namespace h5 = gr::h5;

TEST(Hdf5File, HardLinkIsTheSameDatasetAndGrowsWithIt) {
  ScratchDir dir("h5link");
  const std::string path = (dir / "a.h5").string();
  h5::File f(path, h5::Mode::Truncate);
  h5::create_extendible<double>(f.id(), "p/time", {}, 4);
  h5::hard_link(f.id(), "p/time", "q/r/time");
  h5::append_rows<double>(f.id(), "p/time", {0.5, 1.5});
  EXPECT_EQ(h5::read_array<double>(f.id(), "q/r/time"), (std::vector<double>{0.5, 1.5}));
  h5::set_rows(f.id(), "q/r/time", 1);
  EXPECT_EQ(h5::rows(f.id(), "p/time"), 1u);
  EXPECT_THROW(h5::hard_link(f.id(), "p/missing", "q/x"), gr::IoError);
  f.close();
}

TEST(Hdf5File, RowViewShowsOneRowWithoutCopyAndSurvivesRenaming) {
  ScratchDir dir("h5view");
  const std::string part = (dir / "a.h5.part").string();
  {
    h5::File f(part, h5::Mode::Truncate);
    h5::create_extendible<double>(f.id(), "src/value", {2, 3}, 1);
    h5::append_rows<double>(f.id(), "src/value", {0, 1, 2, 3, 4, 5});
    h5::append_rows<double>(f.id(), "src/value", {10, 11, 12, 13, 14, 15});
    h5::create_row_view(f.id(), "views/000001", "src/value", 1);
    h5::create_row_view(f.id(), "views/000000", "/src/value", 0);
    EXPECT_EQ(h5::shape(f.id(), "views/000001"), (h5::Dims{2, 3}));
    EXPECT_THROW(h5::create_row_view(f.id(), "views/000002", "src/value", 2), gr::IoError);
    f.close();
  }
  const std::string path = (dir / "a.h5").string();
  std::filesystem::rename(part, path);
  h5::File f(path, h5::Mode::ReadOnly);
  EXPECT_EQ(h5::read_array<double>(f.id(), "views/000000"), (std::vector<double>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(h5::read_array<double>(f.id(), "views/000001"), (std::vector<double>{10, 11, 12, 13, 14, 15}));
}

TEST(Hdf5File, RowViewNeedsFloat64Source) {
  ScratchDir dir("h5viewtype");
  h5::File f((dir / "a.h5").string(), h5::Mode::Truncate);
  h5::write_array<std::int32_t>(f.id(), "ints", {1, 2}, {2, 1});
  try {
    h5::create_row_view(f.id(), "v", "ints", 0);
    FAIL() << "an int32 source was accepted";
  } catch (const gr::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("a.h5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("float64"), std::string::npos) << e.what();
  }
}

TEST(Hdf5File, FixedAsciiAndInt32Attributes) {
  ScratchDir dir("h5fixed");
  h5::File f((dir / "a.h5").string(), h5::Mode::Truncate);
  h5::Handle g = h5::ensure_group(f.id(), "g");
  h5::write_fixed_ascii_attribute(g.id(), "name", "dem-run");
  h5::write_fixed_ascii_attribute(g.id(), "boundary", std::vector<std::string>{"periodic", "none"});
  h5::write_int32_attribute(g.id(), "dimension", 2);
  EXPECT_EQ(h5::read_string_attribute(g.id(), "name"), "dem-run");
  EXPECT_EQ(h5::read_string_list_attribute(g.id(), "boundary"), (std::vector<std::string>{"periodic", "none"}));
  EXPECT_EQ(h5::read_integer_attribute(g.id(), "dimension"), 2);
  EXPECT_THROW(h5::write_fixed_ascii_attribute(g.id(), "bad", "caf\xc3\xa9"), gr::IoError);
}

TEST(Hdf5File, ScalarDatasetFromEmptyShape) {
  ScratchDir dir("h5scalar");
  h5::File f((dir / "a.h5").string(), h5::Mode::Truncate);
  h5::write_array<double>(f.id(), "p/v", {-0.0}, {});
  EXPECT_EQ(h5::shape(f.id(), "p/v"), h5::Dims{});
  const auto v = h5::read_array_shaped<double>(f.id(), "p/v", {});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_FALSE(std::signbit(v[0]));
}

}  // namespace
