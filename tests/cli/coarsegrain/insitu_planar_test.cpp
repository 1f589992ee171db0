// dem/apps/insitu_planar.cpp: the in-situ planar coarse-grainer keeps its
// snapshot series in every checkpoint, so a run stopped by --max-steps and
// continued with --restart (here in four pieces, two of them ending inside
// the production phase, and on two threads) writes exactly the fields of a
// straight run: the /fields/planar series and every profile bitwise equal
// (docs/dem-model.md, determinism contract: "coarse-grained fields" included).
#include <gtest/gtest.h>

#include "cli_support.hpp"

namespace {

using namespace gr::testing;
using namespace gr::testing::cg;

TEST(InSituPlanar, FieldsAreBitwiseTheSameAfterMaxStepsChunksAndRestarts) {
  ScratchDir dir("insitu-restart");
  // Compaction 8 t0 = 6166 steps, then 20 outputs every 100 steps.
  const std::string c = write_case(dir, "restart.ini",
                                   case_2d("simple_shear", "P_wall_over_P0 = 1\nV_wall_over_V0 = 0.2\n", 100, 20,
                                           "checkpoint_every = 1000\n[prepare]\ncompaction_time = 8\n"));
  const auto straight = dem_run(dir, c, "s");
  ASSERT_EQ(straight.exit_code, 0) << straight.err;

  // Chunks end at steps 3000 (compaction), 6500 and 7250 (production: after
  // outputs 3 and 10), then the rest.
  const std::vector<std::pair<std::vector<std::string>, std::string>> chunks = {
      {{"--max-steps", "3000"}, "1"},
      {{"--max-steps", "3500", "--restart"}, "2"},
      {{"--max-steps", "750", "--restart"}, "1"},
      {{"--restart"}, "2"}};
  ProcessResult last;
  for (const auto& [more, threads] : chunks) {
    last = dem_run(dir, c, "c", more, threads);
    ASSERT_EQ(last.exit_code, 0) << last.err;
  }
  EXPECT_EQ(field(last.out, "resumed"), "from step 7250");
  EXPECT_EQ(field(last.out, "fingerprint"), field(straight.out, "fingerprint"));

  const PlanarGroup s = read_planar_group((dir / "s.run.h5").string(), "fields/planar");
  const PlanarGroup k = read_planar_group((dir / "c.run.h5").string(), "fields/planar");
  ASSERT_EQ(s.series_dims.size(), 3u);
  EXPECT_EQ(s.series_dims[0], 20u);  // every output is a snapshot, none twice
  EXPECT_EQ(k.series_dims, s.series_dims);
  EXPECT_EQ(k.series_time, s.series_time);
  EXPECT_EQ(k.series_values, s.series_values);  // bitwise: operator== on doubles
  EXPECT_EQ(k.cut, s.cut);
  EXPECT_EQ(k.start, s.start);
  for (const auto& [name, values] : s.profiles) EXPECT_EQ(k.profiles.at(name), values) << name;
}

}  // namespace
