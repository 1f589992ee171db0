#include "continuum/mirror_fold.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "continuum/grid_ordering.hpp"

namespace gr::continuum {

MirrorFold::MirrorFold(const ChuteGrid& g, const SparsePattern& full)
    : rows_(g.ny - 2), cols_(g.nz - 1), half_rows_((g.ny - 1) / 2) {
  if (full.n != rows_ * cols_) throw std::invalid_argument("MirrorFold: the pattern is not the grid's");
  half_.n = half_rows_ * cols_;
  // The folded entries, column by column (lower triangle: row >= column).
  std::vector<std::vector<int>> rows_of(half_.n);
  auto folded = [&](std::size_t r, std::size_t c) {
    const std::size_t a = half_of(r), b = half_of(c);
    return std::pair<std::size_t, std::size_t>{std::max(a, b), std::min(a, b)};
  };
  for (std::size_t c = 0; c < full.n; ++c)
    for (int e = full.col_start[c]; e < full.col_start[c + 1]; ++e) {
      const auto [row, col] = folded(static_cast<std::size_t>(full.row_index[e]), c);
      rows_of[col].push_back(static_cast<int>(row));
    }
  half_.col_start.assign(half_.n + 1, 0);
  for (std::size_t c = 0; c < half_.n; ++c) {
    auto& r = rows_of[c];
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    half_.row_index.insert(half_.row_index.end(), r.begin(), r.end());  // sorted: the diagonal first
    half_.col_start[c + 1] = static_cast<int>(half_.row_index.size());
  }
  entry_of_.resize(full.row_index.size());
  weight_.resize(full.row_index.size());
  for (std::size_t c = 0; c < full.n; ++c)
    for (int e = full.col_start[c]; e < full.col_start[c + 1]; ++e) {
      const auto r = static_cast<std::size_t>(full.row_index[e]);
      const auto [row, col] = folded(r, c);
      const auto begin = half_.row_index.begin() + half_.col_start[col];
      const auto end = half_.row_index.begin() + half_.col_start[col + 1];
      entry_of_[e] = static_cast<int>(std::lower_bound(begin, end, static_cast<int>(row)) - half_.row_index.begin());
      weight_[e] = (r != c && row == col) ? 2.0 : 1.0;
    }
  if (!full.ordering.empty() && half_.n >= kNestedDissectionMinUnknowns)
    half_.ordering = nested_dissection_order(half_rows_, cols_);
}

std::size_t MirrorFold::mirror(std::size_t i) const {
  const std::size_t r = i / cols_, c = i % cols_;
  return (rows_ - 1 - r) * cols_ + c;
}

std::size_t MirrorFold::half_of(std::size_t i) const {
  const std::size_t r = i / cols_, c = i % cols_;
  return std::min(r, rows_ - 1 - r) * cols_ + c;
}

std::vector<double> MirrorFold::fold_matrix(const std::vector<double>& full_values) const {
  if (full_values.size() != entry_of_.size()) throw std::invalid_argument("MirrorFold: values of another pattern");
  std::vector<double> h(half_.row_index.size(), 0.0);
  for (std::size_t e = 0; e < entry_of_.size(); ++e) h[static_cast<std::size_t>(entry_of_[e])] += weight_[e] * full_values[e];
  return h;
}

std::vector<double> MirrorFold::fold_vector(const std::vector<double>& g) const {
  std::vector<double> h(half_.n, 0.0);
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
