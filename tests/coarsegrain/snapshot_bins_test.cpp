// coarsegrain/snapshot_bins: a bin's mean on hand-made rows (plain and
// phi-weighted components, the within-bin variance), the open bin, a series
// closed early, the start of an average, and the series' round trip through a
// fields file with an open bin (what a checkpoint continues).
#include "coarsegrain/snapshot_bins.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "coarsegrain/fields_file.hpp"
#include "common/hdf5_file.hpp"

namespace {

using namespace gr::coarsegrain;
namespace fs = std::filesystem;

// One point of three components: weight-like (plain), phi, v (weighted), and
// the variance of v in component 3.
BinRule rule() {
  BinRule r;
  r.components = 4;
  r.phi = 1;
  r.weighted = 1u << 2;
  r.variance_of = 2;
  r.variance_into = 3;
  return r;
}

SnapshotBins empty(std::size_t bin_length) {
  SnapshotBins b;
  b.row_size = 4;
  b.bin_length = bin_length;
  return b;
}

TEST(SnapshotBins, ABinHoldsPlainAndWeightedMeansAndTheWithinBinVariance) {
  SnapshotBins b = empty(3);
  add_snapshot_row(b, rule(), {1.0, 0.5, 2.0, 0.0});
  add_snapshot_row(b, rule(), {2.0, 0.25, 8.0, 0.0});
  EXPECT_EQ(b.bins(), 0u);
  EXPECT_EQ(b.pending_rows(), 2u);
  add_snapshot_row(b, rule(), {6.0, 0.25, 4.0, 0.0});
  ASSERT_EQ(b.bins(), 1u);
  EXPECT_EQ(b.pending_rows(), 0u);
  EXPECT_EQ(b.counts[0], 3u);
  EXPECT_DOUBLE_EQ(b.means[0], 3.0);                      // plain mean
  EXPECT_DOUBLE_EQ(b.means[1], 1.0 / 3.0);                // phi, plain
  const double v = (0.5 * 2 + 0.25 * 8 + 0.25 * 4) / 1.0;  // sum phi v / sum phi = 4
  EXPECT_DOUBLE_EQ(b.means[2], v);
  const double var = (0.5 * 4 + 0.25 * 16 + 0.25 * 0) / 1.0;  // sum phi (v - 4)^2 / sum phi = 6
  EXPECT_DOUBLE_EQ(b.means[3], var);
}

TEST(SnapshotBins, OneSnapshotPerBinIsTheSnapshotItself) {
  SnapshotBins b = empty(1);
  const std::vector<double> row = {0.1, 0.3, 0.7, 0.0};
  add_snapshot_row(b, rule(), row);
  EXPECT_EQ(b.means, row);  // bit for bit: not (phi v) / phi
}

TEST(SnapshotBins, AnEmptyPointHasNoWeightedMeanAndNoVariance) {
  SnapshotBins b = empty(2);
  add_snapshot_row(b, rule(), {0.0, 0.0, 0.0, 0.0});
  add_snapshot_row(b, rule(), {0.0, 0.0, 0.0, 0.0});
  EXPECT_EQ(b.means[2], 0.0);
  EXPECT_EQ(b.means[3], 0.0);
}

TEST(SnapshotBins, TheOpenBinClosesEarlyForAveragesAndASeriesClosedEarlyCannotGrow) {
  SnapshotBins b = empty(4);
  for (int t = 0; t < 6; ++t) add_snapshot_row(b, rule(), {double(t), 1.0, double(t), 0.0});
  ASSERT_EQ(b.bins(), 1u);
  ASSERT_EQ(b.pending_rows(), 2u);
  SnapshotBins c = closed_bins(b, rule());
  ASSERT_EQ(c.bins(), 2u);
  EXPECT_EQ(c.counts[1], 2u);
  EXPECT_DOUBLE_EQ(c.means[4], 4.5);
  EXPECT_DOUBLE_EQ(c.means[7], 0.25);  // variance of {4, 5}
  EXPECT_THROW(add_snapshot_row(c, rule(), {0.0, 1.0, 0.0, 0.0}), std::logic_error);
  EXPECT_THROW(add_snapshot_row(b, rule(), {0.0}), std::logic_error);
}

TEST(SnapshotBins, AnAverageStartsWithTheFirstBinAtOrAfterItsStart) {
  SnapshotBins b = empty(5);
  for (int t = 0; t < 23; ++t) add_snapshot_row(b, rule(), {0.0, 1.0, 0.0, 0.0});
  const SnapshotBins c = closed_bins(b, rule());  // bins of 5, 5, 5, 5, 3
  EXPECT_EQ(bins_from(c, 0).first_bin, 0u);
  EXPECT_EQ(bins_from(c, 1).first_snapshot, 5u);
  EXPECT_EQ(bins_from(c, 10).first_bin, 2u);
  EXPECT_EQ(bins_from(c, 22).first_bin, 3u);  // two bins are kept
  EXPECT_EQ(bin_weights(c), (std::vector<double>{5, 5, 5, 5, 3}));
  EXPECT_THROW(bins_from(empty(5), 0), std::invalid_argument);
  EXPECT_EQ(bin_length_for(3600, 100), 36u);
  EXPECT_EQ(bin_length_for(3601, 100), 37u);
  EXPECT_EQ(bin_length_for(50, 100), 1u);
}

TEST(SnapshotBins, APlanarSeriesWithAnOpenBinSurvivesAFieldsFile) {
  PlanarSeries s;
  s.grid.count = 3;
  s.dimension = 2;
  s.area = 8;
  s.bins.row_size = 3 * kPlanarComponents;
  s.bins.bin_length = 4;
  for (int t = 0; t < 6; ++t) {
    std::vector<double> row(s.bins.row_size, 0.0);
    for (std::size_t k = 0; k < 3; ++k) {
      row[k * kPlanarComponents + kPhi] = 0.5 + 0.01 * t;
      row[k * kPlanarComponents + kVx] = 0.1 * t + static_cast<double>(k);
      row[k * kPlanarComponents + kSxz] = 0.2;
    }
    add_planar_row(s, 1.0 + t, row);
  }
  const fs::path path = fs::temp_directory_path() / ("gr-bins-test-" + std::to_string(::getpid()) + ".h5");
  {
    gr::h5::File f(path.string(), gr::h5::Mode::Truncate);
    write_planar_series(f.id(), "g", s);
  }
  PlanarSeries r;
  {
    gr::h5::File f(path.string(), gr::h5::Mode::ReadOnly);
    r = read_planar_series(f.id(), "g");
  }
  fs::remove(path);
  EXPECT_EQ(r.time, s.time);
  EXPECT_EQ(r.indicators, s.indicators);
  EXPECT_EQ(r.bins.bin_length, 4u);
  EXPECT_EQ(r.bins.counts, s.bins.counts);
  EXPECT_EQ(r.bins.means, s.bins.means);
  EXPECT_EQ(r.bins.pending, s.bins.pending);
  // And it goes on as the original does: the seventh and eighth rows close the bin.
  for (PlanarSeries* x : {&s, &r})
    for (int t = 6; t < 8; ++t) add_planar_row(*x, 1.0 + t, std::vector<double>(s.bins.row_size, 0.25));
  EXPECT_EQ(r.bins.means, s.bins.means);
  EXPECT_EQ(r.bins.bins(), 2u);
}

}  // namespace
