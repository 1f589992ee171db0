#include "continuum/mirror_fold.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "continuum/grid_ordering.hpp"

namespace gr::continuum {

MirrorFold::MirrorFold(const ChuteGrid& g, const SparsePattern& full)
    : rows_(g.ny - 2), cols_(g.nz - 1), half_rows_((g.ny - 1) / 2) {
  const SpdMatrix& L = full.lower;
  const auto n = static_cast<std::size_t>(L.rows());
  if (n != rows_ * cols_ || !L.isCompressed()) throw std::invalid_argument("MirrorFold: the pattern is not the grid's");
  const std::size_t nh = half_rows_ * cols_;
  const int* outer = L.outerIndexPtr();
  const int* inner = L.innerIndexPtr();
  // The folded entries (lower triangle: row >= column); the sum of duplicates
  // is irrelevant, only the pattern is kept.
  auto folded = [&](std::size_t r, std::size_t c) {
    const std::size_t a = half_of(r), b = half_of(c);
    return std::pair<int, int>{static_cast<int>(std::max(a, b)), static_cast<int>(std::min(a, b))};
  };
  std::vector<Eigen::Triplet<double, int>> entries;
  entries.reserve(static_cast<std::size_t>(L.nonZeros()));
  for (std::size_t c = 0; c < n; ++c)
    for (int e = outer[c]; e < outer[c + 1]; ++e) {
      const auto [row, col] = folded(static_cast<std::size_t>(inner[e]), c);
      entries.emplace_back(row, col, 0.0);
    }
  half_.lower = SpdMatrix(static_cast<int>(nh), static_cast<int>(nh));
  half_.lower.setFromTriplets(entries.begin(), entries.end());
  half_.lower.makeCompressed();  // rows sorted within each column: the diagonal first
  const int* h_outer = half_.lower.outerIndexPtr();
  const int* h_inner = half_.lower.innerIndexPtr();
  entry_of_.resize(static_cast<std::size_t>(L.nonZeros()));
  weight_.resize(entry_of_.size());
  for (std::size_t c = 0; c < n; ++c)
    for (int e = outer[c]; e < outer[c + 1]; ++e) {
      const auto r = static_cast<std::size_t>(inner[e]);
      const auto [row, col] = folded(r, c);
      const int* pos = std::lower_bound(h_inner + h_outer[col], h_inner + h_outer[col + 1], row);
      entry_of_[static_cast<std::size_t>(e)] = static_cast<int>(pos - h_inner);
      weight_[static_cast<std::size_t>(e)] = (r != c && row == col) ? 2.0 : 1.0;
    }
  if (!full.ordering.empty() && nh >= kNestedDissectionMinUnknowns) half_.ordering = nested_dissection_order(half_rows_, cols_);
}

std::size_t MirrorFold::mirror(std::size_t i) const {
  const std::size_t r = i / cols_, c = i % cols_;
  return (rows_ - 1 - r) * cols_ + c;
}

std::size_t MirrorFold::half_of(std::size_t i) const {
  const std::size_t r = i / cols_, c = i % cols_;
  return std::min(r, rows_ - 1 - r) * cols_ + c;
}

SpdMatrix MirrorFold::fold_matrix(const SpdMatrix& full) const {
  if (static_cast<std::size_t>(full.nonZeros()) != entry_of_.size())
    throw std::invalid_argument("MirrorFold: a matrix of another pattern");
  SpdMatrix h = half_.lower;
  double* out = h.valuePtr();
  std::fill(out, out + h.nonZeros(), 0.0);
  const double* in = full.valuePtr();
  for (std::size_t e = 0; e < entry_of_.size(); ++e) out[entry_of_[e]] += weight_[e] * in[e];
  return h;
}

std::vector<double> MirrorFold::fold_vector(const std::vector<double>& g) const {
  std::vector<double> h(half_unknowns(), 0.0);
  for (std::size_t i = 0; i < g.size(); ++i) h[half_of(i)] += g[i];
  return h;
}

std::vector<double> MirrorFold::unfold_vector(const std::vector<double>& d_half) const {
  std::vector<double> d(rows_ * cols_);
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = d_half[half_of(i)];
  return d;
}

void MirrorFold::symmetrise(std::vector<double>& u) const {
  for (std::size_t i = 0; i < u.size(); ++i) {
    const std::size_t m = mirror(i);
    if (m <= i) continue;
    const double mean = 0.5 * (u[i] + u[m]);
    u[i] = u[m] = mean;
  }
}

bool mirror_symmetric_law(const ChuteEnergy& energy) {
  const ChuteGrid& g = energy.grid();
  // From the rigid end of the regularisation window to fast flow.
  constexpr double kRates[] = {1e-9, 1e-7, 1e-5, 1e-3, 1e-1, 10.0};
  constexpr double kRelative = 1e-12;
  for (std::size_t j = 0; j < g.cells_y() / 2; ++j)
    for (std::size_t k = 0; k < g.cells_z(); ++k) {
      const std::size_t c = g.cell(j, k), m = g.cell(g.cells_y() - 1 - j, k);
      for (double rate : kRates) {
        const double a = energy.viscosity(c, rate), b = energy.viscosity(m, rate);
        if (!(std::fabs(a - b) <= kRelative * std::max(std::fabs(a), std::fabs(b)))) return false;
      }
    }
  return true;
}

}  // namespace gr::continuum
