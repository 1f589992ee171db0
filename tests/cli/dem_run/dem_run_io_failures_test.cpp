// Nothing lost, nothing misread: a full disk is
// exit 4 naming the file and the system's reason, without a signal, without a
// .part left behind (except the live particle dump, which --restart needs),
// and with a checkpoint that --restart continues bit for bit; a new run does
// not overwrite an earlier one of its prefix unless --overwrite; two runs
// cannot share a prefix (PREFIX.lock); --restart falls back to the previous
// checkpoint when the newest is unreadable. docs/file-formats.md, "Failures
// and recovery".
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "support/subprocess.hpp"

namespace {

namespace fs = std::filesystem;
using gr::testing::field;
using gr::testing::run_process;
using gr::testing::ScratchDir;

const std::string kDemRun = GR_DEM_RUN;
const std::string kCase = std::string(GR_SOURCE_DIR) + "/cases/small/shear2d-small.ini";

std::vector<std::string> run_args(const fs::path& prefix, bool dump, std::vector<std::string> extra = {}) {
  std::vector<std::string> a = {kDemRun, kCase, "-q", "-o", prefix.string(), "--threads", "1",
                                "--set", "prepare.compaction_time=13"};
  if (dump) {
    a.push_back("--set");
    a.push_back("output.dump_every=5");
  }
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// A tmpfs of the given size mounted on a fresh directory, unmounted at the end.
class SmallDisk {
 public:
  SmallDisk(const fs::path& dir, const std::string& size) : dir_(dir) {
    fs::create_directories(dir_);
    const std::string options = "size=" + size;
    if (::mount("tmpfs", dir_.c_str(), "tmpfs", 0, options.c_str()) == 0) {
      mounted_ = true;
    } else {
      error_ = std::strerror(errno);
    }
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  const std::string& error() const { return error_; }

 private:
  fs::path dir_;
  bool mounted_ = false;
  std::string error_;
};

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string straight_fingerprint(bool dump) {
  static std::string cached[2];
  std::string& fp = cached[dump ? 1 : 0];
  if (fp.empty()) {
    ScratchDir dir("io-straight");
    const auto r = run_process(run_args(dir / "run", dump), dir.path());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    fp = field(r.out, "fingerprint");
  }
  return fp;
}

struct DiskFullCase {
  const char* size;
  bool dump;
};

class DemRunDiskFull : public ::testing::TestWithParam<DiskFullCase> {};

TEST_P(DemRunDiskFull, ExitFourNamesTheFileLeavesNoPartAndTheCheckpointRestarts) {
  const DiskFullCase c = GetParam();
  ScratchDir work("io-full");
  const fs::path disk = work / "disk";
  fs::path copy = work / "copy";
  {
    SmallDisk mount(disk, c.size);
    if (!mount.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (" << mount.error() << "): needs root";
    const auto r = run_process(run_args(disk / "run", c.dump), work.path());
    EXPECT_EQ(r.exit_code, 4) << "size " << c.size << ": " << r.err;  // 128+N would be a signal
    EXPECT_NE(r.err.find("dem-run: I/O error: " + (disk / "run.").string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
    for (const std::string& name : names_in(disk)) {
      if (name.size() > 5 && name.compare(name.size() - 5, 5, ".part") == 0) {
        EXPECT_EQ(name, "run.dump.h5.part") << "only the live dump's .part may stay (size " << c.size << ")";
      }
      EXPECT_NE(name, "run.lock") << "the lock file is removed on exit";
    }
    fs::copy(disk, copy, fs::copy_options::recursive);
  }
  // The kept files, on a disk with room: --restart continues bit for bit, or
  // (no checkpoint was completed) is refused as bad input.
  const auto r = run_process(run_args(copy / "run", c.dump, {"--restart"}), work.path());
  if (fs::exists(copy / "run.ckpt.h5")) {
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(field(r.out, "resumed"), "");
    EXPECT_EQ(field(r.out, "fingerprint"), straight_fingerprint(c.dump));
  } else {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("no checkpoint to restart from"), std::string::npos) << r.err;
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, DemRunDiskFull,
                         ::testing::Values(DiskFullCase{"150k", false}, DiskFullCase{"300k", false},
                                           DiskFullCase{"600k", false}, DiskFullCase{"1200k", false},
                                           DiskFullCase{"600k", true}, DiskFullCase{"1200k", true}),
                         [](const auto& info) {
                           return std::string(info.param.size) + (info.param.dump ? "_dump" : "");
                         });

TEST(DemRunPrefix, NewRunRefusesToOverwriteUnlessOverwrite) {
  ScratchDir dir("io-prefix");
  auto args = run_args(dir / "run", false, {"--set", "run.n_out=5"});
  ASSERT_EQ(run_process(args, dir.path()).exit_code, 0);
  const auto before = fs::last_write_time(dir / "run.run.h5");
  const auto again = run_process(args, dir.path());
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find((dir / "run.run.h5").string()), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("--restart"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("--overwrite"), std::string::npos) << again.err;
  EXPECT_EQ(fs::last_write_time(dir / "run.run.h5"), before) << "the refused run must not touch the files";
  args.push_back("--overwrite");
  const auto over = run_process(args, dir.path());
  EXPECT_EQ(over.exit_code, 0) << over.err;
  EXPECT_FALSE(fs::exists(dir / "run.lock"));
  args.push_back("--restart");
  EXPECT_EQ(run_process(args, dir.path()).exit_code, 2) << "--overwrite with --restart is contradictory";
}

TEST(DemRunPrefix, ALockedPrefixIsRefused) {
  ScratchDir dir("io-lock");
  // Another process would hold it the same way (flock on an open descriptor;
  // a flock taken here conflicts with the child's since it is a new open).
  const int fd = ::open((dir / "run.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const auto r = run_process(run_args(dir / "run", false), dir.path());
  ::close(fd);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("run.lock"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("another run is using this output prefix"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "run.run.h5"));
  // A stale lock file (its holder gone) does not block.
  const auto after = run_process(run_args(dir / "run", false, {"--set", "run.n_out=5"}), dir.path());
  EXPECT_EQ(after.exit_code, 0) << after.err;
}

TEST(DemRunRestart, FallsBackToThePreviousCheckpointWhenTheNewestIsUnreadable) {
  ScratchDir dir("io-prev");
  const auto first = run_process(run_args(dir / "run", true, {"--max-steps", "12000"}), dir.path());
  ASSERT_EQ(first.exit_code, 0) << first.err;
  ASSERT_TRUE(fs::exists(dir / "run.ckpt.prev.h5"));
  {
    std::ofstream damaged(dir / "run.ckpt.h5", std::ios::trunc);
    damaged << "not an HDF5 file";
  }
  const auto r = run_process(run_args(dir / "run", true, {"--restart"}), dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("restarting from the previous checkpoint"), std::string::npos) << r.err;
  EXPECT_EQ(field(r.out, "fingerprint"), straight_fingerprint(true));
}

}  // namespace
