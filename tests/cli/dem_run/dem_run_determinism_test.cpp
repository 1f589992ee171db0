// The determinism contract of dem-run (docs/dem-model.md): the
// same case and seed give the same fingerprint and the same time series for 1
// or 2 threads, across a SIGKILL and --restart, and in --max-steps chunks; a
// different seed gives a different fingerprint.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <thread>

#include "coarsegrain/fields_file.hpp"
#include "common/hdf5_file.hpp"
#include "support/subprocess.hpp"

namespace {

using gr::testing::field;
using gr::testing::run_process;
using gr::testing::ScratchDir;

const std::string kDemRun = GR_DEM_RUN;
const std::string kCases = std::string(GR_SOURCE_DIR) + "/cases/small/";

// A short version of the 2D shear demo: fast, but with compaction, production,
// rebuilds, re-sorts, wall feedback and many sliding contacts.
std::vector<std::string> short_2d(const std::string& prefix, const std::string& seed, const std::string& threads) {
  return {kDemRun, "--seed", seed, kCases + "shear2d-small.ini", "-q", "-o", prefix, "--threads", threads,
          "--set", "prepare.compaction_time=8", "--set", "run.n_out=10"};
}

std::vector<std::string> short_3d(const std::string& prefix, const std::string& threads) {
  return {kDemRun, "--seed", "3", kCases + "shear3d-small.ini", "-q", "-o", prefix, "--threads", threads,
          "--set", "prepare.compaction_time=4", "--set", "run.n_out=4"};
}

std::vector<double> series(const std::filesystem::path& run_file, const std::string& name) {
  gr::h5::File f(run_file.string(), gr::h5::Mode::ReadOnly);
  return gr::h5::read_array<double>(f.id(), "timeseries/" + name);
}

// Two finished dumps are the same, bit for bit: every element, the box, the
// frame times and steps, the per-frame /xdmf views (exactly `frames` of each,
// none beyond) and the XDMF sidecar up to the file name.
void expect_same_dumps(const std::filesystem::path& dir, const std::string& a, const std::string& b,
                       gr::h5::Size frames) {
  gr::h5::File ka((dir / (a + ".dump.h5")).string(), gr::h5::Mode::ReadOnly);
  gr::h5::File sa((dir / (b + ".dump.h5")).string(), gr::h5::Mode::ReadOnly);
  for (const std::string path :
       {"position/value", "velocity/value", "angular_velocity/value", "contact_stress/value", "box/edges/value",
        "position/time", "radius"}) {
    std::vector<gr::h5::Size> kd, sd;
    const auto kv = gr::h5::read_array<double>(ka.id(), "particles/all/" + path, &kd);
    const auto sv = gr::h5::read_array<double>(sa.id(), "particles/all/" + path, &sd);
    EXPECT_EQ(kd, sd) << path;
    EXPECT_EQ(kv, sv) << path;
  }
  EXPECT_EQ(gr::h5::read_array<std::int64_t>(ka.id(), "particles/all/position/step"),
            gr::h5::read_array<std::int64_t>(sa.id(), "particles/all/position/step"));
  ASSERT_EQ(gr::h5::rows(sa.id(), "particles/all/position/value"), frames);
  for (const std::string e : {"position", "velocity", "angular_velocity", "contact_stress"}) {
    for (gr::h5::Size k = 0; k <= frames; ++k) {
      char name[16];
      std::snprintf(name, sizeof name, "%06llu", k);
      const std::string view = "xdmf/" + e + "/" + name;
      if (k == frames) {
        EXPECT_FALSE(gr::h5::exists(ka.id(), view)) << view;
        continue;
      }
      ASSERT_TRUE(gr::h5::exists(ka.id(), view)) << view;
      EXPECT_EQ(gr::h5::read_array<double>(ka.id(), view),
                gr::h5::read_rows<double>(sa.id(), "particles/all/" + e + "/value", k, 1))
          << view;
    }
  }
  auto text = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  std::string kx = text(dir / (a + ".dump.h5.xdmf"));
  const std::string from = a + ".dump.h5:", to = b + ".dump.h5:";
  for (std::size_t at; (at = kx.find(from)) != std::string::npos;) kx.replace(at, from.size(), to);
  EXPECT_EQ(kx, text(dir / (b + ".dump.h5.xdmf")));
}

TEST(DemRunDeterminism, SameFingerprintAndSeriesWithOneAndTwoThreads2D) {
  ScratchDir dir("det2d");
  const auto a = run_process(short_2d("a", "1", "1"), dir.path());
  const auto b = run_process(short_2d("b", "1", "2"), dir.path());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(field(a.out, "fingerprint").size(), 16u);
  EXPECT_EQ(field(a.out, "fingerprint"), field(b.out, "fingerprint"));
  for (const char* name : {"wall_normal_stress", "kinetic_energy", "mean_contact_number", "top_wall_z"}) {
    const auto sa = series(dir / "a.run.h5", name), sb = series(dir / "b.run.h5", name);
    ASSERT_EQ(sa.size(), 10u) << name;
    EXPECT_EQ(sa, sb) << name;  // bitwise: operator== on doubles
  }
}

TEST(DemRunDeterminism, SameFingerprintWithOneAndTwoThreads3D) {
  ScratchDir dir("det3d");
  const auto a = run_process(short_3d("a", "1"), dir.path());
  const auto b = run_process(short_3d("b", "2"), dir.path());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(field(a.out, "fingerprint"), field(b.out, "fingerprint"));
}

TEST(DemRunDeterminism, DifferentSeedGivesDifferentFingerprint) {
  ScratchDir dir("seed");
  const auto a = run_process(short_2d("a", "1", "2"), dir.path());
  const auto b = run_process(short_2d("b", "2", "2"), dir.path());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NE(field(a.out, "fingerprint"), field(b.out, "fingerprint"));
}

TEST(DemRunDeterminism, ChunkedRunWithMaxStepsMatchesStraightRun) {
  ScratchDir dir("chunks");
  const auto straight = run_process(short_2d("s", "1", "2"), dir.path());
  ASSERT_EQ(straight.exit_code, 0) << straight.err;
  auto chunk = short_2d("c", "1", "1");
  chunk.insert(chunk.end(), {"--max-steps", "2001"});
  const auto first = run_process(chunk, dir.path());
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(field(first.out, "steps"), "2001");
  auto resume = chunk;
  resume.push_back("--restart");
  for (int k = 0; k < 2; ++k) ASSERT_EQ(run_process(resume, dir.path()).exit_code, 0);  // another two chunks
  auto rest = short_2d("c", "1", "2");
  rest.push_back("--restart");
  const auto last = run_process(rest, dir.path());
  ASSERT_EQ(last.exit_code, 0) << last.err;
  EXPECT_EQ(field(last.out, "resumed"), "from step 6003");
  EXPECT_EQ(field(last.out, "fingerprint"), field(straight.out, "fingerprint"));
  EXPECT_EQ(series(dir / "c.run.h5", "wall_shear_stress"), series(dir / "s.run.h5", "wall_shear_stress"));
}

// The in-situ series in bins of 4 outputs (n_out 10, series_bins 3): the
// chunks end inside bins, so the checkpoints carry open bins; the restarted
// run's bins, counts and fields are the straight run's, bit for bit.
TEST(DemRunDeterminism, BinnedSeriesThroughChunkedRestartsMatchesStraightRun) {
  ScratchDir dir("binned");
  auto binned = [](std::vector<std::string> a) {
    a.insert(a.end(), {"--set", "coarsegrain.series_bins=3"});
    return a;
  };
  const auto straight = run_process(binned(short_2d("s", "1", "1")), dir.path());
  ASSERT_EQ(straight.exit_code, 0) << straight.err;
  auto chunk = binned(short_2d("c", "1", "1"));
  chunk.insert(chunk.end(), {"--max-steps", "2001"});
  ASSERT_EQ(run_process(chunk, dir.path()).exit_code, 0);
  chunk.push_back("--restart");
  for (int k = 0; k < 2; ++k) ASSERT_EQ(run_process(chunk, dir.path()).exit_code, 0);
  auto rest = binned(short_2d("c", "1", "1"));
  rest.push_back("--restart");
  const auto last = run_process(rest, dir.path());
  ASSERT_EQ(last.exit_code, 0) << last.err;
  EXPECT_EQ(field(last.out, "fingerprint"), field(straight.out, "fingerprint"));
  gr::h5::File a((dir / "c.run.h5").string(), gr::h5::Mode::ReadOnly);
  gr::h5::File b((dir / "s.run.h5").string(), gr::h5::Mode::ReadOnly);
  const auto sa = gr::coarsegrain::read_planar_series(a.id(), gr::coarsegrain::kPlanarGroup);
  const auto sb = gr::coarsegrain::read_planar_series(b.id(), gr::coarsegrain::kPlanarGroup);
  EXPECT_EQ(sb.bins.bin_length, 4u);
  EXPECT_EQ(sb.bins.counts, (std::vector<std::uint32_t>{4, 4}));
  EXPECT_EQ(sb.bins.pending_rows(), 2u);
  EXPECT_EQ(sa.bins.counts, sb.bins.counts);
  EXPECT_EQ(sa.bins.means, sb.bins.means);
  EXPECT_EQ(sa.bins.pending, sb.bins.pending);
  EXPECT_EQ(sa.indicators, sb.indicators);
  for (const char* f : {"mu", "Theta", "vx_variance"})
    EXPECT_EQ(gr::h5::read_array<double>(a.id(), std::string(gr::coarsegrain::kPlanarGroup) + "/" + f),
              gr::h5::read_array<double>(b.id(), std::string(gr::coarsegrain::kPlanarGroup) + "/" + f))
        << f;
}

TEST(DemRunDeterminism, SigkillThenRestartMatchesStraightRun) {
  ScratchDir dir("kill");
  // Checkpoints every 2000 steps; the run is killed once two exist.
  auto args = [&](const std::string& prefix) {
    auto a = short_2d(prefix, "1", "2");
    a.insert(a.end(), {"--set", "run.checkpoint_every=2000", "--set", "run.n_out=25", "--set", "output.dump_every=5"});
    return a;
  };
  const auto straight = run_process(args("s"), dir.path());
  ASSERT_EQ(straight.exit_code, 0) << straight.err;

  const pid_t pid = gr::testing::start_process(args("k"), dir.path());
  const auto checkpoint = dir / "k.ckpt.h5";
  bool seen_second = false;
  std::filesystem::file_time_type first_time{};
  // Up to 2 minutes: on a loaded machine the two checkpoints can take long.
  for (int waited = 0; waited < 6000 && !seen_second; ++waited) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::error_code ec;
    if (!std::filesystem::exists(checkpoint, ec)) continue;
    const auto t = std::filesystem::last_write_time(checkpoint, ec);
    if (first_time == std::filesystem::file_time_type{}) first_time = t;
    else if (t != first_time) seen_second = true;
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed; make it longer";
  EXPECT_FALSE(std::filesystem::exists(dir / "k.dump.h5")) << "the dump must stay under its temporary name";

  auto resume = args("k");
  resume.push_back("--restart");
  const auto restarted = run_process(resume, dir.path());
  ASSERT_EQ(restarted.exit_code, 0) << restarted.err;
  EXPECT_FALSE(field(restarted.out, "resumed").empty());
  EXPECT_EQ(field(restarted.out, "fingerprint"), field(straight.out, "fingerprint"));
  EXPECT_EQ(series(dir / "k.run.h5", "kinetic_energy"), series(dir / "s.run.h5", "kinetic_energy"));
  // The dumps agree frame for frame, although one was cut by the kill.
  expect_same_dumps(dir.path(), "k", "s", 5);
}

// A restart from a checkpoint older than the dump's last frames: those frames
// and their /xdmf views are dropped (none is left in the file), and appending
// continues so that the finished dump equals a straight run's.
TEST(DemRunDeterminism, RestartFromOlderCheckpointDropsLaterFramesAndViews) {
  ScratchDir dir("dropframes");
  auto args = [&](const std::string& prefix) {
    auto a = short_2d(prefix, "1", "1");
    a.insert(a.end(), {"--set", "output.dump_every=2"});
    return a;
  };
  const auto straight = run_process(args("s"), dir.path());
  ASSERT_EQ(straight.exit_code, 0) << straight.err;
  std::vector<std::int64_t> steps;
  {
    gr::h5::File f((dir / "s.dump.h5").string(), gr::h5::Mode::ReadOnly);
    steps = gr::h5::read_array<std::int64_t>(f.id(), "particles/all/position/step");
  }
  ASSERT_EQ(steps.size(), 5u);
  auto chunk = [&](std::int64_t max_steps, bool restart) {
    auto a = args("k");
    a.insert(a.end(), {"--max-steps", std::to_string(max_steps)});
    if (restart) a.push_back("--restart");
    const auto r = run_process(a, dir.path());
    EXPECT_EQ(r.exit_code, 0) << r.err;
  };
  const std::int64_t first = steps[1] + 1;  // frames 0 and 1 written
  chunk(first, false);
  std::filesystem::copy_file(dir / "k.ckpt.h5", dir / "early.ckpt.h5");
  chunk(steps[3] + 1 - first, true);  // frames 2 and 3 written too
  const auto part = (dir / "k.dump.h5.part").string();
  {
    gr::h5::File f(part, gr::h5::Mode::ReadOnly);
    ASSERT_EQ(gr::h5::rows(f.id(), "particles/all/position/value"), 4u);
    ASSERT_TRUE(gr::h5::exists(f.id(), "xdmf/contact_stress/000003"));
  }
  std::filesystem::copy_file(dir / "early.ckpt.h5", dir / "k.ckpt.h5", std::filesystem::copy_options::overwrite_existing);
  chunk(1, true);  // reopens the dump with 2 frames kept, and appends none
  {
    gr::h5::File f(part, gr::h5::Mode::ReadOnly);
    for (const std::string d : {"position/value", "position/step", "position/time", "velocity/time",
                                "angular_velocity/value", "contact_stress/value", "box/edges/value"})
      EXPECT_EQ(gr::h5::rows(f.id(), "particles/all/" + d), 2u) << d;
    for (const std::string e : {"position", "velocity", "angular_velocity", "contact_stress"}) {
      EXPECT_TRUE(gr::h5::exists(f.id(), "xdmf/" + e + "/000001")) << e;
      EXPECT_FALSE(gr::h5::exists(f.id(), "xdmf/" + e + "/000002")) << e;
      EXPECT_FALSE(gr::h5::exists(f.id(), "xdmf/" + e + "/000003")) << e;
    }
  }
  auto rest = args("k");
  rest.push_back("--restart");
  const auto last = run_process(rest, dir.path());
  ASSERT_EQ(last.exit_code, 0) << last.err;
  EXPECT_EQ(field(last.out, "fingerprint"), field(straight.out, "fingerprint"));
  expect_same_dumps(dir.path(), "k", "s", 5);
}

}  // namespace
