// common/hdf5_file: per-dataset checksums. Every dataset
// the layer writes carries checksum_fnv1a; every whole read verifies it; the
// hash follows appended and dropped rows; a file marked checksummed must have
// one on every dataset; check_format reads the version. A DeflateScope
// compresses the whole arrays written under it, losslessly.
#include "common/hdf5_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "common/fingerprint.hpp"
#include "support/subprocess.hpp"

namespace {

using gr::testing::ScratchDir;
namespace h5 = gr::h5;

std::string stored(h5::Location f, const std::string& path) {
  const h5::Handle d = h5::open_dataset(f, path);
  return h5::read_string_attribute(d.id(), h5::kChecksumAttribute);
}

template <class T>
std::string hash_of(const std::vector<T>& v) {
  gr::Fingerprint h;
  h.add(v);
  return h.hex();
}

// Changes the values of a dataset but puts its old checksum back: what a
// damaged byte in the data looks like to a reader.
void alter_keeping_checksum(h5::Location f, const std::string& path, const std::vector<double>& values) {
  const std::string old = stored(f, path);
  h5::write_array(f, path, values, {values.size()});
  const h5::Handle d = h5::open_dataset(f, path);
  h5::write_attribute(d.id(), h5::kChecksumAttribute, old);
}

std::string io_error_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const gr::IoError& e) {
    return e.what();
  }
  return "(no IoError)";
}

TEST(Hdf5Checksum, EveryWrittenDatasetCarriesTheHashOfItsStoredValues) {
  ScratchDir dir("h5sum");
  h5::File f((dir / "a.h5").string(), h5::Mode::Truncate);
  const std::vector<double> v = {1.5, -0.0, 3.25};
  h5::write_array(f.id(), "g/v", v, {3});
  // write_array stores +0 for -0, and the checksum is of what is stored.
  EXPECT_EQ(stored(f.id(), "g/v"), hash_of(std::vector<double>{1.5, 0.0, 3.25}));
  h5::write_array_bitwise(f.id(), "g/w", v, {3});
  EXPECT_EQ(stored(f.id(), "g/w"), hash_of(v));
  h5::write_array(f.id(), "g/u8", std::vector<std::uint8_t>{1, 2, 250}, {3});
  EXPECT_EQ(stored(f.id(), "g/u8"), hash_of(std::vector<std::uint8_t>{1, 2, 250}));
  h5::write_string(f.id(), "text", "[system]\ndimension = 2\n");
  EXPECT_EQ(stored(f.id(), "text"), hash_of(std::vector<char>{'[', 's', 'y', 's', 't', 'e', 'm', ']', '\n', 'd', 'i',
                                                              'm', 'e', 'n', 's', 'i', 'o', 'n', ' ', '=', ' ', '2',
                                                              '\n'}));
  EXPECT_EQ(h5::read_array<double>(f.id(), "g/w"), v);
  EXPECT_EQ(h5::read_string(f.id(), "text"), "[system]\ndimension = 2\n");
  f.close();
}

TEST(Hdf5Checksum, AlteredValuesAreReportedNamingFileAndDataset) {
  ScratchDir dir("h5bad");
  const std::string path = (dir / "a.h5").string();
  h5::File f(path, h5::Mode::Truncate);
  h5::write_array(f.id(), "fields/planar/mu", std::vector<double>{0.3, 0.4}, {2});
  alter_keeping_checksum(f.id(), "fields/planar/mu", {0.3, 0.41});
  const std::string e = io_error_of([&] { h5::read_array<double>(f.id(), "fields/planar/mu"); });
  EXPECT_NE(e.find(path + ": damaged file: fields/planar/mu: checksum mismatch"), std::string::npos) << e;
  // Relative to a group, the message still names the full path.
  const h5::Handle g = h5::open_group(f.id(), "fields/planar");
  const std::string e2 = io_error_of([&] { h5::read_array_shaped<double>(g.id(), "mu", {2}); });
  EXPECT_NE(e2.find("damaged file: fields/planar/mu"), std::string::npos) << e2;
  // A read as another type (float of a float64 dataset) is checked on the stored bytes.
  EXPECT_NE(io_error_of([&] { h5::read_array<float>(f.id(), "fields/planar/mu"); }).find("checksum mismatch"),
            std::string::npos);
  // A checksum that is not 16 hex digits is damage too.
  {
    const h5::Handle d = h5::open_dataset(f.id(), "fields/planar/mu");
    h5::write_attribute(d.id(), h5::kChecksumAttribute, std::string("xyz"));
  }
  EXPECT_NE(io_error_of([&] { h5::read_array<double>(f.id(), "fields/planar/mu"); }).find("not 16 hex digits"),
            std::string::npos);
  f.close();
}

TEST(Hdf5Checksum, AppendedAndDroppedRowsKeepTheChecksumTrue) {
  ScratchDir dir("h5rows");
  h5::File f((dir / "a.h5").string(), h5::Mode::Truncate);
  h5::create_extendible<double>(f.id(), "t", {2}, 4);
  EXPECT_EQ(stored(f.id(), "t"), hash_of(std::vector<double>{}));
  h5::append_rows<double>(f.id(), "t", {1, 2, 3, 4});
  h5::append_rows<double>(f.id(), "t", {5, 6});
  EXPECT_EQ(stored(f.id(), "t"), hash_of(std::vector<double>{1, 2, 3, 4, 5, 6}));
  h5::verify_checksum(f.id(), "t");
  h5::set_rows(f.id(), "t", 2);
  EXPECT_EQ(stored(f.id(), "t"), hash_of(std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(h5::read_array<double>(f.id(), "t"), (std::vector<double>{1, 2, 3, 4}));
  // The streaming check sees damage in rows read one at a time.
  {
    const h5::Handle d = h5::open_dataset(f.id(), "t");
    h5::write_attribute(d.id(), h5::kChecksumAttribute, hash_of(std::vector<double>{1, 2, 3, 5}));
  }
  EXPECT_NE(io_error_of([&] { h5::verify_checksum(f.id(), "t"); }).find("damaged file: t: checksum mismatch"),
            std::string::npos);
  f.close();
}

TEST(Hdf5Checksum, AMarkedFileSaysSoAndItsVirtualViewsAreExempt) {
  ScratchDir dir("h5mark");
  h5::File f((dir / "a.h5").string(), h5::Mode::Truncate);
  h5::create_extendible<double>(f.id(), "src", {3}, 1);
  h5::append_rows<double>(f.id(), "src", {1, 2, 3});
  h5::create_row_view(f.id(), "view", "src", 0);  // a view has no checksum of its own
  EXPECT_FALSE(h5::is_checksummed(f.id()));
  h5::mark_checksummed(f.id());
  EXPECT_TRUE(h5::is_checksummed(f.id()));
  const h5::Handle g = h5::ensure_group(f.id(), "deep/group");
  EXPECT_TRUE(h5::is_checksummed(g.id()));  // asked of any location in the file
  h5::write_array(f.id(), "fresh", std::vector<double>{8}, {1});
  EXPECT_EQ(h5::read_array<double>(f.id(), "fresh"), std::vector<double>{8});
  EXPECT_EQ(h5::read_array<double>(f.id(), "view"), (std::vector<double>{1, 2, 3}));
  f.close();
}

TEST(Hdf5Checksum, MissingChecksumInAMarkedFileIsDamage) {
  // A checksum that cannot be read is damage, never skipped.
  ScratchDir dir("h5missing");
  const std::string path = (dir / "a.h5").string();
  {
    h5::File f(path, h5::Mode::Truncate);
    h5::mark_checksummed(f.id());
    h5::write_array(f.id(), "a", std::vector<double>{1}, {1});
    f.close();
  }
  {
    h5::File f(path, h5::Mode::ReadWrite);
    const h5::Handle d = h5::open_dataset(f.id(), "a");
    h5::write_attribute(d.id(), h5::kChecksumAttribute, 5LL);
    f.close();
  }
  h5::File f(path, h5::Mode::ReadOnly);
  EXPECT_NE(io_error_of([&] { h5::read_array<double>(f.id(), "a"); }).find(path), std::string::npos);
}

TEST(Hdf5Checksum, FormatVersionIsReadAndUnknownOnesRefused) {
  ScratchDir dir("h5format");
  const std::string path = (dir / "a.h5").string();
  h5::File f(path, h5::Mode::Truncate);
  EXPECT_EQ(h5::check_format(f.id(), "fields file", 2), 1);  // no attribute: version 1
  h5::write_attribute(f.id(), "format", 2LL);
  EXPECT_EQ(h5::check_format(f.id(), "fields file", 2), 2);
  h5::write_attribute(f.id(), "format", 3LL);
  EXPECT_NE(io_error_of([&] { h5::check_format(f.id(), "fields file", 2); })
                .find(path + ": fields file format 3 is not one this build reads (1 to 2)"),
            std::string::npos);
  h5::write_attribute(f.id(), "format", 0LL);
  EXPECT_NE(io_error_of([&] { h5::check_format(f.id(), "fields file", 2); }).find("format 0"), std::string::npos);
  h5::write_attribute(f.id(), "format", std::string("two"));
  EXPECT_NE(io_error_of([&] { h5::check_format(f.id(), "fields file", 2); }).find("not an integer"),
            std::string::npos);
  f.close();
}

// Checkpoints are written under a DeflateScope (dem/checkpoint.cpp) so that
// a campaign can commit them: the arrays must come back bit for bit (-0 and a
// NaN's payload included), carry the checksum of their values, and take less
// room than the same arrays written contiguously.
TEST(Hdf5Deflate, ArraysUnderADeflateScopeComeBackBitForBitAndTakeLessRoom) {
  ScratchDir dir("h5deflate");
  std::vector<double> v(20000, 0.0);  // a 2D checkpoint's out-of-plane arrays are zeros like these
  for (std::size_t k = 0; k < v.size(); k += 7) v[k] = std::sin(0.001 * static_cast<double>(k));
  v[3] = -0.0;
  v[5] = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t payload;
  std::memcpy(&payload, &v[5], sizeof payload);
  payload |= 0x5a5;  // a NaN with a payload of its own
  std::memcpy(&v[5], &payload, sizeof payload);
  const std::vector<std::int32_t> small = {1, -2, 3};  // under 256 values: stays contiguous either way

  auto write = [&](const std::string& name, bool deflated) {
    const std::string path = (dir / name).string();
    h5::File f(path, h5::Mode::Truncate);
    if (deflated) {
      const h5::DeflateScope scope;
      h5::write_array_bitwise(f.id(), "g/v", v, {v.size()});
      h5::write_array(f.id(), "g/rows", std::vector<double>(4000, 2.5), {1000, 4});
      h5::write_array_bitwise(f.id(), "g/small", small, {small.size()});
    } else {
      h5::write_array_bitwise(f.id(), "g/v", v, {v.size()});
      h5::write_array(f.id(), "g/rows", std::vector<double>(4000, 2.5), {1000, 4});
      h5::write_array_bitwise(f.id(), "g/small", small, {small.size()});
    }
    f.close();
    return path;
  };
  const std::string plain = write("plain.h5", false);
  const std::string deflated = write("deflated.h5", true);
  EXPECT_LT(std::filesystem::file_size(deflated), std::filesystem::file_size(plain) / 3)
      << "the deflated file is not markedly smaller";

  h5::File f(deflated, h5::Mode::ReadOnly);
  const std::vector<double> back = h5::read_array<double>(f.id(), "g/v");  // verifies the checksum
  ASSERT_EQ(back.size(), v.size());
  EXPECT_EQ(std::memcmp(back.data(), v.data(), v.size() * sizeof(double)), 0) << "not bit for bit";
  EXPECT_EQ(stored(f.id(), "g/v"), hash_of(v));
  h5::Dims dims;
  EXPECT_EQ(h5::read_array<double>(f.id(), "g/rows", &dims), std::vector<double>(4000, 2.5));
  EXPECT_EQ(dims, (h5::Dims{1000, 4}));
  EXPECT_EQ(h5::read_array<std::int32_t>(f.id(), "g/small"), small);
  f.close();

  // The scope ends with its object: what is written after it is contiguous again.
  {
    const h5::DeflateScope outer;
    { const h5::DeflateScope inner; }
    const std::string still = write("nested.h5", false);  // inside `outer`
    EXPECT_LT(std::filesystem::file_size(still), std::filesystem::file_size(plain) / 3) << "an inner scope's end "
                                                                                             "ended the outer one";
  }
  const std::string after = write("after.h5", false);
  EXPECT_EQ(std::filesystem::file_size(after), std::filesystem::file_size(plain));
}

}  // namespace
