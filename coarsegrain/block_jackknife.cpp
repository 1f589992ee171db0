#include "coarsegrain/block_jackknife.hpp"

#include <algorithm>
#include <cmath>

namespace gr::coarsegrain {

std::vector<double> row_mean(const std::vector<double>& values, std::size_t stride, std::size_t first,
                             std::size_t last, std::size_t skip_first, std::size_t skip_last,
                             const std::vector<double>& weights) {
  std::vector<double> m(stride, 0.0);
  double n = 0;
  for (std::size_t t = first; t < last; ++t) {
    if (t >= skip_first && t < skip_last) continue;
    const double* row = &values[t * stride];
    if (weights.empty()) {
      for (std::size_t c = 0; c < stride; ++c) m[c] += row[c];
      n += 1;
    } else {
      const double w = weights[t];
      for (std::size_t c = 0; c < stride; ++c) m[c] += w * row[c];
      n += w;
    }
  }
  if (n > 0)
    for (double& v : m) v /= static_cast<double>(n);
  return m;
}

JackknifeResult block_jackknife(const std::vector<double>& values, std::size_t stride, std::size_t first,
                                std::size_t last, std::size_t blocks, const DeriveFn& derive,
                                const std::vector<double>& weights) {
  JackknifeResult r;
  const std::size_t used = last - first;
  blocks = std::clamp<std::size_t>(blocks, 2, std::max<std::size_t>(2, used));
  r.mean = row_mean(values, stride, first, last, 0, 0, weights);
  r.value = derive(r.mean);
  std::vector<std::vector<std::vector<double>>> jack;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t b0 = first + used * b / blocks, b1 = first + used * (b + 1) / blocks;
    jack.push_back(derive(row_mean(values, stride, first, last, b0, b1, weights)));
  }
  const double B = static_cast<double>(blocks);
  r.error.resize(r.value.size());
  for (std::size_t f = 0; f < r.value.size(); ++f) {
    const std::size_t n = r.value[f].size();
    r.error[f].assign(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      double avg = 0;
      for (const auto& j : jack) avg += j[f][k];
      avg /= B;
      double ss = 0;
      for (const auto& j : jack) ss += (j[f][k] - avg) * (j[f][k] - avg);
      r.error[f][k] = std::sqrt((B - 1.0) / B * ss);
    }
  }
  return r;
}

}  // namespace gr::coarsegrain
