// dem/checkpoint (docs/file-formats.md, "Checkpoint"): every field of the
// state, the series and the run's counters comes back bit for bit (negative
// zeros included), for a walled 2D run and a Lees-Edwards 3D run after some
// steps, with each scalar and integer set to a value of its own so that two
// swapped slots cannot pass.
#include "dem/checkpoint.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "common/errors.hpp"
#include "common/hdf5_file.hpp"
#include "dem/observables.hpp"
#include "dem/planar_state.hpp"
#include "support/tiny_case.hpp"
#include "dem_test_support.hpp"

namespace {

using namespace gr::dem;
using namespace gr::dem::test;
namespace fs = std::filesystem;

template <class T>
void expect_same_bits(const std::vector<T>& a, const std::vector<T>& b, const char* name) {
  ASSERT_EQ(a.size(), b.size()) << name;
  EXPECT_TRUE(a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0) << name;
}

void expect_same_bits(double a, double b, const char* name) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)) << name << ": " << a << " vs " << b;
}

void expect_same_state(const SimulationState& a, const SimulationState& b) {
  const ParticleState &p = a.particles, &q = b.particles;
#define GR_SAME(field) expect_same_bits(p.field, q.field, #field)
  GR_SAME(x); GR_SAME(y); GR_SAME(z); GR_SAME(vx); GR_SAME(vy); GR_SAME(vz);
  GR_SAME(wx); GR_SAME(wy); GR_SAME(wz); GR_SAME(fx); GR_SAME(fy); GR_SAME(fz);
  GR_SAME(tx); GR_SAME(ty); GR_SAME(tz); GR_SAME(radius); GR_SAME(final_radius);
  GR_SAME(inv_mass); GR_SAME(inv_inertia); GR_SAME(mass); GR_SAME(id); GR_SAME(kind);
#undef GR_SAME
  const PairList &l = a.pairs, &m = b.pairs;
#define GR_SAME(field) expect_same_bits(l.field, m.field, "pairs." #field)
  GR_SAME(offset); GR_SAME(i); GR_SAME(j); GR_SAME(img_x); GR_SAME(img_y); GR_SAME(img_z);
  GR_SAME(xi_x); GR_SAME(xi_y); GR_SAME(xi_z); GR_SAME(as_j_offset); GR_SAME(as_j_pair);
  GR_SAME(x0); GR_SAME(y0); GR_SAME(z0); GR_SAME(le_shift0);
#undef GR_SAME
  EXPECT_EQ(l.builds, m.builds);
  EXPECT_EQ(a.box.dimension, b.box.dimension);
  EXPECT_EQ(a.box.periodic_z, b.box.periodic_z);
#define GR_SAME(field) expect_same_bits(a.field, b.field, #field)
  GR_SAME(box.Lx); GR_SAME(box.Ly); GR_SAME(box.Lz); GR_SAME(box.shear_rate); GR_SAME(box.le_shift);
  GR_SAME(top_wall.z); GR_SAME(top_wall.vz); GR_SAME(top_wall.vx); GR_SAME(top_wall.force_x);
  GR_SAME(top_wall.force_z); GR_SAME(top_wall.mass); GR_SAME(top_wall.surface_offset);
  GR_SAME(bottom_surface); GR_SAME(growth_start_scale); GR_SAME(bottom_force_x); GR_SAME(bottom_force_z);
#undef GR_SAME
  EXPECT_EQ(a.phase, b.phase);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.phase_step, b.phase_step);
  EXPECT_EQ(a.compaction_steps, b.compaction_steps);
}

// A state after 300 steps of a walled 2D run or a Lees-Edwards 3D run, with
// distinct values in every scalar slot (each a valid state) and a negative
// zero, and a series of three rows.
struct Stored {
  SimulationState state;
  RunSeries series;
};

Stored stored_state(bool lees_edwards) {
  OmpThreads one(1);
  const DemConfig c = lees_edwards ? periodic_config(3, {"system.n_particles=200", "system.Lx=5", "system.Ly=5",
                                                         "prepare.compaction_time=1"})
                                   : config_from_text(gr::testing::kTinyShear2dCase);
  Simulation sim(c, 11);
  for (int k = 0; k < 300; ++k) sim.step();
  Stored out{sim.state(), {}};
  SimulationState& s = out.state;
  s.box.shear_rate = 0.0625;
  s.box.le_shift = 1.125;
  s.pairs.le_shift0 = 0.875;
  s.top_wall.z = 13.5;
  s.top_wall.vz = -0.015625;
  s.top_wall.vx = 0.25;
  s.top_wall.force_x = -2.5;
  s.top_wall.force_z = -7.75;
  s.top_wall.mass = 3.0;
  s.top_wall.surface_offset = -0.4375;
  s.bottom_surface = 0.5625;
  s.growth_start_scale = 0.6875;
  s.bottom_force_x = 1.75;
  s.bottom_force_z = 9.25;
  s.pairs.builds = 17;
  s.phase = Phase::Production;
  s.step = 1234;
  s.phase_step = 234;
  s.compaction_steps = 1000;
  s.particles.vx[0] = -0.0;
  if (!lees_edwards) s.box.Lz = 0.0;
  const std::size_t cols = series_columns().size();
  for (int r = 0; r < 3; ++r) {
    std::vector<double> row(cols);
    for (std::size_t col = 0; col < cols; ++col) row[col] = 0.5 * r + 0.001 * static_cast<double>(col);
    out.series.rows.push_back(row);
  }
  out.series.rows[1][0] = -0.0;
  return out;
}

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("gr-ckpt-test-" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
};

class CheckpointRoundTrip : public ::testing::TestWithParam<bool> {};

TEST_P(CheckpointRoundTrip, EveryFieldComesBackBitForBit) {
  const bool lees_edwards = GetParam();
  Stored stored = stored_state(lees_edwards);
  SimulationState& s = stored.state;
  const RunSeries& series = stored.series;
  ASSERT_GT(s.pairs.size(), 0u);
  Scratch scratch;
  const fs::path& dir = scratch.dir;
  const std::string path = (dir / (lees_edwards ? "le.ckpt.h5" : "walls.ckpt.h5")).string();
  write_checkpoint(path, s, series, 5, 0xfedcba9876543210ull, "[system]\ndimension = 2\n# ü\n");
  const CheckpointData back = read_checkpoint(path);
  expect_same_state(s, back.state);
  EXPECT_EQ(back.dump_frames, 5);
  EXPECT_EQ(back.seed, 0xfedcba9876543210ull);
  EXPECT_EQ(back.case_effective, "[system]\ndimension = 2\n# ü\n");
  ASSERT_EQ(back.series.rows.size(), series.rows.size());
  for (std::size_t r = 0; r < series.rows.size(); ++r) expect_same_bits(series.rows[r], back.series.rows[r], "series row");
  EXPECT_TRUE(std::signbit(back.series.rows[1][0]));
  EXPECT_TRUE(std::signbit(back.state.particles.vx[0]));
  // The integers' slots, as old checkpoints have them (the format's order).
  {
    gr::h5::File f(path, gr::h5::Mode::ReadOnly);
    const gr::h5::Handle d = gr::h5::open_dataset(f.id(), "scalars/integers");
    EXPECT_EQ(gr::h5::read_string_list_attribute(d.id(), "names"),
              (std::vector<std::string>{"dimension", "periodic_z", "pair_list_builds", "phase", "step", "phase_step",
                                        "dump_frames", "compaction_steps"}));
    EXPECT_EQ(gr::h5::read_array<std::int64_t>(f.id(), "scalars/integers"),
              (std::vector<std::int64_t>{lees_edwards ? 3 : 2, lees_edwards ? 1 : 0, 17, 1, 1234, 234, 5, 1000}));
  }
  // A second checkpoint keeps the first as the previous one, unchanged.
  s.step = 1300;
  write_checkpoint(path, s, series, 6, 1, "x");
  EXPECT_EQ(read_checkpoint(path).state.step, 1300);
  EXPECT_EQ(read_checkpoint(previous_checkpoint_name(path)).state.step, 1234);
}

INSTANTIATE_TEST_SUITE_P(WallsAndLeesEdwards, CheckpointRoundTrip, ::testing::Values(false, true));

// Format 1 (docs/file-formats.md, "Checkpoint"): the scalars in one array
// scalars/reals and the series in one [rows][columns] array. A format-2 file
// rewritten that way by hand, in the order format 1 used, loads to the same state.
TEST(Checkpoint, AFormatOneFileStillLoads) {
  const Stored stored = stored_state(false);
  Scratch scratch;
  const std::string path = (scratch.dir / "old.ckpt.h5").string();
  write_checkpoint(path, stored.state, stored.series, 5, 3, "[system]\n");
  const char* const reals_order[] = {"Lx", "Ly", "Lz", "shear_rate", "le_shift", "le_shift0", "top_wall_z",
                                     "top_wall_vz", "top_wall_vx", "top_wall_force_x", "top_wall_force_z",
                                     "top_wall_mass", "top_wall_surface_offset", "bottom_surface",
                                     "growth_start_scale", "bottom_force_x", "bottom_force_z"};
  {
    namespace h5 = gr::h5;
    h5::File f(path, h5::Mode::ReadWrite);
    const h5::Location root = f.id();
    std::vector<double> reals;
    for (const char* name : reals_order) {
      reals.push_back(h5::read_array<double>(root, std::string("scalars/") + name).at(0));
      h5::remove(root, std::string("scalars/") + name);
    }
    h5::write_array_bitwise(root, "scalars/reals", reals, {reals.size()});
    const auto& cols = series_columns();
    std::vector<double> flat;
    for (const auto& row : stored.series.rows) flat.insert(flat.end(), row.begin(), row.end());
    h5::remove(root, "series");
    h5::write_array_bitwise(root, "series", flat, {stored.series.rows.size(), cols.size()});
    h5::write_attribute(root, "format", 1LL);
    f.close();
  }
  seal_checkpoint(path);
  const CheckpointData back = read_checkpoint(path);
  expect_same_state(stored.state, back.state);
  EXPECT_EQ(back.dump_frames, 5);
  ASSERT_EQ(back.series.rows.size(), stored.series.rows.size());
  for (std::size_t r = 0; r < stored.series.rows.size(); ++r)
    expect_same_bits(stored.series.rows[r], back.series.rows[r], "series row");
}

// A 2D state must keep every y component at +0 (dem/planar_state.hpp: the
// planar force loop leaves them out). A checkpoint that breaks it, even by a
// -0, is refused, naming the dataset; one after 300 steps of a 2D run keeps it.
TEST(Checkpoint, A2DStateWithANonzeroYComponentIsRefused) {
  Stored stored = stored_state(false);
  ASSERT_EQ(stored.state.box.dimension, 2);
  ASSERT_EQ(planar_state_violation(stored.state.particles, stored.state.pairs), "");
  ASSERT_GT(stored.state.pairs.size(), 0u);
  Scratch scratch;
  const std::string path = (scratch.dir / "planar.ckpt.h5").string();
  auto refused_naming = [&](SimulationState s, const std::string& dataset) {
    write_checkpoint(path, s, stored.series, 5, 3, "[system]\n");
    try {
      read_checkpoint(path);
      ADD_FAILURE() << "accepted a 2D state with a nonzero " << dataset;
    } catch (const gr::IoError& e) {
      EXPECT_NE(std::string(e.what()).find(dataset), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  SimulationState s = stored.state;
  s.particles.vy[3] = 1e-9;
  refused_naming(s, "particles/vy");
  s = stored.state;
  s.particles.wx[0] = -0.0;
  refused_naming(s, "particles/wx");
  s = stored.state;
  s.pairs.xi_y.back() = 1e-300;
  refused_naming(s, "pairs/xi_y");
  // A history reversed with its pair is -0 in y: accepted.
  s = stored.state;
  s.pairs.xi_y.back() = -0.0;
  write_checkpoint(path, s, stored.series, 5, 3, "[system]\n");
  EXPECT_NO_THROW(read_checkpoint(path));
}

TEST(Checkpoint, PreviousNameInsertsPrevBeforeTheExtension) {
  EXPECT_EQ(previous_checkpoint_name("run.ckpt.h5"), "run.ckpt.prev.h5");
  EXPECT_EQ(previous_checkpoint_name("run.ckpt"), "run.ckpt.prev");
}

}  // namespace
