#pragma once
// The one definition of the coarse-grained contact stress used by the planar
// and the line coarse-graining alike (docs/coarse-graining.md, "Stress"): the
// symmetric part of each particle's Love-Weber stress sigma_i. Its
// antisymmetric part is, particle by particle, the torque on it per volume
// (I_i dw_i/dt / V_i), which averages to zero in steady flow and is only noise
// in a fields file; the continuum laws fitted here have no couple stress.
// Pure function, no I/O.
#include <Eigen/Core>
#include <array>
#include <cstddef>

namespace gr::coarsegrain {

// Components of a symmetric tensor, in this order everywhere.
enum SymmetricComponent : std::size_t { kSymXX = 0, kSymYY, kSymZZ, kSymXY, kSymXZ, kSymYZ, kSymComponents };

using RowMajorTensor = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

// sym(sigma) of a 3x3 row-major tensor (sigma[3 * i + j] = sigma_ij). Each
// component is 0.5 * (sigma_ij + sigma_ji), the diagonal's 0.5 * (2 sigma_ii)
// exactly sigma_ii: the same bits as writing the six sums out by hand.
inline std::array<double, kSymComponents> symmetric_part(const double* sigma) {
  const Eigen::Map<const RowMajorTensor> s(sigma);
  const RowMajorTensor sym = 0.5 * (s + s.transpose());
  return {sym(0, 0), sym(1, 1), sym(2, 2), sym(0, 1), sym(0, 2), sym(1, 2)};
}

}  // namespace gr::coarsegrain
