// coarsegrain/apps/cg.cpp: the offline coarse-grainer reproduces dem-run's
// in-situ planar fields from the particle dumps (the same library on the same
// frames, summed in another particle order: equal to round-off), re-derives
// them bitwise from the stored series (--in-situ), prints a summary table, and
// turns bad input into exit code 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <regex>
#include <sstream>

#include "cli_support.hpp"
#include "coarsegrain/planar_series.hpp"

namespace {

namespace fs = std::filesystem;
using namespace gr::testing;
using namespace gr::testing::cg;

// A short 2D simple shear with a dump at every output (30 frames).
std::string short_case(const ScratchDir& dir) {
  return write_case(dir, "short.ini",
                    case_2d("simple_shear", "P_wall_over_P0 = 1\nV_wall_over_V0 = 0.2\n", 100, 30,
                            "[prepare]\ncompaction_time = 8\n[output]\ndump_every = 1\n"));
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

// Offline (from the dump) against in situ (inside dem-run): the same frames,
// the same grid, the same numbers to round-off.
void expect_same_fields(const PlanarGroup& in_situ, const PlanarGroup& offline, std::size_t snapshots) {
  // The same frames: the same snapshot times (bitwise) and grid.
  ASSERT_EQ(in_situ.series_dims, offline.series_dims);
  ASSERT_EQ(in_situ.series_dims.size(), 3u);
  EXPECT_EQ(in_situ.series_dims[0], snapshots);
  EXPECT_EQ(in_situ.series_time, offline.series_time);
  EXPECT_EQ(in_situ.profiles.at("z"), offline.profiles.at("z"));
  // Instantaneous plane sums: dem-run adds the particles in memory order, cg
  // in id order, so they differ by round-off: 1e-12 of each component's
  // largest magnitude (a component that is zero to round-off, such as v_y in
  // 2D, is compared on that scale, not relative to itself).
  const std::size_t nc = gr::coarsegrain::kPlanarComponents;
  for (std::size_t c = 0; c < nc; ++c) {
    double scale = 0, worst = 0;
    for (std::size_t r = c; r < in_situ.series_values.size(); r += nc) {
      scale = std::max({scale, std::fabs(in_situ.series_values[r]), std::fabs(offline.series_values[r])});
      worst = std::max(worst, std::fabs(in_situ.series_values[r] - offline.series_values[r]));
    }
    EXPECT_LE(worst, 1e-12 * scale) << gr::coarsegrain::planar_component_name(c);
  }
  // The same steady part, cut flags and, to round-off, profiles and errors.
  EXPECT_EQ(in_situ.start, offline.start);
  EXPECT_EQ(in_situ.snapshots_used, offline.snapshots_used);
  EXPECT_EQ(in_situ.averaging_time, offline.averaging_time);
  EXPECT_EQ(in_situ.cut, offline.cut);
  EXPECT_EQ(in_situ.wall_bottom, offline.wall_bottom);
  EXPECT_EQ(in_situ.wall_top, offline.wall_top);
  for (const auto& [name, a] : in_situ.profiles) {
    const auto& b = offline.profiles.at(name);
    ASSERT_EQ(a.size(), b.size()) << name;
    const double scale = std::max(max_abs(a), max_abs(b));
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_LE(std::fabs(a[k] - b[k]), 1e-12 * scale) << name << " " << k;
  }
}

TEST(CgCli, OfflineFieldsFromDumpsEqualTheInSituFieldsAndSummarise) {
  ScratchDir dir("cg-offline");
  const auto run = dem_run(dir, short_case(dir), "r");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto cg = run_process({kCg, "r.run.h5", "-o", "fields.h5"}, dir.path());
  ASSERT_EQ(cg.exit_code, 0) << cg.err;
  EXPECT_EQ(field(cg.out, "fields"), "fields.h5");
  EXPECT_TRUE(fs::exists(dir / "fields.csv"));
  {
    // The CSV: a header of names, then "# " and each column's unit.
    std::ifstream csv(dir / "fields.csv");
    std::string names, units;
    std::getline(csv, names);
    std::getline(csv, units);
    EXPECT_EQ(names.rfind("z,phi,phi_error,vx,vx_error,", 0), 0u) << names;
    EXPECT_EQ(units.rfind("# d,1,1,d t0-1,d t0-1,", 0), 0u) << units;
    EXPECT_EQ(std::count(names.begin(), names.end(), ','), std::count(units.begin(), units.end(), ','));
  }
  {
    // /case is the run file's, copied verbatim.
    gr::h5::File run_file((dir / "r.run.h5").string(), gr::h5::Mode::ReadOnly);
    gr::h5::File fields_file((dir / "fields.h5").string(), gr::h5::Mode::ReadOnly);
    const gr::CaseInfo a = gr::coarsegrain::read_case_info(run_file.id());
    const gr::CaseInfo b = gr::coarsegrain::read_case_info(fields_file.id());
    EXPECT_EQ(a.text, b.text);
    EXPECT_EQ(a.effective, b.effective);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.geometry, b.geometry);
    EXPECT_EQ(a.mu_p, b.mu_p);
    EXPECT_EQ(a.P_wall, b.P_wall);
    EXPECT_EQ(a.V_wall, b.V_wall);
    EXPECT_EQ(b.dimension, 2);
    EXPECT_EQ(b.mu_p, 0.4);
    EXPECT_FALSE(b.tan_theta.has_value());
  }

  const PlanarGroup in_situ = read_planar_group((dir / "r.run.h5").string(), "fields/planar");
  const PlanarGroup offline = read_planar_group((dir / "fields.h5").string(), "fields/planar");
  expect_same_fields(in_situ, offline, 30);
  // Not vacuous: the run sheared, and the fields have material in them.
  EXPECT_GT(max_abs(in_situ.profiles.at("vx")), 0.1);
  EXPECT_GT(max_abs(in_situ.profiles.at("P")), 0.5);

  // --in-situ re-derives the run file's own fields from its series: bitwise.
  const auto again = run_process({kCg, "--in-situ", "r.run.h5", "-o", "insitu.h5"}, dir.path());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const PlanarGroup rederived = read_planar_group((dir / "insitu.h5").string(), "fields/planar");
  EXPECT_EQ(rederived.series_values, in_situ.series_values);
  EXPECT_EQ(rederived.cut, in_situ.cut);
  EXPECT_EQ(rederived.start, in_situ.start);
  for (const auto& [name, a] : in_situ.profiles) EXPECT_EQ(rederived.profiles.at(name), a) << name;

  // --summary prints the steady part, the kept planes and a table.
  const auto summary = run_process({kCg, "--summary", "fields.h5"}, dir.path());
  ASSERT_EQ(summary.exit_code, 0) << summary.err;
  EXPECT_NE(summary.out.find("steady from snapshot " + std::to_string(offline.start)), std::string::npos)
      << summary.out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(summary.out, m, std::regex("(\\d+) of (\\d+) planes kept"))) << summary.out;
  EXPECT_EQ(std::stoul(m[2]), offline.profiles.at("z").size());
  EXPECT_EQ(std::stol(m[1]), std::count(offline.cut.begin(), offline.cut.end(), 0));
  EXPECT_NE(summary.out.find("phi"), std::string::npos);
  std::istringstream lines(summary.out);
  std::string line;
  std::size_t rows = 0;
  while (std::getline(lines, line)) {
    std::istringstream row(line);
    double z, phi;
    if (row >> z >> phi) ++rows;  // a table row starts with z and phi
  }
  EXPECT_GE(rows, 20u) << summary.out;
}

TEST(CgCli, OfflineFieldsEqualInSituInALeesEdwardsBox) {
  // 3D, periodic in z with sliding images: the dump must carry the image
  // velocity (box attribute lees_edwards_velocity) for cg to see the same
  // images as dem-run. The cases/small Lees-Edwards box, compacted briefly.
  ScratchDir dir("cg-le");
  const std::string c = write_case(
      dir, "le.ini",
      "[system]\ndimension = 3\ngeometry = lees_edwards\nn_particles = 1000\nLx = 8\nLy = 8\n"
      "polydispersity = 0.2\npacking_fraction = 0.56\n"
      "[contact]\nkappa = 1e4\nrestitution = 0.24\nmu_p = 0.4\nkt_over_kn = 0.2857142857142857\n"
      "dt_over_tc = 0.06\n[load]\nshear_rate = 0.05\n[run]\ndelta_n = 100\nn_out = 10\n"
      "[prepare]\ncompaction_time = 4\n[output]\ndump_every = 1\n");
  const auto run = dem_run(dir, c, "le");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto cg = run_process({kCg, "le.run.h5", "-o", "le.h5"}, dir.path());
  ASSERT_EQ(cg.exit_code, 0) << cg.err;
  const PlanarGroup in_situ = read_planar_group((dir / "le.run.h5").string(), "fields/planar");
  const PlanarGroup offline = read_planar_group((dir / "le.h5").string(), "fields/planar");
  expect_same_fields(in_situ, offline, 10);
  // Not vacuous: the images move, so v_x spans about shear_rate * Lz.
  const auto& vx = in_situ.profiles.at("vx");
  EXPECT_GT(*std::max_element(vx.begin(), vx.end()) - *std::min_element(vx.begin(), vx.end()), 0.3);
}

TEST(CgCli, BadInputExitsWithCodeTwo) {
  ScratchDir dir("cg-errors");
  // 2 outputs, a dump every 2: a dump with a single frame.
  const std::string c = write_case(dir, "tiny.ini",
                                   case_2d("simple_shear", "P_wall_over_P0 = 1\nV_wall_over_V0 = 0.2\n", 50, 2,
                                           "[prepare]\ncompaction_time = 2\n[output]\ndump_every = 2\n"));
  const auto run = dem_run(dir, c, "t");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  fs::copy_file(dir / "t.run.h5", dir / "nodump.run.h5");  // a run file without its dump

  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{}, "needs an input"},
      {{"missing.run.h5", "-o", "out.h5"}, "no such file"},
      {{"--summary", "missing.h5"}, "no such file"},
      {{"nodump.run.h5", "-o", "out.h5"}, "no particle dump"},
      {{"t.run.h5", "-o", "out.h5"}, "fewer than two frames"},
      {{"t.run.h5", "-o", "out.h5", "--spacing", "0.6"}, ""},  // docs/coarse-graining.md: planes at most 0.5 d apart
      {{"t.run.h5", "-o", "out.h5", "--no-such-option"}, ""},
  };
  for (const auto& k : cases) {
    std::vector<std::string> argv = {kCg};
    argv.insert(argv.end(), k.args.begin(), k.args.end());
    const auto r = run_process(argv, dir.path());
    std::string shown;
    for (const auto& a : k.args) shown += a + " ";
    EXPECT_EQ(r.exit_code, 2) << shown << "\n" << r.err;
    if (!k.message.empty()) {
      EXPECT_NE(r.err.find(k.message), std::string::npos) << shown << "\n" << r.err;
    }
    EXPECT_FALSE(fs::exists(dir / "out.h5")) << shown;
    EXPECT_FALSE(fs::exists(dir / "out.h5.part")) << shown;
  }
}

}  // namespace

namespace {

// A damaged dump (a NaN position in a frame, a time column
// shorter than the frames) is an I/O error (exit 4) naming the file and the
// dataset, never an internal error.
TEST(CgCli, DamagedDumpIsExit4NamingTheDataset) {
  ScratchDir dir("cg-damaged");
  const std::string c = write_case(dir, "d.ini",
                                   case_2d("simple_shear", "P_wall_over_P0 = 1\nV_wall_over_V0 = 0.2\n", 50, 4,
                                           "[prepare]\ncompaction_time = 2\n[output]\ndump_every = 1\n"));
  const auto run = dem_run(dir, c, "d");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto damage = [&](const std::string& name, const std::function<void(gr::h5::File&)>& edit) {
    fs::copy_file(dir / "d.run.h5", dir / (name + ".run.h5"), fs::copy_options::overwrite_existing);
    fs::copy_file(dir / "d.dump.h5", dir / (name + ".dump.h5"), fs::copy_options::overwrite_existing);
    gr::h5::File f((dir / (name + ".dump.h5")).string(), gr::h5::Mode::ReadWrite);
    edit(f);
    f.close();
    return run_process({kCg, name + ".run.h5", "-o", name + ".out.h5"}, dir.path());
  };
  const std::string pos = "particles/all/position/value", time = "particles/all/position/time";
  const auto nan_position = damage("nanpos", [&](gr::h5::File& f) {
    std::vector<gr::h5::Size> dims;
    auto v = gr::h5::read_array<double>(f.id(), pos, &dims);
    v[v.size() / 2] = std::nan("");
    gr::h5::write_array(f.id(), pos, v, dims);
  });
  EXPECT_EQ(nan_position.exit_code, 4) << nan_position.err;
  EXPECT_NE(nan_position.err.find("nanpos.dump.h5: damaged dump: " + pos + " frame"), std::string::npos)
      << nan_position.err;
  const auto short_time = damage("shorttime", [&](gr::h5::File& f) {
    auto t = gr::h5::read_array<double>(f.id(), time);
    t.pop_back();
    gr::h5::write_array(f.id(), time, t, {t.size()});
  });
  EXPECT_EQ(short_time.exit_code, 4) << short_time.err;
  EXPECT_NE(short_time.err.find("damaged dump: " + time), std::string::npos) << short_time.err;
}

}  // namespace
