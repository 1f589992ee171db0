#pragma once
// The relative L2 error of a field against a reference, one definition for
// the DEM comparison of fv-chute, the tests and the benchmarks:
//     sqrt(sum_i (v_i - r_i)^2 / sum_i r_i^2)
// over the entries whose reference is finite (a DEM field has NaN where it
// has no data); NaN when no reference entry is nonzero.
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace gr::continuum {

inline double relative_l2_error(const std::vector<double>& v, const std::vector<double>& reference) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    if (!std::isfinite(reference[i])) continue;
    num += (v[i] - reference[i]) * (v[i] - reference[i]);
    den += reference[i] * reference[i];
  }
  return den > 0 ? std::sqrt(num / den) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace gr::continuum
