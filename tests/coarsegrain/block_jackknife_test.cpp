// coarsegrain/block_jackknife (docs/coarse-graining.md, "Errors"): the
// leave-one-block-out error against hand computations, and the textbook
// identity that the jackknife error of a mean with one snapshot per block is
// the standard error s / sqrt(n).
#include "coarsegrain/block_jackknife.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using gr::coarsegrain::block_jackknife;
using gr::coarsegrain::DeriveFn;
using gr::coarsegrain::row_mean;

// The mean itself, as one field of `stride` points.
const DeriveFn kIdentity = [](const std::vector<double>& m) { return std::vector<std::vector<double>>{m}; };

TEST(BlockJackknife, RowMeanSkipsTheLeftOutBlock) {
  // Two columns, four snapshots.
  const std::vector<double> v = {1, 10, 2, 20, 3, 30, 5, 50};
  EXPECT_EQ(row_mean(v, 2, 0, 4), (std::vector<double>{11.0 / 4, 110.0 / 4}));
  EXPECT_EQ(row_mean(v, 2, 1, 4), (std::vector<double>{10.0 / 3, 100.0 / 3}));
  EXPECT_EQ(row_mean(v, 2, 0, 4, 1, 3), (std::vector<double>{3.0, 30.0}));  // snapshots 0 and 3
}

TEST(BlockJackknife, TwoBlocksOfAMeanGiveHalfTheDifferenceOfTheBlockMeans) {
  // Blocks {1, 2} and {3, 5}: leaving one out leaves the other's mean, 4 and
  // 1.5; their average 2.75, sum of squares 2 (1.25)^2, error
  // sqrt(1/2 * 2 * 1.5625) = 1.25.
  const std::vector<double> v = {1, 2, 3, 5};
  const auto r = block_jackknife(v, 1, 0, 4, 2, kIdentity);
  EXPECT_EQ(r.mean, (std::vector<double>{2.75}));
  EXPECT_EQ(r.value[0][0], 2.75);
  EXPECT_EQ(r.error[0][0], 1.25);
}

TEST(BlockJackknife, OneSnapshotPerBlockGivesTheStandardErrorOfTheMean) {
  const std::vector<double> v = {0.5, 2.0, -1.0, 4.0, 3.5, 1.0};
  const auto n = static_cast<double>(v.size());
  double mean = 0, ss = 0;
  for (double x : v) mean += x / n;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double standard_error = std::sqrt(ss / (n - 1) / n);
  const auto r = block_jackknife(v, 1, 0, v.size(), v.size(), kIdentity);
  EXPECT_NEAR(r.error[0][0], standard_error, 1e-15);
}

TEST(BlockJackknife, ARatioIsRecomputedFromEachLeftOutMean) {
  // Columns (a, b), derived a / b. Snapshots 0 and 1 come before `first` and
  // are ignored. Used: (2, 1), (4, 1), (6, 2), (3, 3) in two blocks:
  //   all: a 15/4, b 7/4, ratio 15/7
  //   without block 0: (9/2) / (5/2) = 9/5; without block 1: 3 / 1 = 3
  //   error = sqrt(1/2 * 2 * (3 - 9/5)^2 / 4) = (3 - 9/5) / 2 = 0.6
  const std::vector<double> v = {100, 1, -7, 1, 2, 1, 4, 1, 6, 2, 3, 3};
  const DeriveFn ratio = [](const std::vector<double>& m) {
    return std::vector<std::vector<double>>{{m[0] / m[1]}, {m[0], m[1]}};
  };
  const auto r = block_jackknife(v, 2, 2, 6, 2, ratio);
  EXPECT_DOUBLE_EQ(r.value[0][0], 15.0 / 7.0);
  EXPECT_NEAR(r.error[0][0], 0.6, 1e-15);
  // A field of two points: the means' own errors, half the block differences.
  EXPECT_DOUBLE_EQ(r.error[1][0], (9.0 / 2 - 3.0) / 2);
  EXPECT_DOUBLE_EQ(r.error[1][1], (5.0 / 2 - 1.0) / 2);
}

TEST(BlockJackknife, BlocksAreClampedToAtLeastTwoAndAtMostTheSnapshots) {
  const std::vector<double> v = {1, 2, 3, 5};
  // One block asked: two used (the case above).
  EXPECT_EQ(block_jackknife(v, 1, 0, 4, 1, kIdentity).error[0][0], 1.25);
  // More blocks than snapshots: one snapshot each.
  const auto four = block_jackknife(v, 1, 0, 4, 4, kIdentity);
  EXPECT_EQ(block_jackknife(v, 1, 0, 4, 40, kIdentity).error[0][0], four.error[0][0]);
}

TEST(BlockJackknife, AConstantSeriesHasNoError) {
  const std::vector<double> v(12, 0.375);
  const auto r = block_jackknife(v, 1, 0, 12, 3, kIdentity);
  EXPECT_EQ(r.error[0][0], 0.0);
}

}  // namespace
