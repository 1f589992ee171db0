#pragma once
// Statistics of a time series of snapshots: the autocorrelation function (via
// FFTW, O(n log n)), the statistical inefficiency g = 1 + 2 sum rho(t) with
// Sokal's automatic window, the standard error of the mean that follows from
// it, and the detection of the initial transient by Chodera's method.
//
// References: A. Sokal, "Monte Carlo methods in statistical mechanics"
// (Cargese lectures, 1996), automatic windowing with c = 5; J. D. Chodera,
// J. Chem. Theory Comput. 12, 1799 (2016), "A simple method for automated
// equilibration detection in molecular simulations".
#include <cstddef>
#include <vector>

namespace gr::coarsegrain {

// Normalised autocorrelation rho(t), t = 0..n-1 (rho(0) = 1; all zeros when
// the series is constant).
std::vector<double> autocorrelation(const std::vector<double>& series);

// g = 1 + 2 sum_{t=1}^{M} rho(t), M the smallest window with M >= c g(M).
// g = 1 for uncorrelated samples; the effective sample count is n / g.
double statistical_inefficiency(const std::vector<double>& series, double window_c = 5.0);

struct MeanWithError {
  double mean = 0;
  double error = 0;        // standard error accounting for correlation
  double inefficiency = 1; // g
};
MeanWithError mean_with_error(const std::vector<double>& series);

struct Equilibration {
  std::size_t start = 0;   // first sample of the steady part
  double inefficiency = 1; // g of the steady part
  double effective_samples = 0;  // (n - start) / g, the quantity maximised
  bool at_limit = false;         // the best start was the last candidate
};
// Chodera (2016): the start t0 maximising the effective number of
// uncorrelated samples of series[t0:], over candidates every `stride` samples
// (0: about n/50) up to 3n/4. A start at that limit means the series never
// settled: the run is too short (Equilibration::at_limit).
Equilibration detect_equilibration(const std::vector<double>& series, std::size_t stride = 0);

}  // namespace gr::coarsegrain
