#pragma once
// Block jackknife over the snapshots of a series: the error of any quantity
// derived from time averages (ratios, gradients, projections), with blocks
// long enough (at least two correlation times) that they are nearly
// independent. Quenouille/Tukey; for time series see e.g. Flyvbjerg &
// Petersen, J. Chem. Phys. 91, 461 (1989) on blocking.
#include <cstddef>
#include <functional>
#include <vector>

namespace gr::coarsegrain {

// derive(mean) returns the derived quantities, [field][point], from the
// per-snapshot row mean (length `stride`).
using DeriveFn = std::function<std::vector<std::vector<double>>(const std::vector<double>& mean)>;

struct JackknifeResult {
  std::vector<std::vector<double>> value;  // derive(mean over all used snapshots)
  std::vector<std::vector<double>> error;  // block-jackknife standard error
  std::vector<double> mean;                // the row mean itself
};

// values: [row][stride], a row a snapshot or the mean of a bin of snapshots;
// the rows [first, last) are used, in `blocks` contiguous blocks (at least 2).
// weights: the snapshots each row stands for (empty: one each); every mean is
// over snapshots, sum w_r row_r / sum w_r.
JackknifeResult block_jackknife(const std::vector<double>& values, std::size_t stride, std::size_t first,
                                std::size_t last, std::size_t blocks, const DeriveFn& derive,
                                const std::vector<double>& weights = {});

// Weighted mean over [first, last) leaving out [skip_first, skip_last).
std::vector<double> row_mean(const std::vector<double>& values, std::size_t stride, std::size_t first,
                             std::size_t last, std::size_t skip_first = 0, std::size_t skip_last = 0,
                             const std::vector<double>& weights = {});

}  // namespace gr::coarsegrain
