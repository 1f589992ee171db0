#include "continuum/cross_section_operator.hpp"

#include "continuum/grid_ordering.hpp"

namespace gr::continuum {

CrossSectionOperator::CrossSectionOperator(const ChuteGrid& g) : grid_(g) {
  // The lower triangle: each unknown with itself, its north and east neighbours.
  std::vector<Eigen::Triplet<double, int>> entries;
  entries.reserve(3 * g.unknowns());
  for (std::size_t j = 1; j + 1 < g.ny; ++j) {
    for (std::size_t k = 1; k < g.nz; ++k) {
      const int c = static_cast<int>(g.unknown(j, k));
      entries.emplace_back(c, c, 0.0);
      if (k + 1 < g.nz) entries.emplace_back(c + 1, c, 0.0);
      if (j + 2 < g.ny) entries.emplace_back(static_cast<int>(g.unknown(j + 1, k)), c, 0.0);
    }
  }
  const auto n = static_cast<Eigen::Index>(g.unknowns());
  pattern_.lower.resize(n, n);
  pattern_.lower.setFromTriplets(entries.begin(), entries.end());
  if (g.unknowns() >= kNestedDissectionMinUnknowns) pattern_.ordering = nested_dissection_order(g.ny - 2, g.nz - 1);
}

SpdMatrix CrossSectionOperator::matrix(const std::vector<double>& eta) const {
  const ChuteGrid& g = grid_;
  const double hy = g.hy(), hz = g.hz();
  // Each entry written once into the fixed pattern (coeffRef finds it).
  SpdMatrix A = pattern_.lower;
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
      const int c = static_cast<int>(g.unknown(j, k));
      A.coeffRef(c, c) = te + tw + ts + tn;
      if (!top) A.coeffRef(c + 1, c) = -tn;
      if (j + 2 < g.ny) A.coeffRef(static_cast<int>(g.unknown(j + 1, k)), c) = -te;
    }
  }
  return A;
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
