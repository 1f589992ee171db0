// The parts of dem-run's files that dem-run itself describes follow the
// conventions of docs/file-formats.md: the run file's root, /run and
// /timeseries, and every dataset of the checkpoint (whose -0, kept bit for
// bit, is the one documented exception). /case and /fields of the run file
// and the in-situ state under /observers of the checkpoint are written by
// other modules and checked by their own tests.
#include <gtest/gtest.h>

#include <string>

#include "common/hdf5_file.hpp"
#include "support/conventions.hpp"

namespace {

using gr::testing::run_process;
using gr::testing::ScratchDir;

// A tiny run (4 outputs of 20 steps) with a checkpoint every 20 steps, so the
// last one holds production rows of the series.
void run_and_check(const std::string& case_name, const std::string& particles, const std::string& compaction) {
  ScratchDir dir("demconv");
  const auto r = run_process({GR_DEM_RUN, "--seed", "1", std::string(GR_SOURCE_DIR) + "/cases/small/" + case_name,
                              "--set", "system.n_particles=" + particles, "--set", "prepare.compaction_time=" + compaction,
                              "--set", "run.n_out=4", "--set", "run.delta_n=20", "--set", "run.checkpoint_every=20",
                              "--threads", "1", "-q", "-o", "k"},
                             dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  {
    gr::h5::File f((dir / "k.ckpt.h5").string(), gr::h5::Mode::ReadOnly);
    EXPECT_GT(gr::h5::rows(f.id(), "series/time"), 0u) << "the last checkpoint should hold production rows";
  }
  const auto run_file = gr::testing::check_h5_conventions({"k.run.h5"}, {"/fields", "/case"}, dir.path());
  EXPECT_EQ(run_file.exit_code, 0) << run_file.out << run_file.err;
  const auto ckpt = gr::testing::check_h5_conventions({"k.ckpt.h5"}, {"/observers"}, dir.path());
  // A checkpoint keeps the state bit for bit, negative zeros included (the
  // time series it stores has none).
  std::string problems;
  std::size_t start = 0;
  for (std::size_t end; (end = ckpt.out.find('\n', start)) != std::string::npos; start = end + 1) {
    const std::string line = ckpt.out.substr(start, end - start);
    if (line.rfind("  ", 0) != 0) continue;
    const bool state = line.find(": /particles/") != std::string::npos || line.find(": /pairs/") != std::string::npos ||
                       line.find(": /scalars/") != std::string::npos;
    if (!(state && line.find("negative zero") != std::string::npos)) problems += line + "\n";
  }
  EXPECT_TRUE(problems.empty()) << problems;
  EXPECT_TRUE(ckpt.exit_code == 0 || ckpt.out.find("problem") != std::string::npos) << ckpt.out << ckpt.err;
}

TEST(DemRunConventions, RunFileAndCheckpoint3D) { run_and_check("shear3d-small.ini", "100", "1"); }
TEST(DemRunConventions, RunFileAndCheckpoint2D) { run_and_check("shear2d-small.ini", "100", "1"); }
// The Lees-Edwards box needs its 1000 particles and a longer growth.
TEST(DemRunConventions, LeesEdwardsRunFileAndCheckpoint) { run_and_check("lees-edwards3d-small.ini", "1000", "3"); }

}  // namespace
