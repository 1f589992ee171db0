// A damaged checkpoint is reported (exit 4 naming the file and
// the dataset), never restarted from and never a crash. A deterministic fuzz
// (seeded mt19937_64) mutates a small fresh checkpoint a few hundred times:
// bit flips in the file's bytes, truncations, and values written through the
// HDF5 layer (out-of-range indices, NaN positions, phase 77, kind 200,
// step 2^62, wrong lengths); every restart must end with exit 0, 2, 3 or 4.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "common/hdf5_file.hpp"
#include "dem/checkpoint.hpp"
#include "support/subprocess.hpp"
#include "support/tiny_case.hpp"

namespace {

using gr::testing::run_process;
using gr::testing::ScratchDir;
namespace fs = std::filesystem;
namespace h5 = gr::h5;

const std::string kDemRun = GR_DEM_RUN;

const char* const kCase = gr::testing::kTinyShear2dCase;

// A pristine checkpoint a few steps before the end of the run, so a restart
// from it is quick.
class CheckpointFuzz : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir("ckpt-fuzz");
    {
      std::ofstream f(*dir_ / "case.ini");
      f << kCase;
    }
    const auto full = run_process({kDemRun, "case.ini", "-q", "--threads", "1", "-o", "full"}, dir_->path());
    ASSERT_EQ(full.exit_code, 0) << full.err;
    const long steps = std::stol(gr::testing::field(full.out, "steps"));
    const auto part = run_process(
        {kDemRun, "case.ini", "-q", "--threads", "1", "-o", "c", "--max-steps", std::to_string(steps - 5)},
        dir_->path());
    ASSERT_EQ(part.exit_code, 0) << part.err;
    ASSERT_TRUE(fs::exists(*dir_ / "c.ckpt.h5"));
    fs::copy_file(*dir_ / "c.ckpt.h5", *dir_ / "pristine.ckpt.h5");
    fs::copy_file(*dir_ / "c.run.h5", *dir_ / "pristine.run.h5");
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }

  // Fresh copies of the pristine files under the prefix "c". The previous
  // checkpoint is removed, so that --restart has only the damaged one (with
  // it, --restart falls back to it: DemRunRestart tests that).
  static void reset() {
    fs::remove(*dir_ / "c.ckpt.prev.h5");
    fs::copy_file(*dir_ / "pristine.ckpt.h5", *dir_ / "c.ckpt.h5", fs::copy_options::overwrite_existing);
    fs::copy_file(*dir_ / "pristine.run.h5", *dir_ / "c.run.h5", fs::copy_options::overwrite_existing);
  }
  static gr::testing::ProcessResult restart() {
    return run_process({kDemRun, "case.ini", "-q", "--threads", "1", "-o", "c", "--restart"}, dir_->path());
  }
  static std::string ckpt() { return (*dir_ / "c.ckpt.h5").string(); }

  static ScratchDir* dir_;
};
ScratchDir* CheckpointFuzz::dir_ = nullptr;

// Rewrites one dataset through the HDF5 layer and re-seals the file (the
// rewrite drops the dataset's checksum), so the structural checks are the
// ones that must catch the damage.
template <class T, class Edit>
void rewrite(const std::string& file, const std::string& path, Edit edit, bool reseal = true) {
  {
    h5::File f(file, h5::Mode::ReadWrite);
    std::vector<T> v = h5::read_array<T>(f.id(), path);
    edit(v);
    h5::write_array_bitwise(f.id(), path, v, {v.size()});
    f.close();
  }
  if (reseal) gr::dem::seal_checkpoint(file);
}

void set_integer(const std::string& file, std::size_t index, std::int64_t value) {
  rewrite<std::int64_t>(file, "scalars/integers", [&](auto& v) { v.at(index) = value; });
}

TEST_F(CheckpointFuzz, PristineCheckpointRestarts) {
  reset();
  const auto r = restart();
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(CheckpointFuzz, ChangedValueUnderAKeptChecksumIsReported) {
  reset();
  {
    h5::File f(ckpt(), h5::Mode::ReadWrite);
    const h5::Handle d = h5::open_dataset(f.id(), "particles/vx");
    const std::string sum = h5::read_string_attribute(d.id(), "checksum_fnv1a");
    auto v = h5::read_array<double>(f.id(), "particles/vx");
    v[3] += 1e-9;
    h5::write_array_bitwise(f.id(), "particles/vx", v, {v.size()});
    const h5::Handle d2 = h5::open_dataset(f.id(), "particles/vx");
    h5::write_attribute(d2.id(), "checksum_fnv1a", sum);
    f.close();
  }
  gr::dem::seal_checkpoint(ckpt());
  const auto r = restart();
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("c.ckpt.h5: damaged file: particles/vx: checksum mismatch"), std::string::npos) << r.err;
}

TEST_F(CheckpointFuzz, UnsealedChangeFlippedBitAndTruncationAreReported) {
  reset();
  rewrite<double>(ckpt(), "particles/vx", [](auto& v) { v[0] = 0.5; }, /*reseal=*/false);
  auto r = restart();
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("c.ckpt.h5: damaged checkpoint: the file's checksum or length does not match"),
            std::string::npos)
      << r.err;

  reset();
  {
    std::fstream f(ckpt(), std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(4000);
    char c = 0;
    f.read(&c, 1);
    c ^= 0x10;
    f.seekp(4000);
    f.write(&c, 1);
  }
  r = restart();
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("damaged checkpoint"), std::string::npos) << r.err;

  reset();
  fs::resize_file(ckpt(), fs::file_size(ckpt()) / 2);
  r = restart();
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("damaged checkpoint"), std::string::npos) << r.err;

  reset();
  fs::resize_file(ckpt(), 100);
  r = restart();
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("neither sealed nor an HDF5 file"), std::string::npos) << r.err;
}

struct Named {
  const char* dataset;  // what the message must name
  std::function<void(const std::string&)> damage;
};

TEST_F(CheckpointFuzz, EachStructuralDamageIsExit4NamingTheDataset) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Named> cases = {
      {"particles/x", [&](const std::string& f) { rewrite<double>(f, "particles/x", [&](auto& v) { v[5] = nan; }); }},
      {"particles/vz", [&](const std::string& f) {
         rewrite<double>(f, "particles/vz", [&](auto& v) { v[0] = std::numeric_limits<double>::infinity(); });
       }},
      {"particles/radius", [&](const std::string& f) { rewrite<double>(f, "particles/radius", [&](auto& v) { v[1] = -1; }); }},
      {"particles/mass", [&](const std::string& f) { rewrite<double>(f, "particles/mass", [&](auto& v) { v.pop_back(); }); }},
      {"particles/kind", [&](const std::string& f) { rewrite<std::uint8_t>(f, "particles/kind", [&](auto& v) { v[2] = 200; }); }},
      {"particles/id", [&](const std::string& f) { rewrite<std::int64_t>(f, "particles/id", [&](auto& v) { v[2] = v[3]; }); }},
      {"particles/z", [&](const std::string& f) { rewrite<double>(f, "particles/z", [&](auto& v) { v[2] = 1e300; }); }},
      {"pairs/j", [&](const std::string& f) { rewrite<std::uint32_t>(f, "pairs/j", [&](auto& v) { v.at(0) = 1u << 30; }); }},
      {"pairs/j", [&](const std::string& f) { rewrite<std::uint32_t>(f, "pairs/j", [&](auto& v) { v.at(0) = 0; }); }},
      {"pairs/i", [&](const std::string& f) { rewrite<std::uint32_t>(f, "pairs/i", [&](auto& v) { v.at(0) += 1; }); }},
      {"pairs/offset", [&](const std::string& f) { rewrite<std::uint32_t>(f, "pairs/offset", [&](auto& v) { v.back() += 7; }); }},
      {"pairs/offset", [&](const std::string& f) { rewrite<std::uint32_t>(f, "pairs/offset", [&](auto& v) { v.pop_back(); }); }},
      {"pairs/as_j_pair", [&](const std::string& f) {
         rewrite<std::uint32_t>(f, "pairs/as_j_pair", [&](auto& v) { v.at(0) = 0xffffffffu; });
       }},
      {"pairs/as_j_offset", [&](const std::string& f) {
         rewrite<std::uint32_t>(f, "pairs/as_j_offset", [&](auto& v) { v.at(1) = 1u << 31; });
       }},
      {"pairs/img_x", [&](const std::string& f) { rewrite<std::int32_t>(f, "pairs/img_x", [&](auto& v) { v.at(0) = 2; }); }},
      {"pairs/xi_y", [&](const std::string& f) { rewrite<double>(f, "pairs/xi_y", [&](auto& v) { v.push_back(0); }); }},
      {"scalars/Lx", [&](const std::string& f) { rewrite<double>(f, "scalars/Lx", [&](auto& v) { v[0] = -12; }); }},
      {"scalars/Lx", [&](const std::string& f) { rewrite<double>(f, "scalars/Lx", [&](auto& v) { v[0] = 1e15; }); }},
      {"scalars/top_wall_z", [&](const std::string& f) { rewrite<double>(f, "scalars/top_wall_z", [&](auto& v) { v[0] = nan; }); }},
      {"scalars/integers", [&](const std::string& f) { set_integer(f, 3, 77); }},                       // phase
      {"scalars/integers", [&](const std::string& f) { set_integer(f, 4, std::int64_t{1} << 62); }},    // step
      {"scalars/integers", [&](const std::string& f) { set_integer(f, 5, -1); }},                       // phase_step
      {"scalars/integers", [&](const std::string& f) { set_integer(f, 7, std::int64_t{1} << 62); }},    // compaction_steps
      {"scalars/integers", [&](const std::string& f) { set_integer(f, 0, 5); }},                        // dimension
  };
  for (const auto& c : cases) {
    reset();
    c.damage(ckpt());
    const auto r = restart();
    EXPECT_EQ(r.exit_code, 4) << c.dataset << ": " << r.err;
    EXPECT_NE(r.err.find("c.ckpt.h5"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.dataset), std::string::npos) << c.dataset << ": " << r.err;
  }
}

TEST_F(CheckpointFuzz, SeededMutationsNeverCrash) {
  const auto start = std::chrono::steady_clock::now();
  std::mt19937_64 rng(20261215);
  std::vector<char> pristine;
  {
    std::ifstream in(*dir_ / "pristine.ckpt.h5", std::ios::binary);
    pristine.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_GT(pristine.size(), 1000u);
  const std::vector<std::string> doubles = {"particles/x",  "particles/z",    "particles/vx",     "particles/radius",
                                            "particles/mass", "pairs/xi_x",   "pairs/x0",         "scalars/Lx",
                                            "scalars/top_wall_z", "scalars/top_wall_vz", "series/time"};
  const std::vector<std::string> indices = {"pairs/offset", "pairs/i", "pairs/j", "pairs/as_j_offset",
                                            "pairs/as_j_pair"};
  auto uniform = [&](std::uint64_t n) { return std::uniform_int_distribution<std::uint64_t>(0, n - 1)(rng); };
  int counts[256] = {};
  const int kMutations = 300;
  for (int m = 0; m < kMutations; ++m) {
    reset();
    const auto kind = uniform(6);
    std::string what;
    if (kind <= 1) {  // bit flips anywhere in the file
      std::vector<char> bytes = pristine;
      const auto flips = 1 + uniform(8);
      for (std::uint64_t k = 0; k < flips; ++k) bytes[uniform(bytes.size())] ^= static_cast<char>(1u << uniform(8));
      std::ofstream(ckpt(), std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<long>(bytes.size()));
      what = "bit flips";
    } else if (kind == 2) {  // truncation
      fs::resize_file(ckpt(), uniform(pristine.size()));
      what = "truncation";
    } else if (kind == 3) {  // a non-finite or absurd value in a real dataset
      const std::string name = doubles[uniform(doubles.size())];
      const double values[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                               -1e308, 1e308, 0.0, -0.0, 1e-300};
      const double value = values[uniform(std::size(values))];
      rewrite<double>(ckpt(), name, [&](auto& v) {
        if (!v.empty()) v[uniform(v.size())] = value;
      });
      what = name;
    } else if (kind == 4) {  // an out-of-range index
      const std::string name = indices[uniform(indices.size())];
      const std::uint32_t values[] = {0u, 1u, 0xffffffffu, 1u << 31, 59u, 60u, 61u, 1000u};
      const std::uint32_t value = values[uniform(std::size(values))];
      rewrite<std::uint32_t>(ckpt(), name, [&](auto& v) {
        if (uniform(4) == 0 && !v.empty()) v.pop_back();
        else if (!v.empty()) v[uniform(v.size())] = value;
      });
      what = name;
    } else {  // integers, kinds, images
      const auto which = uniform(3);
      if (which == 0) {
        const std::int64_t values[] = {-1, 77, std::int64_t{1} << 62, std::numeric_limits<std::int64_t>::min(), 0, 2, 3};
        set_integer(ckpt(), uniform(8), values[uniform(std::size(values))]);
        what = "scalars/integers";
      } else if (which == 1) {
        rewrite<std::uint8_t>(ckpt(), "particles/kind", [&](auto& v) { v[uniform(v.size())] = static_cast<std::uint8_t>(uniform(256)); });
        what = "particles/kind";
      } else {
        rewrite<std::int32_t>(ckpt(), "pairs/img_z", [&](auto& v) {
          if (!v.empty()) v[uniform(v.size())] = static_cast<std::int32_t>(uniform(7)) - 3;
        });
        what = "pairs/img_z";
      }
    }
    if (const char* keep = std::getenv("GR_FUZZ_KEEP"))  // debugging: keep every mutated file
      fs::copy_file(ckpt(), fs::path(keep) / ("mutation" + std::to_string(m) + ".ckpt.h5"),
                    fs::copy_options::overwrite_existing);
    const auto r = restart();
    ++counts[r.exit_code & 255];
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2 || r.exit_code == 3 || r.exit_code == 4)
        << "mutation " << m << " (" << what << "): exit " << r.exit_code << "\n" << r.err;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("checkpoint fuzz: %d mutations in %.1f s: exit 0: %d, 2: %d, 3: %d, 4: %d\n", kMutations, seconds,
              counts[0], counts[2], counts[3], counts[4]);
  EXPECT_GT(counts[4], kMutations / 2);
}

}  // namespace
