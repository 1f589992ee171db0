#include "continuum/grid_ordering.hpp"

namespace gr::continuum {
namespace {

// Blocks this small are eliminated in natural order (a dense front anyway).
constexpr std::size_t kLeaf = 64;

void dissect(std::size_t cols, std::size_t r0, std::size_t r1, std::size_t c0, std::size_t c1, std::vector<int>& out) {
  const std::size_t nr = r1 - r0, nc = c1 - c0;
  if (nr == 0 || nc == 0) return;
  auto index = [cols](std::size_t r, std::size_t c) { return static_cast<int>(r * cols + c); };
  if (nr * nc <= kLeaf) {
    for (std::size_t r = r0; r < r1; ++r)
      for (std::size_t c = c0; c < c1; ++c) out.push_back(index(r, c));
    return;
  }
  if (nr >= nc) {
    const std::size_t m = r0 + nr / 2;
    dissect(cols, r0, m, c0, c1, out);
    dissect(cols, m + 1, r1, c0, c1, out);
    for (std::size_t c = c0; c < c1; ++c) out.push_back(index(m, c));
  } else {
    const std::size_t m = c0 + nc / 2;
    dissect(cols, r0, r1, c0, m, out);
    dissect(cols, r0, r1, m + 1, c1, out);
    for (std::size_t r = r0; r < r1; ++r) out.push_back(index(r, m));
  }
}

}  // namespace

std::vector<int> nested_dissection_order(std::size_t rows, std::size_t cols) {
  std::vector<int> out;
  out.reserve(rows * cols);
  dissect(cols, 0, rows, 0, cols, out);
  return out;
}

}  // namespace gr::continuum
