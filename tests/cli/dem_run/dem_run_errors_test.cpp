// Bad input: every error class exits with code 2, names
// FILE:LINE: key, and writes nothing; an unstable run exits with code 3,
// names the step, dt/tau_c and the largest overlap, and keeps its last
// checkpoint.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>

#include "common/hdf5_file.hpp"
#include "support/subprocess.hpp"

namespace {

using gr::testing::run_process;
using gr::testing::ScratchDir;

const std::string kDemRun = GR_DEM_RUN;

const char* const kGoodCase = R"([system]
dimension = 2
geometry = simple_shear
n_particles = 200
Lx = 20

[contact]
kappa = 1e4
mu_p = 0.4

[load]
P_wall_over_P0 = 1
V_wall_over_V0 = 0.1

[run]
delta_n = 100
n_out = 5
)";

// Replaces the first line that starts with `key` (or appends to `section`).
std::string edit(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("test bug: " + from);
  return text.replace(at, from.size(), to);
}

struct Outcome {
  gr::testing::ProcessResult r;
  std::vector<std::string> files;  // what the run left in its directory
};

Outcome run_case(const ScratchDir& dir, const std::string& text, std::vector<std::string> extra = {}) {
  {
    std::ofstream f(dir / "case.ini");
    f << text;
  }
  std::vector<std::string> argv = {kDemRun, "case.ini", "-q"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  Outcome o;
  o.r = run_process(argv, dir.path());
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    const std::string name = e.path().filename().string();
    if (name != "case.ini") o.files.push_back(name);
  }
  return o;
}

void expect_bad_input(const std::string& text, const std::string& located, const std::vector<std::string>& extra = {}) {
  ScratchDir dir("bad");
  const Outcome o = run_case(dir, text, extra);
  EXPECT_EQ(o.r.exit_code, 2) << o.r.err;
  EXPECT_NE(o.r.err.find(located), std::string::npos) << "stderr was: " << o.r.err;
  EXPECT_TRUE(o.files.empty()) << "wrote " << o.files.front();
}

TEST(DemRunErrors, GoodCaseRuns) {
  ScratchDir dir("good");
  const Outcome o = run_case(dir, kGoodCase, {"--set", "prepare.compaction_time=2"});
  EXPECT_EQ(o.r.exit_code, 0) << o.r.err;
}

TEST(DemRunErrors, MisspelledKeyIsNamedWithLineAndHint) {
  expect_bad_input(edit(kGoodCase, "kappa = 1e4", "kapa = 1e4"),
                   "case.ini:8: contact.kapa: unknown key (did you mean contact.kappa?)");
}

TEST(DemRunErrors, KeyInTheWrongSection) {
  expect_bad_input(edit(kGoodCase, "mu_p = 0.4", "").append("[load]\nmu_p = 0.4\n"), "load.mu_p: unknown key");
}

TEST(DemRunErrors, MissingRequiredKey) {
  expect_bad_input(edit(kGoodCase, "mu_p = 0.4", ""), "contact.mu_p: required key is missing");
}

TEST(DemRunErrors, WrongType) {
  expect_bad_input(edit(kGoodCase, "n_particles = 200", "n_particles = many"),
                   "case.ini:4: system.n_particles: 'many' is not an integer");
}

TEST(DemRunErrors, NegativeFriction) {
  expect_bad_input(edit(kGoodCase, "mu_p = 0.4", "mu_p = -0.1"), "case.ini:9: contact.mu_p: -0.1 is out of range");
}

TEST(DemRunErrors, PolydispersityOutsideUnitInterval) {
  expect_bad_input(edit(kGoodCase, "Lx = 20", "Lx = 20\npolydispersity = 1"),
                   "case.ini:6: system.polydispersity: 1 is out of range");
}

TEST(DemRunErrors, NonPositiveTimeStep) {
  expect_bad_input(edit(kGoodCase, "mu_p = 0.4", "mu_p = 0.4\ndt_over_tc = 0"), "contact.dt_over_tc: 0 is out of range");
}

TEST(DemRunErrors, KeyTheGeometryDoesNotUse) {
  expect_bad_input(edit(kGoodCase, "V_wall_over_V0 = 0.1", "V_wall_over_V0 = 0.1\nG_over_G0 = 2"),
                   "case.ini:14: load.G_over_G0: simple_shear has no body force");
}

TEST(DemRunErrors, MoreParticlesThanTheBoxCanHold) {
  const std::string le = R"([system]
dimension = 3
geometry = lees_edwards
n_particles = 500
Lx = 8
Ly = 8
packing_fraction = 0.9
[contact]
mu_p = 0.4
[run]
delta_n = 10
n_out = 2
)";
  expect_bad_input(le, "case.ini:7: system.packing_fraction: more particles than the box can hold");
}

TEST(DemRunErrors, InsertionThatCannotPlaceEveryParticle) {
  // Random sequential addition jams near 0.38 in 3D: asking for 0.5 must fail clearly.
  const std::string text = R"([system]
dimension = 3
geometry = simple_shear
n_particles = 400
Lx = 6
Ly = 6
[contact]
mu_p = 0.4
[load]
P_wall_over_P0 = 1
[prepare]
insertion_packing = 0.5
[run]
delta_n = 10
n_out = 2
)";
  expect_bad_input(text, "prepare.insertion_packing: random insertion placed only");
}

TEST(DemRunErrors, UnknownOverrideKey) {
  expect_bad_input(kGoodCase, "--set: run.n_outs: unknown key", {"--set", "run.n_outs=3"});
}

TEST(DemRunErrors, BadOverrideValue) {
  expect_bad_input(kGoodCase, "--set: run.n_out: -3 is out of range", {"--set", "run.n_out=-3"});
}

TEST(DemRunErrors, MissingCaseFile) {
  ScratchDir dir("missing");
  const auto r = run_process({kDemRun, "nowhere.ini"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nowhere.ini: cannot open case file"), std::string::npos) << r.err;
}

TEST(DemRunErrors, RestartWithoutCheckpoint) {
  expect_bad_input(kGoodCase, "no checkpoint to restart from", {"--restart"});
}

TEST(DemRunErrors, UnstableTimeStepStopsWithExitCode3AndKeepsCheckpoint) {
  ScratchDir dir("unstable");
  // dt = 0.5 tau_c: two steps per collision, overlaps overshoot the 5% limit.
  const Outcome o = run_case(dir, kGoodCase,
                             {"--set", "contact.dt_over_tc=0.5", "--set", "run.checkpoint_every=500", "--set",
                              "run.n_out=200", "--set", "load.V_wall_over_V0=2"});
  ASSERT_EQ(o.r.exit_code, 3) << o.r.err;
  const std::regex message(R"(unstable at step \d+ .*largest overlap [0-9.e-]+ d exceeds contact.overlap_limit = 0.05 d with dt/tau_c = 0.5)");
  EXPECT_TRUE(std::regex_search(o.r.err, message)) << o.r.err;
  ASSERT_TRUE(std::filesystem::exists(dir / "case.seed1.ckpt.h5"));
  // The kept run file is complete and holds no NaN.
  gr::h5::File f((dir / "case.seed1.run.h5").string(), gr::h5::Mode::ReadOnly);
  for (const char* name : {"kinetic_energy", "wall_normal_stress", "max_overlap"}) {
    for (double v : gr::h5::read_array<double>(f.id(), std::string("timeseries/") + name)) EXPECT_TRUE(std::isfinite(v));
  }
}

TEST(DemRunCli, HelpDocumentsEveryOption) {
  ScratchDir dir("help");
  const auto r = run_process({kDemRun, "--help"}, dir.path());
  EXPECT_EQ(r.exit_code, 0);
  for (const char* opt : {"--seed", "--set", "--threads", "--restart", "--max-steps", "--output", "--print-params",
                          "--version", "--quiet"}) {
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  }
}

TEST(DemRunCli, PrintParamsIsAValidDocumentedTemplate) {
  ScratchDir dir("params");
  const auto r = run_process({kDemRun, "--print-params"}, dir.path());
  EXPECT_EQ(r.exit_code, 0);
  for (const char* key : {"kappa = 3.2e6", "restitution = 0.24", "dt_over_tc = 0.06", "# mu_p =", "REQUIRED"}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  }
}

TEST(DemRunCli, VersionIsPrinted) {
  ScratchDir dir("version");
  const auto r = run_process({kDemRun, "--version"}, dir.path());
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("dem-run ", 0), 0u);
}

TEST(DemRunCli, UnknownOptionIsBadInput) {
  ScratchDir dir("opt");
  const auto r = run_process({kDemRun, "--sed", "3", "x.ini"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
