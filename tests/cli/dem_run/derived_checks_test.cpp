// dem-run: quantities derived from several keys are
// checked before anything runs (step counts, memory, a layer too thin for
// the walls), command-line values are validated (--seed, --threads), --set
// works on either side of the case file, and a run whose wall integration
// turns non-finite stops with exit 3 saying honestly what was kept.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "common/hdf5_file.hpp"
#include "support/subprocess.hpp"
#include "support/tiny_case.hpp"

namespace {

using gr::testing::run_process;
using gr::testing::ScratchDir;

const std::string kDemRun = GR_DEM_RUN;

const char* const kCase = gr::testing::kTinyShear2dCase;

gr::testing::ProcessResult dem_run(const ScratchDir& dir, std::vector<std::string> args,
                                   const std::string& text = kCase) {
  {
    std::ofstream f(dir / "case.ini");
    f << text;
  }
  std::vector<std::string> argv = {kDemRun};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_process(argv, dir.path());
}

void expect_refused(const std::vector<std::string>& args, const std::string& located,
                    const std::string& text = kCase) {
  ScratchDir dir("derived");
  const auto r = dem_run(dir, args, text);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(located), std::string::npos) << "stderr was: " << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "case.seed1.run.h5"));
}

TEST(DemRunDerived, StepCountsThatOverflowAreRefusedNamingTheKey) {
  expect_refused({"case.ini", "-q", "--set", "contact.dt_over_tc=1e-300"},
                 "--set: contact.dt_over_tc: the run would take");
  expect_refused({"case.ini", "-q", "--set", "contact.kappa=1e308"}, "--set: contact.kappa: the time step dt = 0");
  expect_refused({"case.ini", "-q", "--set", "prepare.compaction_time=1e308"},
                 "--set: prepare.compaction_time: the run would take inf steps");
  expect_refused({"case.ini", "-q", "--set", "prepare.compaction_time=0", "--set", "prepare.insertion_packing=1e-300"},
                 "--set: prepare.insertion_packing: the run would take");
  expect_refused({"case.ini", "-q", "--set", "run.n_out=9000000000000000"},
                 "--set: run.n_out: run.n_out x run.delta_n = 1.8e+17 production steps, above the limit 2^53");
}

TEST(DemRunDerived, BoxTooLargeForMemoryIsRefused) {
  expect_refused({"case.ini", "-q", "--set", "system.Lx=1e15"}, "--set: system.Lx: the run needs about");
}

TEST(DemRunDerived, TooFewParticlesForTheWallsIsAnHonestInputError) {
  std::string text = kCase;
  text.replace(text.find("n_particles = 60"), 16, "n_particles = 4");
  expect_refused({"case.ini", "-q"}, "case.ini:4: system.n_particles: 4 particles make an insertion layer only", text);
}

TEST(DemRunDerived, SeedOutsideItsRangeIsRefused) {
  for (const char* bad : {"-1", "18446744073709551616", "9223372036854775808", "1x", ""})
    expect_refused({"case.ini", "-q", "--seed", bad}, "--seed: '" + std::string(bad) + "' is not an integer in [0, 2^63 - 1");
  ScratchDir dir("seed");
  const auto r = dem_run(dir, {"case.ini", "-q", "--seed", "9223372036854775807", "--max-steps", "2"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(DemRunDerived, ThreadsAboveTheLimitAreRefused) {
  expect_refused({"case.ini", "-q", "--threads", "100000"}, "--threads: 100000 is out of range [0, ");
  expect_refused({"case.ini", "-q", "--threads", "-1"}, "--threads: -1 is out of range");
}

TEST(DemRunDerived, SetWorksBeforeAndAfterTheCaseFile) {
  ScratchDir a("set-before"), b("set-after");
  const auto before = dem_run(a, {"--set", "run.n_out=2", "case.ini", "--set", "run.delta_n=10", "-q"});
  const auto after = dem_run(b, {"case.ini", "--set", "run.n_out=2", "-q", "--set", "run.delta_n=10"});
  ASSERT_EQ(before.exit_code, 0) << before.err;
  ASSERT_EQ(after.exit_code, 0) << after.err;
  EXPECT_EQ(gr::testing::field(before.out, "outputs"), "2");
  EXPECT_EQ(gr::testing::field(before.out, "fingerprint"), gr::testing::field(after.out, "fingerprint"));
}

TEST(DemRunDerived, NonFiniteWallIsExit3AndTheKeptRunFileHasNoNaN) {
  ScratchDir dir("wall");
  const auto r = dem_run(dir, {"case.ini", "-q", "--set", "load.V_wall_over_V0=1e308", "--set", "run.checkpoint_every=20"});
  ASSERT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("the top-wall velocity x is inf"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the last good checkpoint (step"), std::string::npos) << r.err;
  gr::h5::File f((dir / "case.seed1.run.h5").string(), gr::h5::Mode::ReadOnly);
  for (const char* name : {"top_wall_z", "top_wall_vz", "kinetic_energy"}) {
    if (!gr::h5::exists(f.id(), std::string("timeseries/") + name)) continue;
    for (double v : gr::h5::read_array<double>(f.id(), std::string("timeseries/") + name)) EXPECT_TRUE(std::isfinite(v));
  }
}

// A feedback damping the explicit wall update cannot integrate
// is an input error naming the key, not an instability with "lower dt" advice.
TEST(DemRunDerived, TopWallDampingBeyondTheStableRangeIsRefusedNamingTheKey) {
  expect_refused({"case.ini", "-q", "--set", "load.top_wall_damping=1e308"},
                 "--set: load.top_wall_damping: the feedback damping 1e+308 t0-1 times the time step");
  std::string text = kCase;
  text.replace(text.find("V_wall_over_V0 = 0.1"), 20, "V_wall_over_V0 = 0.1\ntop_wall_damping = 1e9");
  expect_refused({"case.ini", "-q"}, "case.ini:14: load.top_wall_damping: the feedback damping 1e+09", text);
  // A damping well inside the range runs.
  ScratchDir ok("damping-ok");
  const auto r = dem_run(ok, {"case.ini", "-q", "--set", "load.top_wall_damping=10", "--max-steps", "50"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(DemRunDerived, InstabilityBeforeTheFirstCheckpointSaysNothingWasKept) {
  ScratchDir dir("early");
  const auto r =
      dem_run(dir, {"case.ini", "-q", "--set", "load.V_wall_over_V0=1e308", "--set", "run.checkpoint_every=100000"});
  ASSERT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("nothing was kept: the run stopped before its first checkpoint"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("checkpoint and run file are kept"), std::string::npos) << r.err;
}

}  // namespace
