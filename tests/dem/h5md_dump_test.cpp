// dem/h5md_dump (docs/file-formats.md, "Particle dump"): frames written from
// states in a shuffled memory order come back through coarsegrain/dump_reader
// exactly: in id order, positions wrapped into the periodic box, the 2D
// layout (x, z) and its four stress components, the final radii, the kinds,
// times, box and Lees-Edwards velocity. A restart drops the frames after
// its checkpoint.
#include "dem/h5md_dump.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <unistd.h>

#include "coarsegrain/dump_reader.hpp"
#include "dem/box.hpp"
#include "support/dump_fixture.hpp"

namespace {

using gr::testing::DumpFixture;
namespace fs = std::filesystem;

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("gr-dump-test-" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
};

void expect_frames_match(const std::string& path, const DumpFixture& d) {
  gr::coarsegrain::DumpReader reader(path);
  ASSERT_EQ(reader.frames(), d.states.size());
  for (std::size_t f = 0; f < d.states.size(); ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    const gr::dem::SimulationState& s = d.states[f];
    const gr::dem::ParticleState& p = s.particles;
    const int dim = s.box.dimension;
    const gr::coarsegrain::ParticleFrame& fr = reader.frame(f);
    ASSERT_EQ(fr.n, p.size());
    EXPECT_EQ(fr.dimension, dim);
    EXPECT_EQ(fr.time, d.times[f]);
    EXPECT_EQ(fr.Lx, s.box.Lx);
    EXPECT_EQ(fr.Ly, s.box.Ly);
    EXPECT_EQ(fr.periodic_z, s.box.periodic_z);
    EXPECT_EQ(fr.le_velocity, d.le_velocity);
    if (s.box.periodic_z) {
      EXPECT_EQ(fr.Lz, s.box.Lz);
    }
    const std::vector<std::uint32_t> at = p.index_of_id();
    for (std::size_t id = 0; id < p.size(); ++id) {
      const std::uint32_t k = at[id];
      EXPECT_EQ(fr.x[id], gr::dem::wrap(p.x[k], s.box.Lx)) << id;
      EXPECT_EQ(fr.y[id], dim == 3 ? gr::dem::wrap(p.y[k], s.box.Ly) : 0.0) << id;
      EXPECT_EQ(fr.z[id], p.z[k]) << id;
      EXPECT_EQ(fr.vx[id], p.vx[k]) << id;
      EXPECT_EQ(fr.vy[id], dim == 3 ? p.vy[k] : 0.0) << id;
      EXPECT_EQ(fr.vz[id], p.vz[k]) << id;
      EXPECT_EQ(fr.radius[id], d.states.front().particles.final_radius[k]) << id;
      EXPECT_EQ(fr.kind[id], p.kind[k]) << id;
      const double* sig = &d.contact_stress[f][9 * k];
      for (int c = 0; c < 9; ++c) {
        // 2D stores xx xz zx zz; the y row and column come back as zeros.
        const bool in_2d = c == 0 || c == 2 || c == 6 || c == 8;
        EXPECT_EQ(fr.contact_stress[9 * id + c], dim == 3 || in_2d ? sig[c] : 0.0) << id << " component " << c;
      }
    }
  }
}

class DumpRoundTrip : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(DumpRoundTrip, FramesComeBackExactlyInIdOrder) {
  const auto [dim, lees_edwards] = GetParam();
  Scratch scratch;
  const DumpFixture d = gr::testing::make_dump_fixture(dim, lees_edwards);
  const std::string path = (scratch.dir / "run.dump.h5").string();
  gr::testing::write_dump(path, d);
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".part"));
  EXPECT_TRUE(fs::exists(path + ".xdmf"));
  expect_frames_match(path, d);
}

INSTANTIATE_TEST_SUITE_P(TwoAndThreeDimensions, DumpRoundTrip,
                         ::testing::Values(std::tuple{3, false}, std::tuple{3, true}, std::tuple{2, false},
                                           std::tuple{2, true}));

TEST(H5mdDump, ARestartDropsTheFramesAfterItsCheckpointAndAppendsAfterThem) {
  Scratch scratch;
  DumpFixture d = gr::testing::make_dump_fixture(3, false, 7, 4);
  const std::string path = (scratch.dir / "run.dump.h5").string();
  {
    // Four frames written, the run killed (no finish): the .part is the live file.
    gr::dem::H5mdDump dump(path, d.states.front(), false, 0, 0.0);
    for (std::size_t f = 0; f < 4; ++f) dump.append(d.states[f], d.times[f], d.contact_stress[f]);
  }
  // The checkpoint knew of two frames: frames 2 and 3 are dropped, then frame 3 is written again.
  {
    gr::dem::H5mdDump dump(path, d.states.front(), true, 2, 0.0);
    EXPECT_EQ(dump.frames(), 2);
    dump.append(d.states[3], d.times[3], d.contact_stress[3]);
    dump.finish();
  }
  d.states.erase(d.states.begin() + 2);
  d.contact_stress.erase(d.contact_stress.begin() + 2);
  d.times.erase(d.times.begin() + 2);
  expect_frames_match(path, d);
}

}  // namespace
