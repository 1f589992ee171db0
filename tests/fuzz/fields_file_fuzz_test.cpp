// Seeded mutations of fields files given to their
// readers: a planar fields file with uncut planes (a golden one copied into
// the current format) to fit, fv-planar and cg --summary; a fresh one with
// its snapshot series to cg --in-situ; line fields (cg --lines of the golden
// inclined-chute run) to fv-chute --theta-file/--compare, fit and cg. Every
// reader ends with exit 0, 2, 3 or 4 (fv-chute also 5 or 6: a damaged but
// finite Theta can make a law without a steady state or an iteration that
// does not converge, which it reports as such), never a signal or exit 1,
// leaves no .part and writes no output unless it succeeds. Raw bit flips
// meet the whole-file seal; edits through the HDF5 layer are resealed, so
// the checks behind the seal must catch them. A value changed under its old
// checksum must always be exit 4 naming the file and the dataset.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "coarsegrain/fields_file.hpp"
#include "common/case_info.hpp"
#include "common/file_seal.hpp"
#include "common/hdf5_file.hpp"
#include "support/tiny_case.hpp"
#include "support/subprocess.hpp"

namespace {

using gr::testing::ProcessResult;
using gr::testing::run_process;
using gr::testing::ScratchDir;
namespace fs = std::filesystem;
namespace h5 = gr::h5;

const char* const kPlanarFields[] = {"z",     "phi",      "vx",       "Txx",      "P",       "tau", "gamma_dot",
                                     "mu",    "I",        "Theta",    "mu_error", "I_error", "Theta_error",
                                     "phi_error", "sigma_xz", "sigma_zz", "series/time", "series/phi", "series/Sxz"};
const char* const kLineFields[] = {"y", "z", "Theta", "vx", "vx_error", "mu", "I", "phi", "P", "Theta_error",
                                   "series/time", "series/phi", "series/vx"};

struct Reader {
  std::string name;
  std::vector<std::string> argv;  // FILE stands for the input
  std::string output;             // the file it writes when it succeeds ("" for none)
  bool solver = false;            // fv-chute: 5 and 6 are answers too
};

std::vector<std::string> with_input(std::vector<std::string> argv, const std::string& input) {
  for (auto& a : argv)
    if (a == "FILE") a = input;
  return argv;
}

std::vector<char> bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), {});
}

// A committed fields file of an earlier version (no checksums, no seal)
// copied through the HDF5 layer into a current one: every dataset the readers
// use with its checksum, the format, the mark and the seal.
void restamp_planar(const fs::path& from, const fs::path& to) {
  {
    h5::File in(from.string(), h5::Mode::ReadOnly);
    h5::File out(to.string(), h5::Mode::Truncate, gr::kSealBytes);
    const std::string g = "fields/planar/";
    for (const char* name : {"z", "phi", "vx", "Txx", "Tyy", "Tzz", "sigma_xz", "sigma_zz", "sigma_xx", "P", "tau",
                             "gamma_dot", "mu", "I", "Theta"}) {
      for (const std::string suffix : {"", "_error"}) {
        if (suffix == "_error" && std::string(name) == "z") continue;
        h5::Dims dims;
        const auto v = h5::read_array<double>(in.id(), g + name + suffix, &dims);
        h5::write_array(out.id(), g + name + suffix, v, dims);
      }
    }
    h5::Dims dims;
    const auto cut = h5::read_array<std::uint8_t>(in.id(), g + "cut", &dims);
    h5::write_array(out.id(), g + "cut", cut, dims);
    {
      const h5::Handle gi = h5::open_group(in.id(), "fields/planar"), go = h5::open_group(out.id(), "fields/planar");
      for (const char* a : {"start_snapshot", "steady_state_doubtful", "snapshots_used", "jackknife_blocks"})
        h5::write_attribute(go.id(), a, h5::read_integer_attribute(gi.id(), a));
      for (const char* a : {"statistical_inefficiency", "averaging_time", "wall_bottom", "wall_top"})
        h5::write_attribute(go.id(), a, h5::read_double_attribute(gi.id(), a));
      h5::write_attribute(go.id(), "start_indicator", h5::read_string_attribute(gi.id(), "start_indicator"));
    }
    gr::write_case_group(out.id(), gr::coarsegrain::read_case_info(in.id()));
    h5::write_attribute(out.id(), "program", std::string("cg"));
    h5::write_attribute(out.id(), "format", 2LL);
    h5::mark_checksummed(out.id());
    out.close();
  }
  gr::seal_file(to.string());
}

class FieldsFileFuzz : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir("fields-fuzz");
    // A planar fields file with uncut planes (fv-planar needs some): a
    // golden shear-gravity run's, brought to the current format.
    restamp_planar(fs::path(GR_SOURCE_DIR) / "golden" / "fit" / "S3-16-2d-mup0.4-shear_gravity.seed1.fields.h5",
                   *dir_ / "planar.fields.h5");
    // A fresh one with its snapshot series (cg --in-situ re-derives from it).
    std::ofstream(*dir_ / "case.ini") << gr::testing::kTinyShear2dCase;
    const auto run = run_process({GR_DEM_RUN, "case.ini", "-q", "--threads", "1", "-o", "tiny", "--set",
                                  "run.n_out=12"},
                                 dir_->path());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto cg = run_process({GR_CG, "tiny.run.h5", "--in-situ", "-o", "series.fields.h5"}, dir_->path());
    ASSERT_EQ(cg.exit_code, 0) << cg.err;
    // Line fields with their series: cg's of the golden inclined-chute run.
    const auto lines = run_process({GR_CG, (fs::path(GR_SOURCE_DIR) / "golden" / "dem" / "inclined3d.run.h5").string(),
                                    "--in-situ", "--lines", "20", "20", "-o", "lines.fields.h5"},
                                   dir_->path());
    ASSERT_EQ(lines.exit_code, 0) << lines.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static ScratchDir* dir_;
};
ScratchDir* FieldsFileFuzz::dir_ = nullptr;

struct Input {
  std::string file;  // in the suite's directory
  Reader reader;
};

// Each reader with the file it reads (a third of the mutations go to the line fields).
const std::vector<Input>& planar_inputs() {
  static const std::vector<Input> r = {
      {"planar.fields.h5", {"fit", {GR_FIT, "FILE", "--family", "2d-mup0.4", "--bootstrap", "2", "-o", "out.json"}, "out.json"}},
      {"planar.fields.h5", {"fv-planar", {GR_FV_PLANAR, "FILE", "--builtin", "2d-mup0.4", "-o", "out.h5"}, "out.h5"}},
      {"planar.fields.h5", {"cg --summary", {GR_CG, "--summary", "FILE"}, ""}},
      {"series.fields.h5", {"cg --in-situ", {GR_CG, "FILE", "--in-situ", "-o", "out.h5"}, "out.h5"}},
  };
  return r;
}

const std::vector<Input>& line_inputs() {
  static const std::vector<Input> r = {
      {"lines.fields.h5", {"fv-chute", {GR_FV_CHUTE, "--mu-model", "theta", "--theta-file", "FILE", "--compare", "FILE",
                                     "--W", "10", "--ny", "21", "--nz", "25", "-o", "out.h5"}, "out.h5", true}},
      {"lines.fields.h5", {"fit", {GR_FIT, "FILE", "--family", "3d-mup0.4", "--bootstrap", "2", "-o", "out.json"}, "out.json"}},
      {"lines.fields.h5", {"cg --in-situ --lines", {GR_CG, "FILE", "--in-situ", "--lines", "20", "20", "-o", "out.h5"}, "out.h5"}},
  };
  return r;
}

// Runs a reader on `input` in a clean work directory and checks the contract.
ProcessResult run_reader(const fs::path& work, const Reader& reader, const std::string& input,
                         const std::string& context) {
  for (const auto& e : fs::directory_iterator(work))
    if (e.path().filename() != input) fs::remove_all(e.path());
  const ProcessResult r = run_process(with_input(reader.argv, input), work);
  const std::string where = context + ": " + reader.name + ": exit " + std::to_string(r.exit_code) + "\n" + r.err;
  const bool answer = r.exit_code == 0 || r.exit_code == 2 || r.exit_code == 3 || r.exit_code == 4 ||
                      (reader.solver && (r.exit_code == 5 || r.exit_code == 6));
  EXPECT_TRUE(answer) << where;
  for (const auto& e : fs::directory_iterator(work))
    EXPECT_EQ(e.path().filename().string().find(".part"), std::string::npos) << where << "\nleft " << e.path();
  if (r.exit_code != 0 && !reader.output.empty()) {
    EXPECT_FALSE(fs::exists(work / reader.output)) << where << "\nwrote its output on failure";
  }
  if (r.exit_code == 4) {
    EXPECT_NE(r.err.find(input), std::string::npos) << where << "\nthe damaged file is not named";
  }
  return r;
}

TEST_F(FieldsFileFuzz, PristineFilesAreRead) {
  ScratchDir work("fields-fuzz-work");
  for (const auto* inputs : {&planar_inputs(), &line_inputs()})
    for (const auto& [file, reader] : *inputs) {
      fs::copy_file(*dir_ / file, work / "in.h5", fs::copy_options::overwrite_existing);
      const auto r = run_reader(work.path(), reader, "in.h5", file);
      // fit may find too few points in one small run (exit 2, and it says
      // so); every other reader succeeds.
      if (reader.name != "fit") {
        EXPECT_EQ(r.exit_code, 0) << reader.name << ": " << r.err;
      }
      EXPECT_NE(r.exit_code, 4) << reader.name << ": " << r.err;
    }
}

TEST_F(FieldsFileFuzz, AValueChangedUnderItsChecksumIsExit4NamingTheDataset) {
  ScratchDir work("fields-fuzz-sum");
  for (const auto* inputs : {&planar_inputs(), &line_inputs()}) {
    for (const auto& [file, reader] : *inputs) {
      const std::string dataset = inputs == &line_inputs() ? "fields/lines/Theta"
                                  : file == "series.fields.h5" ? "fields/planar/series/phi"
                                                               : "fields/planar/mu";
      fs::copy_file(*dir_ / file, work / "in.h5", fs::copy_options::overwrite_existing);
      {
        h5::File f((work / "in.h5").string(), h5::Mode::ReadWrite);
        const std::string sum = [&] {
          const h5::Handle d = h5::open_dataset(f.id(), dataset);
          return h5::read_string_attribute(d.id(), h5::kChecksumAttribute);
        }();
        h5::Dims dims;
        auto v = h5::read_array<double>(f.id(), dataset, &dims);
        v[v.size() / 2] = std::nextafter(v[v.size() / 2], 1e300);  // one ulp
        h5::write_array(f.id(), dataset, v, dims);
        const h5::Handle d = h5::open_dataset(f.id(), dataset);
        h5::write_attribute(d.id(), h5::kChecksumAttribute, sum);
        f.close();
      }
      gr::seal_file((work / "in.h5").string());  // resealed: the dataset's checksum must catch it
      const auto r = run_reader(work.path(), reader, "in.h5", file + " " + dataset);
      EXPECT_EQ(r.exit_code, 4) << reader.name << ": " << r.err;
      EXPECT_NE(r.err.find("in.h5: damaged file: " + dataset + ": checksum mismatch"), std::string::npos)
          << reader.name << ": " << r.err;
    }
  }
}

const double kAbsurdValues[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(), 1e308, -1e308, 1e117, -1.0, 0.0, 1e-300};

// One attribute the readers rely on, set out of range; returns what was changed.
template <class Pick>
std::string damage_attribute(h5::File& f, const std::string& group, bool lines, bool has_series, Pick& pick) {
  const auto which = pick(4);
  if (which == 0) {
    h5::write_attribute(f.id(), "format", static_cast<long long>(pick(2) ? 7 : -1));
    return "format";
  }
  if (which == 1) {
    const h5::Handle g = h5::open_group(f.id(), group.substr(0, group.size() - 1));
    h5::write_attribute(g.id(), "start_snapshot", -5LL);
    return group + "@start_snapshot";
  }
  if (which == 2 && has_series) {
    const h5::Handle g = h5::open_group(f.id(), group + "series");
    const char* name = lines ? (pick(2) ? "ny" : "nz") : (pick(2) ? "dimension" : "periodic_z");
    h5::write_attribute(g.id(), name, pick(2) ? 1000000000LL : -3LL);
    return group + "series@" + name;
  }
  const h5::Handle g = h5::open_group(f.id(), "case");
  h5::write_attribute(g.id(), "dimension", 7LL);
  return "case@dimension";
}

// Rewritten through the HDF5 layer (a valid checksum: the structural checks
// must catch it): one absurd value (kind 3), a dataset one value short (kind
// 4), or an attribute; then resealed. Returns what was changed.
template <class Pick>
std::string damage_through_hdf5(const fs::path& in, std::uint64_t kind, bool lines, bool has_series,
                                const std::string& group, Pick& pick) {
  const auto& names = lines ? std::vector<std::string>(std::begin(kLineFields), std::end(kLineFields))
                            : std::vector<std::string>(std::begin(kPlanarFields), std::end(kPlanarFields));
  std::string name = names[pick(names.size())];
  if (!has_series && name.rfind("series/", 0) == 0) name = "mu";
  const std::string dataset = group + name;
  std::string what;
  h5::File f(in.string(), h5::Mode::ReadWrite);
  h5::Dims dims;
  auto v = h5::read_array<double>(f.id(), dataset, &dims);
  if (kind == 3 && !v.empty()) {  // one absurd value
    v[pick(v.size())] = kAbsurdValues[pick(std::size(kAbsurdValues))];
    h5::write_array_bitwise(f.id(), dataset, v, dims);
    what = dataset + ": a value";
  } else if (kind == 4 && !v.empty()) {  // a shorter dataset
    v.resize(v.size() - 1);
    h5::write_array(f.id(), dataset, v, {v.size()});
    what = dataset + ": one value short";
  } else {
    what = damage_attribute(f, group, lines, has_series, pick);
  }
  f.close();
  gr::seal_file(in.string());  // resealed: the checks behind the seal must catch it
  return what;
}

TEST_F(FieldsFileFuzz, SeededMutationsNeverCrash) {
  const auto start = std::chrono::steady_clock::now();
  std::mt19937_64 rng(424242);
  auto pick = [&](std::uint64_t n) { return std::uniform_int_distribution<std::uint64_t>(0, n - 1)(rng); };
  ScratchDir work("fields-fuzz-mut");
  int counts[256] = {};
  const int kMutations = 240;
  for (int m = 0; m < kMutations; ++m) {
    const bool lines = m % 3 == 2;  // a third on the line fields
    const auto& inputs = lines ? line_inputs() : planar_inputs();
    const auto& [file, reader] = inputs[pick(inputs.size())];
    const std::string group = lines ? "fields/lines/" : "fields/planar/";
    const bool has_series = lines || file == "series.fields.h5";
    const fs::path in = work / "in.h5";
    std::string what;
    const auto kind = pick(6);
    if (kind <= 1) {  // bit flips anywhere (HDF5 metadata included)
      std::vector<char> b = bytes_of(*dir_ / file);
      const auto flips = 1 + pick(6);
      for (std::uint64_t k = 0; k < flips; ++k) b[pick(b.size())] ^= static_cast<char>(1u << pick(8));
      std::ofstream(in, std::ios::binary | std::ios::trunc).write(b.data(), static_cast<long>(b.size()));
      what = std::to_string(flips) + " bit flips";
    } else if (kind == 2) {  // truncated
      fs::copy_file(*dir_ / file, in, fs::copy_options::overwrite_existing);
      fs::resize_file(in, pick(fs::file_size(in)));
      what = "truncated";
    } else {
      fs::copy_file(*dir_ / file, in, fs::copy_options::overwrite_existing);
      what = damage_through_hdf5(in, kind, lines, has_series, group, pick);
    }
    if (const char* keep = std::getenv("GR_FUZZ_KEEP"))  // debugging: keep every mutated file
      fs::copy_file(in, fs::path(keep) / ("mutation" + std::to_string(m) + ".h5"), fs::copy_options::overwrite_existing);
    const std::string context = "mutation " + std::to_string(m) + " of " + file + " (" + what + ")";
    const auto r = run_reader(work.path(), reader, "in.h5", context);
    ++counts[r.exit_code & 255];
    // Raw damage to a sealed file never reaches HDF5: the seal reports it.
    if (kind <= 2) {
      EXPECT_EQ(r.exit_code, 4) << context << ": " << r.err;
      EXPECT_NE(r.err.find("in.h5: damaged fields file"), std::string::npos) << context << ": " << r.err;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("fields-file fuzz: %d mutations in %.1f s: exit 0: %d, 2: %d, 4: %d, 5: %d, 6: %d\n", kMutations,
              seconds, counts[0], counts[2], counts[4], counts[5], counts[6]);
  EXPECT_GT(counts[4], kMutations / 3);  // most damage is reported as damage
}

}  // namespace
