#pragma once
// Finite-volume discretisation, in flux form, of
//     -d/dy(eta dv/dy) - d/dz(eta dv/dz) = f
// on the dual cells of the velocity nodes (staggered: eta lives at the cell
// centres, where the paper keeps the stress). Each face flux uses the
// viscosities of the two cells the face crosses, weighted by the lengths it
// runs in each, so the matrix is symmetric and, for eta > 0, positive definite;
// the scheme is conservative and second order for smooth eta, and with one
// unknown per node it has no checkerboard mode. The free-surface row gets half
// cells and no flux through z = H (traction-free).
#include <vector>

#include "continuum/chute_grid.hpp"
#include "continuum/spd_solver.hpp"

namespace gr::continuum {

class CrossSectionOperator {
 public:
  explicit CrossSectionOperator(const ChuteGrid& grid);
  const ChuteGrid& grid() const { return grid_; }
  const SparsePattern& pattern() const { return pattern_; }
  // The matrix (lower triangle, on pattern()) for the cell viscosities eta[cell(j, k)].
  SpdMatrix matrix(const std::vector<double>& eta) const;
  // Right-hand side for a uniform body force per volume f.
  std::vector<double> rhs(double f) const;
  // The node field (walls 0) of an unknown vector.
  std::vector<double> to_nodes(const std::vector<double>& u) const;

 private:
  ChuteGrid grid_;
  SparsePattern pattern_;
};


}  // namespace gr::continuum
