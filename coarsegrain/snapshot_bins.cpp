#include "coarsegrain/snapshot_bins.hpp"

#include <algorithm>
#include <stdexcept>

namespace gr::coarsegrain {
namespace {

// The bin of `n` raw rows: plain means, phi-weighted means, and the
// within-bin variance, each point on its own. One row is copied unchanged, so
// that a series of one-snapshot bins is the snapshot series itself.
std::vector<double> close_bin(const double* rows, std::size_t n, std::size_t row_size, const BinRule& rule) {
  std::vector<double> mean(rows, rows + row_size);
  if (n == 1) return mean;
  const std::size_t nc = rule.components, points = row_size / nc;
  const double count = static_cast<double>(n);
  for (std::size_t p = 0; p < points; ++p) {
    double* m = &mean[p * nc];
    double phi_sum = 0;
    for (std::size_t i = 0; i < n; ++i) phi_sum += rows[i * row_size + p * nc + rule.phi];
    for (std::size_t c = 0; c < nc; ++c) {
      double sum = 0;
      if (rule.is_weighted(c)) {
        for (std::size_t i = 0; i < n; ++i) {
          const double* r = &rows[i * row_size + p * nc];
          sum += r[rule.phi] * r[c];
        }
        m[c] = phi_sum > 0 ? sum / phi_sum : 0.0;
      } else {
        for (std::size_t i = 0; i < n; ++i) sum += rows[i * row_size + p * nc + c];
        m[c] = sum / count;
      }
    }
    if (rule.variance_into != BinRule::kNone) {
      // Two passes: the deviations from the bin's own mean, so that a fast
      // flow with small fluctuations keeps its digits.
      const double vbar = m[rule.variance_of];
      double ss = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double* r = &rows[i * row_size + p * nc];
        const double dv = r[rule.variance_of] - vbar;
        ss += r[rule.phi] * dv * dv;
      }
      m[rule.variance_into] = phi_sum > 0 ? ss / phi_sum : 0.0;
    }
  }
  return mean;
}

void append_bin(SnapshotBins& b, const std::vector<double>& mean, std::size_t n) {
  b.means.insert(b.means.end(), mean.begin(), mean.end());
  b.counts.push_back(static_cast<std::uint32_t>(n));
}

}  // namespace

std::size_t bin_length_for(std::size_t snapshots, std::size_t max_bins) {
  if (max_bins == 0) throw std::invalid_argument("bin_length_for: max_bins must be positive");
  return std::max<std::size_t>(1, (snapshots + max_bins - 1) / max_bins);
}

void add_snapshot_row(SnapshotBins& b, const BinRule& rule, const std::vector<double>& row) {
  if (row.size() != b.row_size) throw std::logic_error("add_snapshot_row: row of the wrong size");
  if (!b.counts.empty() && b.counts.back() != b.bin_length)
    throw std::logic_error("a series whose last bin was closed early (a finished series) cannot be extended");
  b.pending.insert(b.pending.end(), row.begin(), row.end());
  if (b.pending_rows() < b.bin_length) return;
  append_bin(b, close_bin(b.pending.data(), b.pending_rows(), b.row_size, rule), b.pending_rows());
  b.pending.clear();
}

SnapshotBins closed_bins(const SnapshotBins& b, const BinRule& rule) {
  SnapshotBins out = b;
  if (out.pending.empty()) return out;
  append_bin(out, close_bin(b.pending.data(), b.pending_rows(), b.row_size, rule), b.pending_rows());
  out.pending.clear();
  return out;
}

BinSpan bins_from(const SnapshotBins& b, std::size_t start) {
  if (b.bins() < 2) throw std::invalid_argument("coarse-graining needs at least two snapshot bins");
  std::vector<std::size_t> first(b.bins());
  std::size_t t = 0;
  for (std::size_t i = 0; i < b.bins(); ++i) {
    first[i] = t;
    t += b.counts[i];
  }
  std::size_t i = 0;
  while (i < b.bins() && first[i] < start) ++i;
  i = std::min(i, b.bins() - 2);
  return {i, first[i]};
}

std::vector<double> bin_weights(const SnapshotBins& b) {
  return std::vector<double>(b.counts.begin(), b.counts.end());
}

}  // namespace gr::coarsegrain
