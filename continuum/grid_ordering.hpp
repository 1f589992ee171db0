#pragma once
// A fill-reducing elimination order for the sparse Cholesky factorisation of
// a stencil operator on a rectangular array of unknowns (index r * cols + c):
// geometric nested dissection. The longer side is cut by one full line of
// unknowns (a separator for the 5- and 9-point stencils alike, which couple
// only neighbours within one line), both halves are ordered recursively and
// the separator comes last. On the chute's grids this gives a factor with
// less fill and fewer flops than CHOLMOD's default (AMD), in larger
// supernodes, for an analysis that costs less than AMD's; METIS reaches
// similar fill but costs seconds of analysis on the fine grids.
#include <cstddef>
#include <vector>

namespace gr::continuum {

// From this many unknowns the chute patterns carry the order; below it the
// factor is simplicial and AMD gives less fill (41 x 50 nodes: 4.1e4 entries
// in L against 5.0e4).
constexpr std::size_t kNestedDissectionMinUnknowns = 4000;

// The order: position i holds the index eliminated i-th (a permutation of
// 0 .. rows * cols - 1).
std::vector<int> nested_dissection_order(std::size_t rows, std::size_t cols);

}  // namespace gr::continuum
