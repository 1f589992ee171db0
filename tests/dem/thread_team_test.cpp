// The DEM's thread team (dem/thread_team.hpp): regions run every member once,
// see the caller's writes and publish their own, nest serially, and follow
// the thread count as it changes.
#include "dem/thread_team.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "dem/work_split.hpp"
#include "dem_test_support.hpp"

namespace gr::dem {
namespace {

TEST(ThreadTeam, EveryMemberRunsOnceOnItsOwnThread) {
  for (int threads : {1, 2, 3}) {
    test::OmpThreads scope(threads);
    std::vector<int> runs(static_cast<std::size_t>(threads), 0);
    std::vector<std::thread::id> ids(static_cast<std::size_t>(threads));
    std::size_t team = 0;
    for (int region = 0; region < 50; ++region) {
      run_in_team([&](const TeamMember& me) {
        ++runs[me.t];  // each member writes only its own slot
        ids[me.t] = std::this_thread::get_id();
        if (me.t == 0) team = me.nt;
      });
    }
    EXPECT_EQ(team, static_cast<std::size_t>(threads));
    for (int t = 0; t < threads; ++t) EXPECT_EQ(runs[t], 50) << "member " << t << " of " << threads;
    EXPECT_EQ(ids[0], std::this_thread::get_id()) << "member 0 is the caller";
    for (int a = 0; a < threads; ++a)
      for (int b = a + 1; b < threads; ++b) EXPECT_NE(ids[a], ids[b]);
  }
}

TEST(ThreadTeam, WritesBeforeAndInsideARegionAreVisibleAcrossItsEdges) {
  test::OmpThreads scope(2);
  std::vector<double> data(1000, 0.0);
  SpinBarrier read_all;
  for (int region = 1; region <= 200; ++region) {
    for (double& d : data) d = region;  // the caller's writes before the region
    std::vector<int> ok(2, 0);
    run_in_team([&](const TeamMember& me) {
      const ParticleBlock b = even_block(data.size(), me.t, me.nt);
      bool all = true;
      for (std::size_t k = 0; k < data.size(); ++k) all = all && data[k] == region;
      ok[me.t] = all;
      read_all.wait(me.nt);  // nobody overwrites what another still reads
      for (std::size_t k = b.begin; k < b.end; ++k) data[k] = -region;
    });
    ASSERT_EQ(ok[0] + ok[1], 2) << "region " << region;
    for (double d : data) ASSERT_EQ(d, -region) << "region " << region;  // every member's writes, after it
  }
}

TEST(ThreadTeam, ARegionInsideARegionRunsOnItsCallerAlone) {
  test::OmpThreads scope(2);
  std::atomic<int> inner_members{0};
  std::vector<std::size_t> inner_size(2, 0);
  run_in_team([&](const TeamMember& me) {
    run_in_team([&](const TeamMember& inner) {
      inner_members.fetch_add(1);
      inner_size[me.t] = inner.nt;
    });
  });
  EXPECT_EQ(inner_members.load(), 2);  // once per outer member
  EXPECT_EQ(inner_size[0], 1u);
  EXPECT_EQ(inner_size[1], 1u);
}

TEST(ThreadTeam, TheBarrierOrdersPhasesInsideARegion) {
  test::OmpThreads scope(2);
  SpinBarrier barrier;
  std::vector<long> value(2, 0), seen(2, 0);
  for (int region = 0; region < 100; ++region) {
    run_in_team([&](const TeamMember& me) {
      value[me.t] = region * 10 + static_cast<long>(me.t);
      barrier.wait(me.nt);
      seen[me.t] = value[1 - me.t];  // the other member's write before the barrier
    });
    EXPECT_EQ(seen[0], region * 10 + 1);
    EXPECT_EQ(seen[1], region * 10 + 0);
  }
}

TEST(WorkSplit, BlocksTileTheItemsInThreadOrder) {
  WorkSplit split;
  split.fix({1.0, 3.0, 0.5});
  std::size_t next = 0;
  for (std::size_t t = 0; t < 3; ++t) {
    const ParticleBlock b = split.block(1001, t);
    EXPECT_EQ(b.begin, next);
    next = b.end;
  }
  EXPECT_EQ(next, 1001u);
  EXPECT_NEAR(split.edge(1), 1.0 / 4.5, 1e-15);
  EXPECT_EQ(split.edge(3), 1.0);
}

TEST(WorkSplit, MovesHalfwayTowardsEqualFinishingTimes) {
  WorkSplit split;
  split.prepare(2);
  EXPECT_EQ(split.edge(1), 0.5);
  // Thread 1 took three times as long for the same share: equal times need
  // shares 3/4 and 1/4; the split moves halfway, to 5/8 and 3/8.
  split.add_busy(0, 1.0);
  split.add_busy(1, 3.0);
  split.rebalance();
  EXPECT_NEAR(split.edge(1), 0.625, 1e-12);
  // No time for one thread: nothing to learn from, no change.
  split.add_busy(0, 1.0);
  split.rebalance();
  EXPECT_NEAR(split.edge(1), 0.625, 1e-12);
  // Equal times keep the shares (thread 0's pending 1.0 counts too: 1.25
  // against 1.25).
  split.add_busy(0, 0.25);
  split.add_busy(1, 1.25);
  split.rebalance();
  EXPECT_NEAR(split.edge(1), 0.625, 1e-12);
}

TEST(WorkSplit, FixedSharesAreKeptAndBadOnesRefused) {
  WorkSplit split;
  split.fix({0.2, 0.8});
  split.prepare(2);
  split.add_busy(0, 5.0);
  split.add_busy(1, 1.0);
  split.rebalance();
  EXPECT_NEAR(split.edge(1), 0.2, 1e-15);
  split.prepare(3);  // another team size: even again
  EXPECT_NEAR(split.edge(1), 1.0 / 3.0, 1e-15);
  EXPECT_THROW(split.fix({1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(split.fix({}), std::invalid_argument);
}

}  // namespace
}  // namespace gr::dem
