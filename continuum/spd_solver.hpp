#pragma once
// A symmetric positive definite sparse solver: CHOLMOD (SuiteSparse) through
// Eigen's CholmodSupport. The sparsity pattern is analysed once (fill-reducing
// ordering, symbolic factorisation); each new set of values on that pattern is
// factorised numerically and solved. CHOLMOD's status codes become
// exceptions; a matrix that is not positive definite is reported, never
// solved silently.
#include <Eigen/SparseCore>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <vector>

namespace gr::continuum {

class NotPositiveDefinite : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A symmetric matrix stored as its lower triangle, compressed columns (row
// indices sorted within each column, so the diagonal comes first).
using SpdMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

// The structure the solver analyses: the lower triangle's pattern (its values
// unused) and a fill-reducing elimination order (a permutation of 0..n-1,
// grid_ordering.hpp: position i holds the index eliminated i-th) that the
// factorisation uses as given; empty: CHOLMOD chooses (AMD).
struct SparsePattern {
  SpdMatrix lower;
  std::vector<int> ordering;
};

class SpdSolver {
 public:
  explicit SpdSolver(const SparsePattern& pattern);
  ~SpdSolver();
  SpdSolver(const SpdSolver&) = delete;
  SpdSolver& operator=(const SpdSolver&) = delete;
  // Numeric factorisation of A, whose pattern must be the analysed one.
  void factorize(const SpdMatrix& A);
  std::vector<double> solve(const std::vector<double>& rhs) const;
  std::size_t numeric_factorizations() const { return numeric_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t numeric_ = 0;
};

}  // namespace gr::continuum
