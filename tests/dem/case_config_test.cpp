// The DEM case schema (dem/case_config.cpp): derived contact constants,
// paper defaults, and geometry-specific validation with located errors.
#include "dem/case_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "common/errors.hpp"
#include "dem_test_support.hpp"

namespace gr::dem {
namespace {

constexpr double kPi = std::numbers::pi;

// 1000 spheres: enough for one layer between the walls of the default 20 x 16
// box (load_case refuses a thinner insertion layer).
const char* kShear3D =
    "[system]\n"
    "dimension = 3\n"
    "geometry = simple_shear\n"
    "n_particles = 1000\n"
    "[contact]\n"
    "mu_p = 0.4\n"
    "[load]\n"
    "P_wall_over_P0 = 1\n"
    "[run]\n"
    "delta_n = 10\n"
    "n_out = 5\n";

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    load_case(parse_ini_text(text, "case.ini"), overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CaseConfig, DerivedContactConstants) {
  // docs/dem-model.md formulas, evaluated independently (1e-14 relative).
  for (int dim : {3, 2}) {
    const DemConfig c = test::config_from_text(kShear3D, {"system.dimension=" + std::to_string(dim)});
    const double m = dim == 3 ? kPi / 6 : kPi / 4, kn = 3.2e6, e = 0.24, le = std::log(e);
    EXPECT_EQ(c.k_n, kn);
    EXPECT_NEAR(c.k_t / (2.0 / 7.0 * kn), 1.0, 1e-14);
    EXPECT_NEAR(c.m_char / m, 1.0, 1e-15);
    EXPECT_NEAR(c.gamma_n / std::sqrt(2 * m * kn / (1 + (kPi / le) * (kPi / le))), 1.0, 1e-14);
    EXPECT_NEAR(c.tau_c / (kPi * std::sqrt(m / (2 * kn) * (1 + (le / kPi) * (le / kPi)))), 1.0, 1e-14);
    EXPECT_NEAR(c.dt / (0.06 * c.tau_c), 1.0, 1e-15);
    // Paper defaults: box and derived units.
    EXPECT_EQ(c.Lx, dim == 3 ? 20.0 : 160.0);
    EXPECT_EQ(c.Ly, dim == 3 ? 16.0 : 0.0);
    EXPECT_EQ(c.V0, dim == 3 ? 8.8 : 4.8);
    EXPECT_EQ(c.polydispersity, 0.2);
  }
}

TEST(CaseConfig, ElasticRestitutionHasNoDamping) {
  const DemConfig c = test::config_from_text(kShear3D, {"contact.restitution=1"});
  EXPECT_EQ(c.gamma_n, 0.0);
  EXPECT_NEAR(c.tau_c, kPi * std::sqrt(c.m_char / (2 * c.k_n)), 1e-18);
}

TEST(CaseConfig, LoadsAreConvertedToSimulationUnits) {
  const DemConfig c = test::config_from_text(kShear3D, {"load.V_wall_over_V0=0.5", "load.P_wall_over_P0=2"});
  EXPECT_EQ(c.P_wall, 2.0);
  EXPECT_NEAR(c.V_wall, 0.5 * 8.8, 1e-15);
}

TEST(CaseConfig, GeometryRulesAreLocatedErrors) {
  // Walls need a pressure; the error names the key (at its line when given).
  EXPECT_NE(error_of(kShear3D, {"load.P_wall_over_P0=0"}).find("--set: load.P_wall_over_P0: must be > 0"),
            std::string::npos);
  // A body force where the geometry has none.
  const std::string g = error_of(kShear3D, {"load.G_over_G0=1"});
  EXPECT_NE(g.find("load.G_over_G0: simple_shear has no body force"), std::string::npos) << g;
  // Lees-Edwards has no top wall.
  const std::string le = error_of(
      "[system]\ndimension = 3\ngeometry = lees_edwards\nn_particles = 10\n[contact]\nmu_p = 0.4\n"
      "[load]\nP_wall_over_P0 = 1\n[run]\ndelta_n = 1\nn_out = 1\n");
  EXPECT_NE(le.find("case.ini:8: load.P_wall_over_P0: lees_edwards has no top wall"), std::string::npos) << le;
  // Ly in 2D.
  const std::string ly = error_of(std::string(kShear3D), {"system.dimension=2", "system.Ly=10"});
  EXPECT_NE(ly.find("system.Ly: must be 0 or absent in 2D"), std::string::npos) << ly;
  // A box too small for the cell list.
  const std::string lx = error_of(std::string(kShear3D), {"system.Lx=4"});
  EXPECT_NE(lx.find("system.Lx: box too small"), std::string::npos) << lx;
  // shear_rate outside Lees-Edwards.
  const std::string sr = error_of(std::string(kShear3D), {"load.shear_rate=1"});
  EXPECT_NE(sr.find("load.shear_rate: only used by the lees_edwards geometry"), std::string::npos) << sr;
  // A required key.
  const std::string req = error_of("[system]\ndimension = 3\ngeometry = simple_shear\n");
  EXPECT_NE(req.find("required key is missing"), std::string::npos) << req;
}

TEST(CaseConfig, EverySmallCaseFileLoads) {
  // The hand-picked quick cases shipped with the project are valid.
  for (const char* name : {"shear2d-small.ini", "shear3d-small.ini", "chute2d-small.ini", "concave2d-small.ini",
                           "inclined3d-small.ini", "lees-edwards3d-small.ini"}) {
    const std::string path = std::string(GR_SOURCE_DIR) + "/cases/small/" + name;
    EXPECT_NO_THROW(load_case_file(path, {})) << path;
  }
}

TEST(CaseConfig, DerivedQuantitiesAreCheckedNamingTheKey) {
  EXPECT_NE(error_of(kShear3D, {"contact.dt_over_tc=1e-300"}).find("--set: contact.dt_over_tc: the run would take"),
            std::string::npos);
  EXPECT_NE(error_of(kShear3D, {"prepare.compaction_time=1e308"}).find("--set: prepare.compaction_time:"),
            std::string::npos);
  EXPECT_NE(error_of(kShear3D, {"run.n_out=9000000000000000", "run.delta_n=9000000000000000"})
                .find("--set: run.n_out: run.n_out x run.delta_n"),
            std::string::npos);
  EXPECT_NE(error_of(kShear3D, {"system.Lx=1e15"}).find("--set: system.Lx: the run needs about"), std::string::npos);
  EXPECT_NE(error_of(kShear3D, {"system.n_particles=100"}).find("system.n_particles: 100 particles make an insertion"),
            std::string::npos);
  EXPECT_EQ(error_of(kShear3D), "");
}

// A checkpoint written before a key existed continues when the case leaves
// that key at its default; any changed value, or the new key set by the
// user, is another case.
TEST(CaseConfig, ACheckpointWithoutANewKeyAtItsDefaultIsTheSameCase) {
  const DemCase now = load_case(parse_ini_text(kShear3D, "case.ini"), {});
  auto without = [](std::string text, const std::string& key) {
    const auto at = text.find(key + " = ");
    EXPECT_NE(at, std::string::npos) << key;
    text.erase(at, text.find('\n', at) + 1 - at);
    return text;
  };
  EXPECT_TRUE(same_effective_case(now.effective, now));
  EXPECT_TRUE(same_effective_case(without(now.effective, "coarsegrain.series_bins"), now));
  std::string changed = now.effective;
  changed.replace(changed.find("run.n_out = 5"), 13, "run.n_out = 6");
  EXPECT_FALSE(same_effective_case(changed, now));
  const DemCase set = load_case(parse_ini_text(kShear3D, "case.ini"), {"coarsegrain.series_bins=100"});
  EXPECT_FALSE(same_effective_case(without(set.effective, "coarsegrain.series_bins"), set));
  EXPECT_FALSE(same_effective_case(without(now.effective, "run.n_out"), now));  // a required key
}

}  // namespace
}  // namespace gr::dem
