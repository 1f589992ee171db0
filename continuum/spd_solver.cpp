#include "continuum/spd_solver.hpp"

#include <cholmod.h>
#include <omp.h>

#include <cstring>
#include <string>

namespace gr::continuum {

struct SpdSolver::Impl {
  cholmod_common common;
  cholmod_sparse* A = nullptr;
  cholmod_factor* L = nullptr;
  std::size_t n = 0;
  Impl() {
    cholmod_start(&common);
    common.print = 0;
    // LL^T, not LDL^T: a simplicial LDL^T factorises indefinite matrices
    // without complaint, LL^T fails on the first non-positive pivot.
    common.final_ll = 1;
    // Coarser supernodes than CHOLMOD's defaults ({4, 16, 48} columns,
    // {0.8, 0.1, 0.05} of explicit zeros): larger dense blocks for the BLAS,
    // at a little more stored fill. Measured on the chute's 9-point Hessian
    // under nested dissection: 400 x 500 nodes 0.37 -> 0.22 s a
    // factorisation, 81 x 100 0.013 -> 0.007 s.
    common.nrelax[0] = 16;
    common.nrelax[1] = 64;
    common.nrelax[2] = 128;
    common.zrelax[0] = 0.8;
    common.zrelax[1] = 0.2;
    common.zrelax[2] = 0.1;
  }
  ~Impl() {
    if (L) cholmod_free_factor(&L, &common);
    if (A) cholmod_free_sparse(&A, &common);
    cholmod_finish(&common);
  }
  void check(const char* what) const {
    if (common.status < CHOLMOD_OK) throw std::runtime_error(std::string("CHOLMOD: ") + what + " failed");
  }
};

SpdSolver::SpdSolver(const SparsePattern& p) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.n = p.n;
  const std::size_t nnz = p.row_index.size();
  m.A = cholmod_allocate_sparse(p.n, p.n, nnz, 1, 1, -1 /* lower triangle stored */, CHOLMOD_REAL, &m.common);
  m.check("allocate");
  std::memcpy(m.A->p, p.col_start.data(), sizeof(int) * (p.n + 1));
  std::memcpy(m.A->i, p.row_index.data(), sizeof(int) * nnz);
  std::memset(m.A->x, 0, sizeof(double) * nnz);
  // The pattern is analysed once; only numeric factorisations follow.
  if (!p.ordering.empty()) {
    if (p.ordering.size() != p.n) throw std::invalid_argument("SpdSolver: the ordering needs one entry per unknown");
    m.common.nmethods = 1;
    m.common.method[0].ordering = CHOLMOD_GIVEN;
    m.common.postorder = 1;
    m.L = cholmod_analyze_p(m.A, const_cast<int*>(p.ordering.data()), nullptr, 0, &m.common);
  } else {
    m.L = cholmod_analyze(m.A, &m.common);
  }
  m.check("analyze");
}

SpdSolver::~SpdSolver() = default;

void SpdSolver::factorize(const std::vector<double>& values) {
  Impl& m = *impl_;
  std::memcpy(m.A->x, values.data(), sizeof(double) * values.size());
  {
    // CHOLMOD's supernodal factorisation runs its clearing and scattering
    // loops on a team of OpenMP threads; on our fronts the team's start-up
    // and wake-ups cost more CPU than the loops save (400 x 500 nodes: 0.63
    // against 0.37 s a factorisation, 0.9 against 0.6 under AMD), so its
    // parallel regions run on the calling thread alone (no active levels);
    // the caller's setting is restored.
    const int levels = omp_get_max_active_levels();
    omp_set_max_active_levels(0);
    cholmod_factorize(m.A, m.L, &m.common);
    omp_set_max_active_levels(levels);
  }
  // CHOLMOD reports a failed pivot as a warning (status NOT_POSDEF) and marks
  // the factor as incomplete (minor < n): either means "not positive definite".
  if (m.common.status == CHOLMOD_NOT_POSDEF || m.L->minor < m.L->n)
    throw NotPositiveDefinite("CHOLMOD: the linearised system is not positive definite");
  m.check("factorize");
  ++numeric_;
}

std::vector<double> SpdSolver::solve(const std::vector<double>& rhs) const {
  Impl& m = *impl_;
  cholmod_dense* b = cholmod_allocate_dense(m.n, 1, m.n, CHOLMOD_REAL, &m.common);
  std::memcpy(b->x, rhs.data(), sizeof(double) * m.n);
  cholmod_dense* x = cholmod_solve(CHOLMOD_A, m.L, b, &m.common);
  std::vector<double> out(m.n);
  if (x) std::memcpy(out.data(), x->x, sizeof(double) * m.n);
  cholmod_free_dense(&b, &m.common);
  const bool ok = x != nullptr && m.common.status >= CHOLMOD_OK;
  if (x) cholmod_free_dense(&x, &m.common);
  if (!ok) throw std::runtime_error("CHOLMOD: solve failed");
  return out;
}

}  // namespace gr::continuum
