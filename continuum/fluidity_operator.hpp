#pragma once
// The screened Poisson operator of the nonlocal fluidity equation,
//     -div(grad g) + c g = c g_loc,
// discretised by finite volumes on the chute's cells (g lives where the
// viscosity does, at the cell centres), with zero flux dg/dn = 0 through every
// side of the section (docs/continuum.md, "Nonlocal fluidity": the side planes
// by symmetry, the floor and the free surface by choice). Each cell couples to
// its four neighbours by face length over centre distance; c >= 0 per cell
// multiplies the cell area. The matrix is symmetric and, for c > 0 in some
// cell, positive definite; second order for smooth g and c.
#include <vector>

#include "continuum/chute_grid.hpp"
#include "continuum/spd_solver.hpp"

namespace gr::continuum {

class FluidityOperator {
 public:
  explicit FluidityOperator(const ChuteGrid& grid);
  const ChuteGrid& grid() const { return grid_; }
  const SparsePattern& pattern() const { return pattern_; }
  // The matrix (lower triangle, on pattern()) for the reaction coefficients c[cell(j, k)].
  SpdMatrix matrix(const std::vector<double>& c) const;
  // (-div grad + c) g integrated over each cell: the matrix times g.
  std::vector<double> apply(const std::vector<double>& c, const std::vector<double>& g) const;
  // A source per unit area s[cell] integrated over each cell (cell area times s).
  std::vector<double> load(const std::vector<double>& s) const;

 private:
  ChuteGrid grid_;
  SparsePattern pattern_;
};

}  // namespace gr::continuum
