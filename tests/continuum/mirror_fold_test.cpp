// The mirror fold of the chute's Newton steps (continuum/mirror_fold.hpp):
// the folded matrix is P^T H P and the folded vectors P^T g and P d, against
// dense products on small grids with and without a centre row; Newton with
// the fold gives the flow without it, mirror-symmetric; a law that differs
// between mirror cells is not folded.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "continuum/chute_energy.hpp"
#include "continuum/chute_flow.hpp"
#include "continuum/mirror_fold.hpp"
#include "continuum/relative_l2.hpp"

namespace {

using namespace gr::continuum;
using Dense = std::vector<std::vector<double>>;

// The full symmetric matrix of a lower triangle.
Dense dense_of(const SpdMatrix& L) {
  const auto n = static_cast<std::size_t>(L.rows());
  Dense A(n, std::vector<double>(n, 0.0));
  for (Eigen::Index c = 0; c < L.outerSize(); ++c)
    for (SpdMatrix::InnerIterator e(L, c); e; ++e) {
      const auto r = static_cast<std::size_t>(e.row()), cc = static_cast<std::size_t>(c);
      A[r][cc] = A[cc][r] = e.value();
    }
  return A;
}

// P: column h has a one at each full unknown whose fold is h (found from
// unfold_vector of the unit vector e_h, so the test does not restate the map).
Dense fold_matrix_P(const MirrorFold& f, std::size_t n) {
  Dense P(n, std::vector<double>(f.half_unknowns(), 0.0));
  for (std::size_t h = 0; h < f.half_unknowns(); ++h) {
    std::vector<double> e(f.half_unknowns(), 0.0);
    e[h] = 1.0;
    const std::vector<double> col = f.unfold_vector(e);
    for (std::size_t i = 0; i < n; ++i) P[i][h] = col[i];
  }
  return P;
}

ChuteProblem small_chute(std::size_t ny, std::size_t nz) {
  ChuteProblem p;
  p.grid = ChuteGrid(ny, nz, 20.0, 20.0);
  return p;
}

ViscosityLaw granular() { return local_law(gr::fit::builtin_rheology("3d-mup0.4")); }

TEST(MirrorFold, FoldedMatrixAndVectorsAreTheDenseProducts) {
  for (std::size_t ny : {7u, 8u}) {  // an odd count of unknown rows (a centre row) and an even one
    const ChuteProblem p = small_chute(ny, 5);
    const ChuteEnergy energy(p.grid, granular(), cell_pressure(p), body_force(p), 1e-10);
    const std::size_t n = energy.unknowns();
    // Any values on the pattern: P^T H P is an identity of the linear algebra,
    // whether or not H is mirror-symmetric.
    SpdMatrix h = energy.hessian_pattern().lower;
    for (Eigen::Index e = 0; e < h.nonZeros(); ++e) h.valuePtr()[e] = 1.0 + 0.37 * std::sin(1.3 * static_cast<double>(e));
    const MirrorFold fold(p.grid, energy.hessian_pattern());
    EXPECT_EQ(fold.half_unknowns(), ((ny - 1) / 2) * (p.grid.nz - 1));
    const Dense H = dense_of(h);
    const Dense Hh = dense_of(fold.fold_matrix(h));
    const Dense P = fold_matrix_P(fold, n);
    const std::size_t m = fold.half_unknowns();
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = 0; b < m; ++b) {
        double ref = 0;
        for (std::size_t i = 0; i < n; ++i)
          for (std::size_t j = 0; j < n; ++j) ref += P[i][a] * H[i][j] * P[j][b];
        EXPECT_NEAR(Hh[a][b], ref, 1e-12 * (1 + std::fabs(ref))) << "ny " << ny << " (" << a << ", " << b << ")";
      }
    std::vector<double> g(n);
    for (std::size_t i = 0; i < n; ++i) g[i] = std::cos(0.9 * static_cast<double>(i));
    const std::vector<double> gh = fold.fold_vector(g);
    for (std::size_t a = 0; a < m; ++a) {
      double ref = 0;
      for (std::size_t i = 0; i < n; ++i) ref += P[i][a] * g[i];
      EXPECT_NEAR(gh[a], ref, 1e-14) << "ny " << ny << " P^T g at " << a;
    }
    // Every unknown has exactly one fold, and the mirror map is an involution.
    for (std::size_t i = 0; i < n; ++i) {
      double ones = 0;
      for (std::size_t a = 0; a < m; ++a) ones += P[i][a];
      EXPECT_EQ(ones, 1.0) << "unknown " << i;
      EXPECT_EQ(fold.mirror(fold.mirror(i)), i);
    }
  }
}

TEST(MirrorFold, NewtonGivesTheSameFlowAsWithoutTheFoldAndAMirrorSymmetricOne) {
  for (std::size_t ny : {41u, 40u}) {
    const ChuteProblem p = small_chute(ny, 50);
    SolverOptions with, without;
    without.mirror_symmetry = false;
    const ChuteSolution a = solve_chute(p, granular(), with);
    const ChuteSolution b = solve_chute(p, granular(), without);
    ASSERT_TRUE(a.converged);
    ASSERT_TRUE(b.converged);
    EXPECT_TRUE(a.mirror_folded);
    EXPECT_FALSE(b.mirror_folded);
    // Both stop at tolerance 1e-8 from the same start; their flows agree far
    // below it (measured: 1.6e-16 on 41 x 50).
    EXPECT_LT(relative_l2_error(a.v, b.v), 1e-10) << "ny " << ny;
    EXPECT_EQ(a.history.size(), b.history.size()) << "ny " << ny;
    for (std::size_t j = 0; j < p.grid.ny; ++j)
      for (std::size_t k = 0; k < p.grid.nz; ++k)
        EXPECT_EQ(a.v[p.grid.node(j, k)], a.v[p.grid.node(p.grid.ny - 1 - j, k)]) << "ny " << ny << " node " << j << ", " << k;
  }
}

TEST(MirrorFold, ALawThatDiffersBetweenMirrorCellsIsNotFolded) {
  const ChuteProblem p = small_chute(41, 50);
  const gr::fit::Rheology r = gr::fit::builtin_rheology("3d-mup0.4");
  std::vector<double> symmetric(p.grid.cells()), lopsided(p.grid.cells());
  for (std::size_t j = 0; j < p.grid.cells_y(); ++j)
    for (std::size_t k = 0; k < p.grid.cells_z(); ++k) {
      const double depth = std::exp(3.0 * p.grid.z(k) / p.grid.H);
      symmetric[p.grid.cell(j, k)] = 1e-3 * depth;
      lopsided[p.grid.cell(j, k)] = 1e-3 * depth * (1.0 + 0.5 * p.grid.y(j) / p.grid.W);
    }
  const ChuteEnergy sym(p.grid, theta_law(r, symmetric), cell_pressure(p), body_force(p), 1e-10);
  const ChuteEnergy lop(p.grid, theta_law(r, lopsided), cell_pressure(p), body_force(p), 1e-10);
  EXPECT_TRUE(mirror_symmetric_law(sym));
  EXPECT_FALSE(mirror_symmetric_law(lop));
  const ChuteSolution s = solve_chute(p, theta_law(r, lopsided), SolverOptions{});
  EXPECT_TRUE(s.converged);
  EXPECT_FALSE(s.mirror_folded);
}

}  // namespace
