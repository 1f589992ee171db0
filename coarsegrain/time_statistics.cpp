#include "coarsegrain/time_statistics.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <stdexcept>

namespace gr::coarsegrain {
namespace {

// RAII for FFTW buffers and plans.
struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};
struct PlanDestroy {
  void operator()(fftw_plan_s* p) const { fftw_destroy_plan(p); }
};

}  // namespace

std::vector<double> autocorrelation(const std::vector<double>& series) {
  const std::size_t n = series.size();
  std::vector<double> rho(n, 0.0);
  if (n == 0) return rho;
  double mean = 0;
  for (double v : series) mean += v;
  mean /= static_cast<double>(n);
  // A series constant to round-off (its mean need not be exact in floating
  // point) has no correlation structure: report rho = 0.
  double max_dev = 0;
  for (double v : series) max_dev = std::max(max_dev, std::fabs(v - mean));
  if (max_dev <= 1e-13 * std::max(std::fabs(mean), 1e-300)) return rho;
  // Zero-pad to at least 2n (a power of two: fast for every n) so the circular
  // correlation equals the linear one.
  std::size_t m = 1;
  while (m < 2 * n) m *= 2;
  std::unique_ptr<double, FftwFree> buf(static_cast<double*>(fftw_malloc(sizeof(double) * m)));
  std::unique_ptr<fftw_complex, FftwFree> spec(
      static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * (m / 2 + 1))));
  if (!buf || !spec) throw std::bad_alloc();
  // FFTW_ESTIMATE: plans do not measure, so results do not depend on timing.
  std::unique_ptr<fftw_plan_s, PlanDestroy> fwd(
      fftw_plan_dft_r2c_1d(static_cast<int>(m), buf.get(), spec.get(), FFTW_ESTIMATE));
  std::unique_ptr<fftw_plan_s, PlanDestroy> inv(
      fftw_plan_dft_c2r_1d(static_cast<int>(m), spec.get(), buf.get(), FFTW_ESTIMATE));
  for (std::size_t i = 0; i < m; ++i) buf.get()[i] = i < n ? series[i] - mean : 0.0;
  fftw_execute(fwd.get());
  for (std::size_t k = 0; k < m / 2 + 1; ++k) {
    const double re = spec.get()[k][0], im = spec.get()[k][1];
    spec.get()[k][0] = re * re + im * im;
    spec.get()[k][1] = 0.0;
  }
  fftw_execute(inv.get());
  const double c0 = buf.get()[0];
  if (!(c0 > 0)) return rho;
  for (std::size_t t = 0; t < n; ++t) rho[t] = buf.get()[t] / c0;
  return rho;
}

double statistical_inefficiency(const std::vector<double>& series, double window_c) {
  const std::size_t n = series.size();
  if (n < 2) return 1.0;
  const std::vector<double> rho = autocorrelation(series);
  if (rho[0] == 0.0) return 1.0;  // constant series
  double g = 1.0;
  for (std::size_t t = 1; t < n; ++t) {
    g += 2.0 * rho[t];
    if (static_cast<double>(t) >= window_c * g) break;
  }
  // g < 1 (anticorrelation) is legitimate, but the noisy estimate can dip far
  // below; clamp to keep error bars conservative.
  return std::max(g, 1.0);
}

MeanWithError mean_with_error(const std::vector<double>& series) {
  MeanWithError r;
  const std::size_t n = series.size();
  if (n == 0) return r;
  double mean = 0;
  for (double v : series) mean += v;
  mean /= static_cast<double>(n);
  double var = 0;
  for (double v : series) var += (v - mean) * (v - mean);
  var = n > 1 ? var / static_cast<double>(n - 1) : 0.0;
  r.mean = mean;
  r.inefficiency = statistical_inefficiency(series);
  r.error = std::sqrt(var * r.inefficiency / static_cast<double>(n));
  return r;
}

Equilibration detect_equilibration(const std::vector<double>& series, std::size_t stride) {
  const std::size_t n = series.size();
  Equilibration best;
  if (n < 4) {
    best.effective_samples = static_cast<double>(n);
    return best;
  }
  if (stride == 0) stride = std::max<std::size_t>(1, n / 50);
  best.effective_samples = -1;
  const std::size_t limit = 3 * n / 4;
  std::size_t last = 0;
  for (std::size_t t0 = 0; t0 <= limit; t0 += stride) {
    const std::vector<double> tail(series.begin() + static_cast<long>(t0), series.end());
    const double g = statistical_inefficiency(tail);
    const double neff = static_cast<double>(n - t0) / g;
    if (neff > best.effective_samples) best = Equilibration{t0, g, neff, false};
    last = t0;
  }
  // Within two candidates of the limit: the series has not settled.
  best.at_limit = last > 0 && best.start + 2 * stride > last;
  return best;
}

}  // namespace gr::coarsegrain
