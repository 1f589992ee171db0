// coarsegrain/dump_reader (docs/file-formats.md, "Particle dump" and
// "Integrity"): a dump whose bytes or values were damaged is refused before
// any frame is used, with an error naming the file; a file that is no dump
// is an input error. (The exact round trip of good dumps: dem/h5md_dump_test.)
#include "coarsegrain/dump_reader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <unistd.h>

#include "common/errors.hpp"
#include "common/hdf5_file.hpp"
#include "support/dump_fixture.hpp"

namespace {

namespace fs = std::filesystem;
namespace h5 = gr::h5;
using gr::coarsegrain::DumpReader;

class DumpReaderDamage : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(dir_);
    gr::testing::write_dump(path_, gr::testing::make_dump_fixture(3, false));
    ASSERT_NO_THROW(DumpReader{path_});
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<char> bytes() const {
    std::ifstream in(path_, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  void put_bytes(const std::vector<char>& b) const {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(b.data(), static_cast<std::streamsize>(b.size()));
  }
  // The message of the error reading the file (and its first frame) raises; "" if none.
  template <class Error>
  std::string error_of() const {
    try {
      DumpReader r(path_);
      r.frame(0);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_ = fs::temp_directory_path() / ("gr-dump-reader-" + std::to_string(::getpid()));
  std::string path_ = (dir_ / "run.dump.h5").string();
};

TEST_F(DumpReaderDamage, AFlippedBitInTheFramesFailsTheirChecksum) {
  // The fixture's x velocity of particle id 3 in frame 1 (computed as the
  // fixture does): find its eight bytes in the file and flip the lowest bit.
  const double u = 3.0 + 0.1 * 1;
  const double v = 0.01 * u - 0.02;
  char pattern[sizeof v];
  std::memcpy(pattern, &v, sizeof v);
  std::vector<char> b = bytes();
  const auto it = std::search(b.begin(), b.end(), std::begin(pattern), std::end(pattern));
  ASSERT_NE(it, b.end()) << "the value is not stored as plain bytes";
  *it ^= 1;
  put_bytes(b);
  const std::string e = error_of<gr::IoError>();
  EXPECT_NE(e.find(path_), std::string::npos) << e;
  EXPECT_NE(e.find("velocity/value"), std::string::npos) << e;
  EXPECT_NE(e.find("checksum"), std::string::npos) << e;
}

TEST_F(DumpReaderDamage, ATruncatedFileIsRefused) {
  std::vector<char> b = bytes();
  b.resize(b.size() / 2);
  put_bytes(b);
  EXPECT_THROW(DumpReader{path_}, gr::IoError);
}

TEST_F(DumpReaderDamage, AnUnknownSpeciesIsRefused) {
  {
    // Rewritten through the HDF5 layer, which stores a fresh checksum: the
    // value check must catch it.
    h5::File f(path_, h5::Mode::ReadWrite);
    auto species = h5::read_array<std::int32_t>(f.id(), "particles/all/species");
    species.at(4) = 7;
    h5::write_array(f.id(), "particles/all/species", species, {species.size()});
    f.close();
  }
  const std::string e = error_of<gr::IoError>();
  EXPECT_NE(e.find("species of particle 4 is 7"), std::string::npos) << e;
}

TEST_F(DumpReaderDamage, TimesThatDoNotIncreaseAreRefused) {
  {
    h5::File f(path_, h5::Mode::ReadWrite);
    auto t = h5::read_array<double>(f.id(), "particles/all/position/time");
    t.at(2) = t.at(1);
    // The time dataset is extendible (one row per frame): rewrite its rows in place.
    h5::set_rows(f.id(), "particles/all/position/time", 0);
    h5::append_rows<double>(f.id(), "particles/all/position/time", t);
    f.close();
  }
  const std::string e = error_of<gr::IoError>();
  EXPECT_NE(e.find("position/time is not increasing at frame 2"), std::string::npos) << e;
}

TEST_F(DumpReaderDamage, AFileThatIsNoDumpIsAnInputError) {
  {
    h5::File f(path_, h5::Mode::Truncate);
    h5::write_array(f.id(), "timeseries/t", std::vector<double>{0, 1}, {2});
    f.close();
  }
  EXPECT_THROW(DumpReader{path_}, gr::InputError);
}

}  // namespace
