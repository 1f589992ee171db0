#include "continuum/fluidity_operator.hpp"

#include <stdexcept>

namespace gr::continuum {

FluidityOperator::FluidityOperator(const ChuteGrid& g) : grid_(g) {
  const std::size_t cy = g.cells_y(), cz = g.cells_z();
  // The lower triangle: each cell with itself, the cell above and the one beside.
  std::vector<Eigen::Triplet<double, int>> entries;
  entries.reserve(3 * g.cells());
  for (std::size_t j = 0; j < cy; ++j)
    for (std::size_t k = 0; k < cz; ++k) {
      const int c = static_cast<int>(g.cell(j, k));
      entries.emplace_back(c, c, 0.0);
      if (k + 1 < cz) entries.emplace_back(static_cast<int>(g.cell(j, k + 1)), c, 0.0);
      if (j + 1 < cy) entries.emplace_back(static_cast<int>(g.cell(j + 1, k)), c, 0.0);
    }
  const auto n = static_cast<Eigen::Index>(g.cells());
  pattern_.lower.resize(n, n);
  pattern_.lower.setFromTriplets(entries.begin(), entries.end());
}

SpdMatrix FluidityOperator::matrix(const std::vector<double>& c) const {
  const ChuteGrid& g = grid_;
  if (c.size() != g.cells()) throw std::invalid_argument("FluidityOperator::matrix needs one c per cell");
  const std::size_t cy = g.cells_y(), cz = g.cells_z();
  const double ty = g.hz() / g.hy(), tz = g.hy() / g.hz(), area = g.hy() * g.hz();
  // Each entry written once into the fixed pattern (coeffRef finds it).
  SpdMatrix A = pattern_.lower;
  for (std::size_t j = 0; j < cy; ++j)
    for (std::size_t k = 0; k < cz; ++k) {
      const int i = static_cast<int>(g.cell(j, k));
      // No flux through the section's sides: a boundary face adds nothing.
      const double diag = c[g.cell(j, k)] * area + (j > 0 ? ty : 0) + (j + 1 < cy ? ty : 0) + (k > 0 ? tz : 0) +
                          (k + 1 < cz ? tz : 0);
      A.coeffRef(i, i) = diag;
      if (k + 1 < cz) A.coeffRef(static_cast<int>(g.cell(j, k + 1)), i) = -tz;
      if (j + 1 < cy) A.coeffRef(static_cast<int>(g.cell(j + 1, k)), i) = -ty;
    }
  return A;
}

std::vector<double> FluidityOperator::apply(const std::vector<double>& c, const std::vector<double>& gv) const {
  const ChuteGrid& g = grid_;
  if (c.size() != g.cells() || gv.size() != g.cells())
    throw std::invalid_argument("FluidityOperator::apply needs one c and one g per cell");
  const std::size_t cy = g.cells_y(), cz = g.cells_z();
  const double ty = g.hz() / g.hy(), tz = g.hy() / g.hz(), area = g.hy() * g.hz();
  std::vector<double> r(g.cells());
  for (std::size_t j = 0; j < cy; ++j)
    for (std::size_t k = 0; k < cz; ++k) {
      const std::size_t i = g.cell(j, k);
      double s = c[i] * area * gv[i];
      if (j > 0) s += ty * (gv[i] - gv[g.cell(j - 1, k)]);
      if (j + 1 < cy) s += ty * (gv[i] - gv[g.cell(j + 1, k)]);
      if (k > 0) s += tz * (gv[i] - gv[g.cell(j, k - 1)]);
      if (k + 1 < cz) s += tz * (gv[i] - gv[g.cell(j, k + 1)]);
      r[i] = s;
    }
  return r;
}

std::vector<double> FluidityOperator::load(const std::vector<double>& s) const {
  if (s.size() != grid_.cells()) throw std::invalid_argument("FluidityOperator::load needs one value per cell");
  std::vector<double> b(s.size());
  const double area = grid_.hy() * grid_.hz();
  for (std::size_t i = 0; i < s.size(); ++i) b[i] = s[i] * area;
  return b;
}

}  // namespace gr::continuum
