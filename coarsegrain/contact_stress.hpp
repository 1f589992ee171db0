#pragma once
// The one definition of the coarse-grained contact stress used by the planar
// and the line coarse-graining alike (docs/coarse-graining.md, "Stress"): the
// symmetric part of each particle's Love-Weber stress sigma_i. Its
// antisymmetric part is, particle by particle, the torque on it per volume
// (I_i dw_i/dt / V_i), which averages to zero in steady flow and is only noise
// in a fields file; the continuum laws fitted here have no couple stress.
// Pure function, no I/O.
#include <array>
#include <cstddef>

namespace gr::cg {

// Components of a symmetric tensor, in this order everywhere.
enum SymmetricComponent : std::size_t { kSymXX = 0, kSymYY, kSymZZ, kSymXY, kSymXZ, kSymYZ, kSymComponents };

// sym(sigma) of a 3x3 row-major tensor (sigma[3 * i + j] = sigma_ij).
inline std::array<double, kSymComponents> symmetric_part(const double* sigma) {
  return {sigma[0], sigma[4], sigma[8], 0.5 * (sigma[1] + sigma[3]), 0.5 * (sigma[2] + sigma[6]),
          0.5 * (sigma[5] + sigma[7])};
}

}  // namespace gr::cg
