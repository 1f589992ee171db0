// fit/fields_input.hpp: family names, reading the kept points of a cg fields
// file (written here with gr::h5 in the fields layout: the group /case with
// its typed attributes, /fields/planar with the fields, their *_error and the
// uint8 cut flags), and selecting one family.
#include "fit/fields_input.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "common/case_info.hpp"
#include "common/errors.hpp"
#include "common/hdf5_file.hpp"
#include "fit/gaussian.hpp"

namespace {

using gr::fit::FieldsInput;
using gr::fit::testing::expect_input_error;

const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string temp_path(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return (std::filesystem::path(::testing::TempDir()) /
          (std::string("gr_fit_fields_") + info->name() + "_" + name + ".fields.h5"))
      .string();
}

gr::CaseInfo run_case(int dimension, double mu_p, const std::string& geometry = "simple_shear") {
  gr::CaseInfo c;
  c.source = "tiny.ini";
  c.text = "# tiny case\n[system]\ndimension = " + std::to_string(dimension) + "\n";
  c.effective = "system.dimension = " + std::to_string(dimension) + "\n";
  c.dem_version = "test";
  c.seed = 1;
  c.dimension = dimension;
  c.geometry = geometry;
  c.mu_p = mu_p;
  c.Lx = 40;
  return c;
}

// The planar group of a cg fields file: point k has I = 0.01 (k + 1),
// mu = 0.3 + 0.01 k, Theta = 1e-3 (k + 1), phi = 0.6 - 0.001 k, each error 1%
// of its value, and cut == 0; tests change single values before writing.
struct Planar {
  std::vector<double> I, mu, theta, phi;
  std::vector<std::uint8_t> cut;
};

Planar planar(std::size_t n) {
  Planar p;
  for (std::size_t k = 0; k < n; ++k) {
    p.I.push_back(0.01 * static_cast<double>(k + 1));
    p.mu.push_back(0.3 + 0.01 * static_cast<double>(k));
    p.theta.push_back(1e-3 * static_cast<double>(k + 1));
    p.phi.push_back(0.6 - 0.001 * static_cast<double>(k));
    p.cut.push_back(0);
  }
  return p;
}

std::vector<double> percent(const std::vector<double>& v) {
  std::vector<double> e;
  for (double x : v) e.push_back(0.01 * std::fabs(x));  // a standard error is never negative
  return e;
}

// A fields file with /case from `info` (none if null; then `raw_case`, if
// given, writes a hand-made /case instead) and the planar group.
void write_fields_file(const std::string& path, const gr::CaseInfo* info, const Planar* p,
                       const std::function<void(gr::h5::Location)>& raw_case = {},
                       const std::string& group = "fields/planar") {
  gr::h5::File f(path, gr::h5::Mode::Truncate);
  if (info) gr::write_case_group(f.id(), *info);
  if (raw_case) raw_case(f.id());
  gr::h5::write_attribute(f.id(), "program", std::string("cg"));
  if (!p) return;
  const gr::h5::Size n = p->I.size();
  const auto put = [&](const std::string& name, const std::vector<double>& v) {
    gr::h5::write_array(f.id(), group + "/" + name, v, {n});
    gr::h5::write_array(f.id(), group + "/" + name + "_error", percent(v), {n});
  };
  put("I", p->I);
  put("mu", p->mu);
  put("Theta", p->theta);
  put("phi", p->phi);
  std::vector<double> z(n);
  for (std::size_t k = 0; k < n; ++k) z[k] = 1.0 + 0.25 * static_cast<double>(k);
  gr::h5::write_array(f.id(), group + "/z", z, {n});
  gr::h5::write_array(f.id(), group + "/cut", p->cut, {p->cut.size()});
}

TEST(FieldsInput, ParseFamily) {
  int d = 0;
  double mu_p = 0;
  gr::fit::parse_family("3d-mup0.4", &d, &mu_p);
  EXPECT_EQ(d, 3);
  EXPECT_DOUBLE_EQ(mu_p, 0.4);
  gr::fit::parse_family("2d-mup0.1", &d, &mu_p);
  EXPECT_EQ(d, 2);
  EXPECT_DOUBLE_EQ(mu_p, 0.1);
  for (const std::string bad : {"4d-mup0.4", "3d", "3d-mupx", "1d-mup0.4", "3d-mu0.4", "3d-mup-0.4",
                                "3d-mup0.4x", "", "d-mup0.4"}) {
    d = -7;
    expect_input_error([&] { gr::fit::parse_family(bad, &d, &mu_p); }, "expected DIMd-mupMU");
    EXPECT_EQ(d, -7) << bad << ": outputs written on failure";
  }
}

TEST(FieldsInput, KeepsExactlyTheUncutPointsWithPositiveIMuTheta) {
  Planar p = planar(10);
  p.cut[1] = 1;        // too little total shear
  p.cut[2] = 4 | 2;    // near a wall, loose
  p.I[3] = 0.0;        // not flowing
  p.mu[4] = -0.1;      // sign trouble
  p.theta[5] = 0.0;
  p.I[6] = -0.5;
  p.cut[9] = 8;        // P <= 0
  const std::vector<std::size_t> kept = {0, 7, 8};
  const gr::CaseInfo info = run_case(2, 0.4);
  const std::string path = temp_path("a");
  write_fields_file(path, &info, &p);

  FieldsInput in;
  gr::fit::read_fields_file(path, in);
  ASSERT_EQ(in.runs.size(), 1u);
  EXPECT_EQ(in.runs[0].source, path);
  EXPECT_EQ(in.runs[0].geometry, "simple_shear");
  EXPECT_EQ(in.runs[0].dimension, 2);
  EXPECT_DOUBLE_EQ(in.runs[0].mu_p, 0.4);
  ASSERT_EQ(in.points.size(), kept.size());
  for (std::size_t j = 0; j < kept.size(); ++j) {
    const auto& q = in.points[j];
    const std::size_t k = kept[j];
    SCOPED_TRACE("point " + std::to_string(k));
    EXPECT_EQ(q.run, 0u);
    EXPECT_EQ(q.I, p.I[k]);  // read back bit for bit
    EXPECT_EQ(q.mu, p.mu[k]);
    EXPECT_EQ(q.theta, p.theta[k]);
    EXPECT_EQ(q.phi, p.phi[k]);
    EXPECT_EQ(q.I_err, 0.01 * p.I[k]);
    EXPECT_EQ(q.mu_err, 0.01 * p.mu[k]);
    EXPECT_EQ(q.theta_err, 0.01 * p.theta[k]);
    EXPECT_EQ(q.phi_err, 0.01 * p.phi[k]);
  }
  EXPECT_TRUE(in.skipped.empty());

  // A second file is a second run, appended.
  const gr::CaseInfo info3 = run_case(3, 0.1, "inclined_plane");
  const std::string path2 = temp_path("b");
  Planar p2 = planar(4);
  write_fields_file(path2, &info3, &p2);
  gr::fit::read_fields_file(path2, in);
  ASSERT_EQ(in.runs.size(), 2u);
  EXPECT_EQ(in.runs[1].dimension, 3);
  EXPECT_DOUBLE_EQ(in.runs[1].mu_p, 0.1);
  EXPECT_EQ(in.runs[1].geometry, "inclined_plane");
  ASSERT_EQ(in.points.size(), kept.size() + 4);
  for (std::size_t j = kept.size(); j < in.points.size(); ++j) EXPECT_EQ(in.points[j].run, 1u);
  std::filesystem::remove(path);
  std::filesystem::remove(path2);
}

TEST(FieldsInput, AllCutGroupIsListedAsSkipped) {
  Planar p = planar(3);
  for (auto& c : p.cut) c = 1;
  const gr::CaseInfo info = run_case(3, 0.4);
  const std::string path = temp_path("a");
  write_fields_file(path, &info, &p);
  FieldsInput in;
  gr::fit::read_fields_file(path, in);
  EXPECT_TRUE(in.points.empty());
  ASSERT_EQ(in.skipped.size(), 1u);
  EXPECT_NE(in.skipped[0].find(path), std::string::npos);
  EXPECT_NE(in.skipped[0].find("every point is cut"), std::string::npos);
  std::filesystem::remove(path);
}

// --max-I-error: a point whose I error exceeds the given fraction of I is
// left out and counted in `skipped`; one at the limit stays (every error of
// the fixture is 1%).
TEST(FieldsInput, PointsWithTooUncertainIAreLeftOutAndCounted) {
  Planar p = planar(4);
  p.cut[1] = 1;  // cut points are not counted among those left out
  const gr::CaseInfo info = run_case(2, 0.4);
  const std::string path = temp_path("a");
  write_fields_file(path, &info, &p);
  for (double limit : {0.0, 0.01, 0.02}) {
    SCOPED_TRACE("limit " + std::to_string(limit));
    FieldsInput in;
    in.max_relative_I_error = limit;
    gr::fit::read_fields_file(path, in);
    EXPECT_EQ(in.points.size(), 3u);
    EXPECT_TRUE(in.skipped.empty());
  }
  FieldsInput in;
  in.max_relative_I_error = 0.005;
  gr::fit::read_fields_file(path, in);
  EXPECT_TRUE(in.points.empty());
  ASSERT_EQ(in.skipped.size(), 2u);
  EXPECT_NE(in.skipped[0].find(path), std::string::npos);
  EXPECT_NE(in.skipped[0].find("3 of 3 kept points left out, I error above 0.005 I"), std::string::npos)
      << in.skipped[0];
  EXPECT_NE(in.skipped[1].find("every point is cut"), std::string::npos);
  // The setting goes with the family selection.
  EXPECT_EQ(gr::fit::select_family(in, 2, 0.4).max_relative_I_error, 0.005);
  std::filesystem::remove(path);
}

// --I-range: points with I outside [I_min, I_max] are left out and counted;
// the ends are inclusive (the fixture's I are 0.01, 0.02, 0.03, 0.04, 0.05).
TEST(FieldsInput, PointsOutsideTheIRangeAreLeftOutAndCounted) {
  Planar p = planar(5);
  p.cut[0] = 1;  // cut points are not counted among those left out
  const gr::CaseInfo info = run_case(2, 0.4);
  const std::string path = temp_path("range");
  write_fields_file(path, &info, &p);
  FieldsInput in;
  in.I_min = 0.02;
  in.I_max = 0.04;
  gr::fit::read_fields_file(path, in);
  ASSERT_EQ(in.points.size(), 3u);
  EXPECT_DOUBLE_EQ(in.points.front().I, 0.02);
  EXPECT_DOUBLE_EQ(in.points.back().I, 0.04);
  in = FieldsInput();
  in.I_min = 0.025;
  in.I_max = 0.035;
  gr::fit::read_fields_file(path, in);
  ASSERT_EQ(in.points.size(), 1u);
  ASSERT_EQ(in.skipped.size(), 1u);
  EXPECT_NE(in.skipped[0].find("3 of 4 kept points left out, I outside [0.025, 0.035]"), std::string::npos)
      << in.skipped[0];
  const FieldsInput fam = gr::fit::select_family(in, 2, 0.4);  // the setting goes with the selection
  EXPECT_EQ(fam.I_min, 0.025);
  EXPECT_EQ(fam.I_max, 0.035);
  std::filesystem::remove(path);
}

// A hand-made /case with every attribute read_case_info needs, except
// `omit`, and with `dimension` and a string mu_p when asked.
std::function<void(gr::h5::Location)> hand_made_case(const std::string& omit, long long dimension = 3,
                                                     bool mu_p_as_text = false) {
  return [=](gr::h5::Location f) {
    gr::h5::write_string(f, "case/text", "[system]\ndimension = 3\n");
    gr::h5::write_string(f, "case/effective", "system.dimension = 3\n");
    gr::h5::Handle g = gr::h5::open_group(f, "case");
    const auto put = [&](const std::string& name, auto value) {
      if (name != omit) gr::h5::write_attribute(g.id(), name, value);
    };
    put("source", std::string("tiny.ini"));
    put("dem_version", std::string("test"));
    put("seed", 1LL);
    put("dimension", dimension);
    put("geometry", std::string("simple_shear"));
    if (mu_p_as_text)
      put("mu_p", std::string("abc"));
    else
      put("mu_p", 0.4);
    put("Lx", 40.0);
  };
}

TEST(FieldsInput, FileWithoutCaseOrFieldsIsAnInputErrorNamingIt) {
  const Planar p = planar(3);
  {
    const std::string path = temp_path("nocase");
    write_fields_file(path, nullptr, &p);
    FieldsInput in;
    expect_input_error([&] { gr::fit::read_fields_file(path, in); }, path + ": /case: no case group");
    EXPECT_TRUE(in.runs.empty());
    EXPECT_TRUE(in.points.empty());
    std::filesystem::remove(path);
  }
  {
    // /case without mu_p.
    const std::string path = temp_path("nomup");
    write_fields_file(path, nullptr, &p, hand_made_case("mu_p"));
    FieldsInput in;
    expect_input_error([&] { gr::fit::read_fields_file(path, in); }, path + ": /case: attribute mu_p is missing");
    std::filesystem::remove(path);
  }
  {
    // /case but no fields group.
    const gr::CaseInfo info = run_case(3, 0.4);
    const std::string path = temp_path("nofields");
    write_fields_file(path, &info, nullptr);
    FieldsInput in;
    expect_input_error([&] { gr::fit::read_fields_file(path, in); }, path + ": no coarse-grained fields");
    EXPECT_TRUE(in.runs.empty());
    std::filesystem::remove(path);
  }
  {
    // The old layout (/planar): not read, and no probing for it.
    const gr::CaseInfo info = run_case(3, 0.4);
    const std::string path = temp_path("oldlayout");
    write_fields_file(path, &info, &p, {}, "planar");
    FieldsInput in;
    expect_input_error([&] { gr::fit::read_fields_file(path, in); }, path + ": no coarse-grained fields");
    std::filesystem::remove(path);
  }
}

TEST(FieldsInput, SelectFamilyFiltersAndRenumbersRuns) {
  // Four runs: 3D 0.4, 2D 0.4, 2D 0.1, 2D 0.4 with 2, 3, 4, 5 points.
  const std::vector<std::pair<int, double>> families = {{3, 0.4}, {2, 0.4}, {2, 0.1}, {2, 0.4}};
  FieldsInput all;
  std::vector<std::string> paths;
  for (std::size_t r = 0; r < families.size(); ++r) {
    const gr::CaseInfo info = run_case(families[r].first, families[r].second, r == 3 ? "inclined_plane" : "simple_shear");
    paths.push_back(temp_path(std::to_string(r)));
    const Planar p = planar(r + 2);
    write_fields_file(paths.back(), &info, &p);
    gr::fit::read_fields_file(paths.back(), all);
  }
  ASSERT_EQ(all.points.size(), 2u + 3 + 4 + 5);
  all.skipped.push_back("earlier: kept");

  const FieldsInput two = gr::fit::select_family(all, 2, 0.4);
  ASSERT_EQ(two.runs.size(), 2u);
  EXPECT_EQ(two.runs[0].source, paths[1]);
  EXPECT_EQ(two.runs[1].source, paths[3]);
  EXPECT_EQ(two.runs[1].geometry, "inclined_plane");
  ASSERT_EQ(two.points.size(), 3u + 5);
  for (std::size_t j = 0; j < two.points.size(); ++j) {
    EXPECT_EQ(two.points[j].run, j < 3 ? 0u : 1u);  // runs 1 and 3 become 0 and 1
    EXPECT_EQ(two.points[j].I, 0.01 * static_cast<double>(j < 3 ? j + 1 : j - 3 + 1));
  }
  // The runs left out are listed, and earlier skips are carried over.
  ASSERT_EQ(two.skipped.size(), 3u);
  EXPECT_NE(two.skipped[0].find(paths[0]), std::string::npos);
  EXPECT_NE(two.skipped[1].find(paths[2]), std::string::npos);
  EXPECT_EQ(two.skipped[2], "earlier: kept");

  const FieldsInput three = gr::fit::select_family(all, 3, 0.4);
  ASSERT_EQ(three.runs.size(), 1u);
  ASSERT_EQ(three.points.size(), 2u);
  EXPECT_EQ(three.points[1].run, 0u);
  EXPECT_TRUE(gr::fit::select_family(all, 3, 0.1).runs.empty());
  EXPECT_TRUE(gr::fit::select_family(all, 3, 0.1).points.empty());
  for (const auto& path : paths) std::filesystem::remove(path);
}

// Formerly known gaps, now covered: parse_family rejects "nan" and "inf";
// bad values of /case (a text mu_p, no dimension, dimension 4) and datasets of
// different lengths are input errors naming the file.
TEST(FieldsInput, ParseFamilyRejectsNonFiniteMuP) {
  int d = 0;
  double mu_p = 0;
  for (const std::string bad : {"3d-mupnan", "3d-mupinf"})
    expect_input_error([&] { gr::fit::parse_family(bad, &d, &mu_p); }, "expected DIMd-mupMU");
}

TEST(FieldsInput, BadCaseValuesAreInputErrorsNamingTheFile) {
  const Planar p = planar(3);
  const std::vector<std::pair<std::function<void(gr::h5::Location)>, std::string>> cases = {
      {hand_made_case("", 3, true), "mu_p"},
      {hand_made_case("dimension"), "dimension"},
      {hand_made_case("", 4), "dimension"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const std::string path = temp_path(std::to_string(k));
    write_fields_file(path, nullptr, &p, cases[k].first);
    FieldsInput in;
    expect_input_error([&] { gr::fit::read_fields_file(path, in); }, path);
    expect_input_error([&] { gr::fit::read_fields_file(path, in); }, cases[k].second);
    std::filesystem::remove(path);
  }
}

// Damage is an I/O error (exit 4) naming the file, the dataset and what is
// wrong: lengths that disagree, a NaN (no fields file
// holds one), a cut flag outside 1 | 2 | 4 | 8, heights out of order.
void expect_damaged(const Planar& p, const std::string& what) {
  const gr::CaseInfo info = run_case(3, 0.4);
  const std::string path = temp_path("damaged");
  write_fields_file(path, &info, &p);
  FieldsInput in;
  try {
    gr::fit::read_fields_file(path, in);
    ADD_FAILURE() << "accepted: " << what;
  } catch (const gr::IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": damaged fields file: " + what), std::string::npos) << e.what();
  }
  EXPECT_TRUE(in.points.empty());
  std::filesystem::remove(path);
}

TEST(FieldsInput, DatasetsOfDifferentLengthsAreDamage) {
  Planar p = planar(6);
  p.cut.resize(2);  // 6 values of I, mu, ... but 2 cut flags
  expect_damaged(p, "fields/planar/cut: shape (2), expected (6)");
}

TEST(FieldsInput, NonFiniteValuesAndUnknownCutFlagsAreDamage) {
  Planar p = planar(6);
  p.I[2] = kNaN;
  expect_damaged(p, "fields/planar/I: non-finite value nan at index 2");
  p = planar(6);
  p.theta[4] = std::numeric_limits<double>::infinity();
  expect_damaged(p, "fields/planar/Theta: non-finite value inf at index 4");
  p = planar(6);
  p.cut[3] = 16;
  expect_damaged(p, "fields/planar/cut: flags 16 at index 3");
  p = planar(6);
  p.phi[0] = -kNaN;
  expect_damaged(p, "fields/planar/phi: non-finite value");
}

}  // namespace

namespace {

// fit --theta: the points carry the Theta dataset asked for, errors included,
// and a file without it is refused naming the file and the dataset.
TEST(FieldsInput, TheThetaDatasetIsTheOneAskedFor) {
  Planar p = planar(4);
  const gr::CaseInfo info = run_case(2, 0.4);
  const std::string path = temp_path("centre");
  write_fields_file(path, &info, &p);
  {
    gr::h5::File f(path, gr::h5::Mode::ReadWrite);
    std::vector<double> centre, centre_err;
    for (double t : p.theta) {
      centre.push_back(0.9 * t);
      centre_err.push_back(0.02 * t);
    }
    gr::h5::write_array(f.id(), "fields/planar/Theta_centre", centre, {centre.size()});
    gr::h5::write_array(f.id(), "fields/planar/Theta_centre_error", centre_err, {centre.size()});
  }
  FieldsInput paper, centre;
  gr::fit::read_fields_file(path, paper);
  centre.theta_dataset = "Theta_centre";
  gr::fit::read_fields_file(path, centre);
  ASSERT_EQ(paper.points.size(), 4u);
  ASSERT_EQ(centre.points.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(paper.points[k].theta, p.theta[k]);
    EXPECT_EQ(centre.points[k].theta, 0.9 * p.theta[k]);
    EXPECT_EQ(centre.points[k].theta_err, 0.02 * p.theta[k]);
    EXPECT_EQ(centre.points[k].mu, paper.points[k].mu);
  }
  EXPECT_EQ(gr::fit::select_family(centre, 2, 0.4).theta_dataset, "Theta_centre");

  FieldsInput collective;
  collective.theta_dataset = "Theta_collective";
  expect_input_error([&] { gr::fit::read_fields_file(path, collective); }, "no dataset Theta_collective");
  EXPECT_TRUE(collective.runs.empty());
  FieldsInput unknown;
  unknown.theta_dataset = "Txx";
  expect_input_error([&] { gr::fit::read_fields_file(path, unknown); }, "not a Theta dataset");
}

}  // namespace
