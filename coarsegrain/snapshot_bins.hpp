#pragma once
// A time series of coarse-grained snapshots kept as bins of consecutive
// snapshots (docs/coarse-graining.md, "Snapshot bins"). Every average the
// fields take is linear in the phi-weighted rows, so a bin's weighted mean and
// its snapshot count carry everything the time averages and the block
// jackknife need; the one nonlinear statistic, the variance over snapshots of
// a plane's velocity, is carried by the within-bin variance. A run at the
// paper's N_out = 3600 then stores a few hundred rows instead of 3600, and its
// checkpoints stay small. A bin of one snapshot is that snapshot, bit for bit.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gr::coarsegrain {

// How the components of one point combine over the snapshots of a bin.
struct BinRule {
  std::size_t components = 0;    // per point
  std::size_t phi = 0;           // the packing fraction: the weight of the weighted components
  std::uint64_t weighted = 0;    // bit c set: component c is averaged phi-weighted, sum phi c / sum phi
  // Optional: component `variance_into` of a bin holds the phi-weighted
  // variance of component `variance_of` over the bin's snapshots (a snapshot's
  // own value of it is 0).
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t variance_of = kNone, variance_into = kNone;
  bool is_weighted(std::size_t c) const { return c < 64 && ((weighted >> c) & 1u) != 0; }
};

struct SnapshotBins {
  std::size_t row_size = 0;           // points x components of one row
  std::size_t bin_length = 1;         // snapshots per full bin
  std::vector<double> means;          // [bin][row]: the closed bins
  std::vector<std::uint32_t> counts;  // snapshots in each closed bin (bin_length, the last one perhaps fewer)
  std::vector<double> pending;        // the raw rows of the open bin (fewer than bin_length)
  std::size_t bins() const { return counts.size(); }
  std::size_t pending_rows() const { return row_size ? pending.size() / row_size : 0; }
};

// The bin length that keeps at most `max_bins` bins for `snapshots` outputs.
std::size_t bin_length_for(std::size_t snapshots, std::size_t max_bins);

// Appends one snapshot's row; the open bin closes when it holds bin_length
// rows. Refuses (std::logic_error) a series whose last bin was closed early.
void add_snapshot_row(SnapshotBins& bins, const BinRule& rule, const std::vector<double>& row);

// The bins the averages use: the closed ones, and the open one closed early.
SnapshotBins closed_bins(const SnapshotBins& bins, const BinRule& rule);
// How many bins closed_bins would give, without closing (or copying) anything.
inline std::size_t closed_bin_count(const SnapshotBins& bins) {
  return bins.bins() + (bins.pending.empty() ? 0 : 1);
}

// The part of a (closed) series an average starting at snapshot `start`
// uses: from the first bin that begins there or later, keeping at least two
// bins (throws std::invalid_argument when the series has fewer).
struct BinSpan {
  std::size_t first_bin = 0;
  std::size_t first_snapshot = 0;
};
BinSpan bins_from(const SnapshotBins& closed, std::size_t start);

// The snapshot counts as weights of the bins' means (block_jackknife.hpp).
std::vector<double> bin_weights(const SnapshotBins& closed);

}  // namespace gr::coarsegrain
