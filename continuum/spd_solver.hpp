#pragma once
// A symmetric positive definite sparse solver on CHOLMOD (SuiteSparse): the
// sparsity pattern is analysed once (fill-reducing ordering, symbolic
// factorisation); each new set of values is factorised numerically and
// solved. CHOLMOD's status codes become exceptions; a matrix that is not
// positive definite is reported, never solved silently.
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <vector>

namespace gr::continuum {

class NotPositiveDefinite : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Lower triangle in compressed columns: column c has rows row_index[col_start[c]
// .. col_start[c+1]) (sorted, diagonal first), values in the same order.
// ordering: a fill-reducing elimination order (a permutation of 0..n-1,
// grid_ordering.hpp) that the factorisation uses as given; empty: CHOLMOD
// chooses (AMD).
struct SparsePattern {
  std::size_t n = 0;
  std::vector<int> col_start, row_index;
  std::vector<int> ordering;
};

class SpdSolver {
 public:
  explicit SpdSolver(const SparsePattern& pattern);
  ~SpdSolver();
  SpdSolver(const SpdSolver&) = delete;
  SpdSolver& operator=(const SpdSolver&) = delete;
  // Numeric factorisation of the values (same order as the pattern).
  void factorize(const std::vector<double>& values);
  std::vector<double> solve(const std::vector<double>& rhs) const;
  std::size_t numeric_factorizations() const { return numeric_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t numeric_ = 0;
};

}  // namespace gr::continuum
