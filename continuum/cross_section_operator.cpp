#include "continuum/cross_section_operator.hpp"

#include "continuum/grid_ordering.hpp"

namespace gr::continuum {

CrossSectionOperator::CrossSectionOperator(const ChuteGrid& g) : grid_(g) {
  pattern_.n = g.unknowns();
  pattern_.col_start.assign(pattern_.n + 1, 0);
  for (std::size_t j = 1; j + 1 < g.ny; ++j) {
    for (std::size_t k = 1; k < g.nz; ++k) {
      const std::size_t c = g.unknown(j, k);
      pattern_.row_index.push_back(static_cast<int>(c));                       // diagonal
      if (k + 1 < g.nz) pattern_.row_index.push_back(static_cast<int>(c + 1));  // north neighbour
      if (j + 2 < g.ny) pattern_.row_index.push_back(static_cast<int>(g.unknown(j + 1, k)));  // east
      pattern_.col_start[c + 1] = static_cast<int>(pattern_.row_index.size());
    }
  }
  if (pattern_.n >= kNestedDissectionMinUnknowns) pattern_.ordering = nested_dissection_order(g.ny - 2, g.nz - 1);
}

std::vector<double> CrossSectionOperator::matrix(const std::vector<double>& eta) const {
  const ChuteGrid& g = grid_;
  const double hy = g.hy(), hz = g.hz();
  std::vector<double> values;
  values.reserve(pattern_.row_index.size());
  auto cell_eta = [&](std::size_t j, std::size_t k) { return eta[g.cell(j, k)]; };
  for (std::size_t j = 1; j + 1 < g.ny; ++j) {
    for (std::size_t k = 1; k < g.nz; ++k) {
      const bool top = k + 1 == g.nz;
      // Face transmissibilities: eta times face length over node distance.
      const double up_e = top ? 0.0 : cell_eta(j, k), up_w = top ? 0.0 : cell_eta(j - 1, k);
      const double te = (0.5 * hz * cell_eta(j, k - 1) + 0.5 * hz * up_e) / hy;
      const double tw = (0.5 * hz * cell_eta(j - 1, k - 1) + 0.5 * hz * up_w) / hy;
      const double ts = (0.5 * hy * cell_eta(j - 1, k - 1) + 0.5 * hy * cell_eta(j, k - 1)) / hz;
      const double tn = top ? 0.0 : (0.5 * hy * cell_eta(j - 1, k) + 0.5 * hy * cell_eta(j, k)) / hz;
      values.push_back(te + tw + ts + tn);
      if (!top) values.push_back(-tn);
      if (j + 2 < g.ny) values.push_back(-te);
    }
  }
  return values;
}

std::vector<double> CrossSectionOperator::rhs(double f) const {
  const ChuteGrid& g = grid_;
  std::vector<double> b(g.unknowns());
  for (std::size_t j = 1; j + 1 < g.ny; ++j)
    for (std::size_t k = 1; k < g.nz; ++k) b[g.unknown(j, k)] = f * g.hy() * g.hz() * (k + 1 == g.nz ? 0.5 : 1.0);
  return b;
}

std::vector<double> CrossSectionOperator::to_nodes(const std::vector<double>& u) const {
  const ChuteGrid& g = grid_;
  std::vector<double> v(g.nodes(), 0.0);
  for (std::size_t j = 1; j + 1 < g.ny; ++j)
    for (std::size_t k = 1; k < g.nz; ++k) v[g.node(j, k)] = u[g.unknown(j, k)];
  return v;
}

}  // namespace gr::continuum
