#pragma once
// The chute section's mirror symmetry in the Newton solve. The section
// y in [0, W] has v = 0 on both sides and, for the local law (and any law
// whose viscosity at a cell equals that at the mirror cell), an energy that
// is unchanged by the reflection y -> W - y (the cell's shear rate is a sum
// of squared edge differences, which reflection permutes). The minimiser is
// then mirror-symmetric, and so is every Newton direction from a symmetric
// iterate: with R the reflection of the unknowns, H R = R H and R g = g give
// R d = d for d = -H^-1 g. Writing d = P d_h, P the (n x n_h) fold matrix
// that copies each unknown of the half section y <= W/2 to its mirror,
//     (P^T H P) d_h = -P^T g
// is the same step on about half the unknowns, an SPD system whose
// factorisation costs about a third of the full one's (nested dissection on
// a grid half as wide). Only the linear algebra is folded: the energy, its
// gradient, the line search and the stop still see the whole section, so a
// law that is not symmetric could never converge through the fold; such a
// law is not folded (mirror_symmetric_law).
#include <cstddef>
#include <vector>

#include "continuum/chute_energy.hpp"
#include "continuum/chute_grid.hpp"
#include "continuum/spd_solver.hpp"

namespace gr::continuum {

class MirrorFold {
 public:
  // grid: the section; full: the Hessian's lower-triangle pattern on its
  // unknowns (ChuteEnergy::hessian_pattern()).
  MirrorFold(const ChuteGrid& grid, const SparsePattern& full);

  // The pattern of P^T H P (lower triangle, with a nested-dissection order on
  // the half grid where the full pattern has one).
  const SparsePattern& half_pattern() const { return half_; }
  std::size_t half_unknowns() const { return static_cast<std::size_t>(half_.lower.rows()); }

  // P^T H P from H on the full pattern (its lower triangle).
  SpdMatrix fold_matrix(const SpdMatrix& full) const;
  // P^T g.
  std::vector<double> fold_vector(const std::vector<double>& g) const;
  // P d_h.
  std::vector<double> unfold_vector(const std::vector<double>& d_half) const;
  // u replaced by its mirror average (u + R u) / 2, so that the iterates stay
  // exactly symmetric under folded steps.
  void symmetrise(std::vector<double>& u) const;
  // Index of unknown i's mirror.
  std::size_t mirror(std::size_t i) const;

 private:
  std::size_t rows_, cols_;  // unknowns as rows (y) x cols (z), index row * cols + col
  std::size_t half_rows_;    // rows kept: ceil(rows / 2)
  std::size_t half_of(std::size_t i) const;
  SparsePattern half_;
  // Per entry of the full pattern: its entry in half_ and its weight (2 for an
  // off-diagonal entry between an unknown and its own mirror, which folds
  // onto the diagonal from both triangles; else 1).
  std::vector<int> entry_of_;
  std::vector<double> weight_;
};

// True when the energy's viscosity at every cell equals that at its mirror
// cell, to a relative 1e-12, at shear rates spanning the law's range: the
// condition under which the fold changes no answer beyond the solver's
// tolerance.
bool mirror_symmetric_law(const ChuteEnergy& energy);

}  // namespace gr::continuum
