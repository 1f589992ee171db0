// The kill -9 soak as a test. A small run (the tiny 2D
// shear case, made longer, with checkpoints and a dump) is SIGKILLed again
// and again at seeded moments, each time continued with --restart (or
// started over with --overwrite when it died before its first checkpoint),
// until it finishes. The result must be that of an uninterrupted run bit for
// bit: the fingerprint, every time series, the in-situ fields series and
// every dump frame.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "coarsegrain/fields_file.hpp"
#include "common/hdf5_file.hpp"
#include "dem/observables.hpp"
#include "support/tiny_case.hpp"
#include "support/subprocess.hpp"

namespace {

using gr::testing::field;
using gr::testing::run_process;
using gr::testing::ScratchDir;
namespace fs = std::filesystem;
namespace h5 = gr::h5;

std::vector<std::string> args(const std::string& prefix) {
  return {GR_DEM_RUN, "case.ini", "-q", "--threads", "1", "-o", prefix,
          "--set", "run.n_out=400", "--set", "run.checkpoint_every=600", "--set", "output.dump_every=40"};
}

// Everything of a finished run that the determinism contract covers.
struct RunBytes {
  std::vector<std::vector<double>> series;
  std::vector<double> fields, fields_time, dump_position, dump_velocity, dump_time;
};

RunBytes read_run(const fs::path& dir, const std::string& prefix) {
  RunBytes b;
  {
    h5::File f((dir / (prefix + ".run.h5")).string(), h5::Mode::ReadOnly);
    for (const auto& col : gr::dem::series_columns())
      b.series.push_back(h5::read_array<double>(f.id(), std::string("timeseries/") + col.name));
    const auto s = gr::coarsegrain::read_planar_series(f.id(), gr::coarsegrain::kPlanarGroup);
    b.fields = s.bins.means;
    b.fields.insert(b.fields.end(), s.bins.pending.begin(), s.bins.pending.end());
    b.fields_time = s.time;
  }
  h5::File d((dir / (prefix + ".dump.h5")).string(), h5::Mode::ReadOnly);
  b.dump_position = h5::read_array<double>(d.id(), "particles/all/position/value");
  b.dump_velocity = h5::read_array<double>(d.id(), "particles/all/velocity/value");
  b.dump_time = h5::read_array<double>(d.id(), "particles/all/position/time");
  return b;
}

TEST(KillSoak, SeededSigkillsThenRestartsEndBitwiseLikeAnUninterruptedRun) {
  const auto start = std::chrono::steady_clock::now();
  ScratchDir dir("kill-soak");
  std::ofstream(dir / "case.ini") << gr::testing::kTinyShear2dCase;

  const auto t0 = std::chrono::steady_clock::now();
  const auto straight = run_process(args("s"), dir.path());
  ASSERT_EQ(straight.exit_code, 0) << straight.err;
  const double run_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string fingerprint = field(straight.out, "fingerprint");
  ASSERT_FALSE(fingerprint.empty());

  // Kill moments: seeded fractions of the straight run's wall time, so the
  // kills land in compaction, production, checkpoint and dump writes alike.
  std::mt19937_64 rng(1313);
  std::uniform_real_distribution<double> fraction(0.05, 0.5);
  const auto checkpoint = dir / "k.ckpt.h5", previous = dir / "k.ckpt.prev.h5";
  int kills = 0, restarts = 0, fresh_starts = 0;
  bool finished = false;
  constexpr int kKillAttempts = 6;
  for (int attempt = 0; attempt <= kKillAttempts && !finished; ++attempt) {
    std::vector<std::string> a = args("k");
    if (fs::exists(checkpoint) || fs::exists(previous)) {
      a.push_back("--restart");
      ++restarts;
    } else if (attempt > 0) {
      a.push_back("--overwrite");  // killed before its first checkpoint: start over
      ++fresh_starts;
    }
    if (attempt == kKillAttempts) {  // enough kills: let it finish
      const auto r = run_process(a, dir.path());
      ASSERT_EQ(r.exit_code, 0) << r.err;
      EXPECT_EQ(field(r.out, "fingerprint"), fingerprint);
      finished = true;
      break;
    }
    const pid_t pid = gr::testing::start_process(a, dir.path(), "attempt.err");
    // Sooner after each restart (less is left to run), so that most attempts are killed.
    std::this_thread::sleep_for(std::chrono::duration<double>(fraction(rng) * run_seconds / (1 + attempt)));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFSIGNALED(status)) {
      ++kills;
    } else {  // it finished before the kill
      ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
          << "attempt " << attempt << " (" << a.back() << "): status " << status << "\n"
          << gr::testing::slurp(dir / "attempt.err");
      finished = true;
    }
  }
  ASSERT_TRUE(finished);
  EXPECT_GE(kills, 3) << "the kills came too late: the run finished first";

  const RunBytes a = read_run(dir.path(), "k"), b = read_run(dir.path(), "s");
  EXPECT_EQ(a.series, b.series);
  EXPECT_EQ(a.fields, b.fields);
  EXPECT_EQ(a.fields_time, b.fields_time);
  EXPECT_EQ(a.dump_time, b.dump_time);
  EXPECT_EQ(a.dump_position, b.dump_position);
  EXPECT_EQ(a.dump_velocity, b.dump_velocity);
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".part"), std::string::npos) << e.path();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("kill soak: %d kills, %d restarts, %d fresh starts, %.1f s (straight run %.2f s)\n", kills, restarts,
              fresh_starts, seconds, run_seconds);
}

}  // namespace
