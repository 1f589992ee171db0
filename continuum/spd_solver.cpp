#include "continuum/spd_solver.hpp"

#include <omp.h>

#include <Eigen/CholmodSupport>
#include <string>

namespace gr::continuum {
namespace {

using Permutation = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;

// P with P(i) the elimination position of unknown i (Eigen's convention:
// (P A P^T)(P(i), P(j)) = A(i, j)); ordering[k] is the unknown eliminated k-th.
Permutation elimination_permutation(const std::vector<int>& ordering, std::size_t n) {
  if (ordering.size() != n) throw std::invalid_argument("SpdSolver: the ordering needs one entry per unknown");
  Permutation p(static_cast<Eigen::Index>(n));
  std::vector<bool> seen(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    const int i = ordering[k];
    if (i < 0 || static_cast<std::size_t>(i) >= n || seen[static_cast<std::size_t>(i)])
      throw std::invalid_argument("SpdSolver: the ordering is not a permutation");
    seen[static_cast<std::size_t>(i)] = true;
    p.indices()[i] = static_cast<int>(k);
  }
  return p;
}

}  // namespace

// Eigen's analyzePattern calls cholmod_analyze, which takes no user
// permutation (cholmod_analyze_p does). So with an ordering the solver hands
// CHOLMOD the matrix already permuted, P A P^T, and asks for the natural
// ordering followed by the same weighted postorder of the elimination tree:
// CHOLMOD then factorises the same permuted matrix as with the ordering given
// (the same fill, supernodes and operations, the same bits). Each
// factorisation gathers A's values into P A P^T's pattern through a table
// made once; the right-hand side and the solution are permuted in O(n).
struct SpdSolver::Impl {
  Eigen::CholmodDecomposition<SpdMatrix, Eigen::Lower> cholmod;
  Eigen::Index n = 0, nonzeros = 0;
  Permutation P;
  SpdMatrix permuted;      // P A P^T's lower triangle, with an ordering
  std::vector<int> from;   // permuted.valuePtr()[e] = A.valuePtr()[from[e]]
  // A solve's right-hand side and solution in elimination order, kept so
  // that the solves allocate nothing beyond CHOLMOD's own.
  Eigen::VectorXd b_permuted, x_permuted;

  Impl() {
    cholmod_common& c = cholmod.cholmod();
    c.print = 0;
    // LL^T, not LDL^T: a simplicial LDL^T factorises indefinite matrices
    // without complaint, LL^T fails on the first non-positive pivot. (The
    // decomposition's default mode leaves CHOLMOD's choice between a
    // simplicial and a supernodal factor, as before: the small grids'
    // factors are simplicial.)
    c.final_ll = 1;
    // Coarser supernodes than CHOLMOD's defaults ({4, 16, 48} columns,
    // {0.8, 0.1, 0.05} of explicit zeros): larger dense blocks for the BLAS,
    // at a little more stored fill. Measured on the chute's 9-point Hessian
    // under nested dissection: 400 x 500 nodes 0.37 -> 0.22 s a
    // factorisation, 81 x 100 0.013 -> 0.007 s.
    c.nrelax[0] = 16;
    c.nrelax[1] = 64;
    c.nrelax[2] = 128;
    c.zrelax[0] = 0.8;
    c.zrelax[1] = 0.2;
    c.zrelax[2] = 0.1;
  }
  void check(const char* what) {
    if (cholmod.cholmod().status < CHOLMOD_OK) throw std::runtime_error(std::string("CHOLMOD: ") + what + " failed");
  }
};

SpdSolver::SpdSolver(const SparsePattern& p) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.n = p.lower.rows();
  m.nonzeros = p.lower.nonZeros();
  if (p.lower.cols() != m.n || !p.lower.isCompressed())
    throw std::invalid_argument("SpdSolver: the pattern must be square and compressed");
  // The pattern is analysed once; only numeric factorisations follow.
  if (p.ordering.empty()) {
    m.cholmod.analyzePattern(p.lower);
  } else {
    m.P = elimination_permutation(p.ordering, static_cast<std::size_t>(m.n));
    // The gather table: A's entries numbered, then permuted as values.
    SpdMatrix position = p.lower;
    for (Eigen::Index e = 0; e < m.nonzeros; ++e) position.valuePtr()[e] = static_cast<double>(e);
    m.permuted.resize(m.n, m.n);
    m.permuted.selfadjointView<Eigen::Lower>() = position.selfadjointView<Eigen::Lower>().twistedBy(m.P);
    // Rows sorted within each column (Eigen's storage-order conversion
    // sorts), as CHOLMOD is told they are.
    const SpdMatrix upper = m.permuted.transpose();
    m.permuted = upper.transpose();
    m.from.resize(static_cast<std::size_t>(m.nonzeros));
    for (Eigen::Index e = 0; e < m.nonzeros; ++e) m.from[e] = static_cast<int>(m.permuted.valuePtr()[e]);
    cholmod_common& c = m.cholmod.cholmod();
    c.nmethods = 1;
    c.method[0].ordering = CHOLMOD_NATURAL;
    c.postorder = 1;
    m.cholmod.analyzePattern(m.permuted);
  }
  m.check("analyze");
}

SpdSolver::~SpdSolver() = default;

void SpdSolver::factorize(const SpdMatrix& A) {
  Impl& m = *impl_;
  if (A.rows() != m.n || A.nonZeros() != m.nonzeros || !A.isCompressed())
    throw std::invalid_argument("SpdSolver::factorize: not the analysed pattern");
  const SpdMatrix* factored = &A;
  if (!m.from.empty()) {
    double* to = m.permuted.valuePtr();
    const double* values = A.valuePtr();
    for (std::size_t e = 0; e < m.from.size(); ++e) to[e] = values[m.from[e]];
    factored = &m.permuted;
  }
  {
    // CHOLMOD's supernodal factorisation runs its clearing and scattering
    // loops on a team of OpenMP threads; on our fronts the team's start-up
    // and wake-ups cost more CPU than the loops save (400 x 500 nodes: 0.63
    // against 0.37 s a factorisation, 0.9 against 0.6 under AMD), so its
    // parallel regions run on the calling thread alone (no active levels);
    // the caller's setting is restored.
    const int levels = omp_get_max_active_levels();
    omp_set_max_active_levels(0);
    m.cholmod.factorize(*factored);
    omp_set_max_active_levels(levels);
  }
  // CHOLMOD reports a failed pivot as a warning (status NOT_POSDEF) and marks
  // the factor as incomplete (minor < n, Eigen's NumericalIssue): either
  // means "not positive definite".
  if (m.cholmod.cholmod().status == CHOLMOD_NOT_POSDEF || m.cholmod.info() != Eigen::Success)
    throw NotPositiveDefinite("CHOLMOD: the linearised system is not positive definite");
  m.check("factorize");
  ++numeric_;
}

std::vector<double> SpdSolver::solve(const std::vector<double>& rhs) const {
  Impl& m = *impl_;
  if (static_cast<Eigen::Index>(rhs.size()) != m.n) throw std::invalid_argument("SpdSolver::solve: wrong size");
  const Eigen::Map<const Eigen::VectorXd> b(rhs.data(), m.n);
  std::vector<double> out(rhs.size());
  Eigen::Map<Eigen::VectorXd> x(out.data(), m.n);
  if (m.from.empty()) {
    x = m.cholmod.solve(b);
  } else {
    m.b_permuted = m.P * b;
    m.x_permuted = m.cholmod.solve(m.b_permuted);
    x = m.P.transpose() * m.x_permuted;
  }
  if (m.cholmod.info() != Eigen::Success || m.cholmod.cholmod().status < CHOLMOD_OK)
    throw std::runtime_error("CHOLMOD: solve failed");
  return out;
}

}  // namespace gr::continuum
