#pragma once
// The in-situ line coarse-grainer of the inclined chute as a run observer:
// fields on lines along x over the (y, z) cross-section at every output, the
// snapshot series saved in checkpoints (restarts stay bitwise identical), the
// fields written into the run file under /fields/lines.
#include "coarsegrain/line_series.hpp"
#include "dem/run_driver.hpp"

namespace gr::dem {

// The inclined chute's (y, z) fields on lines along x, in situ.
class InSituLines : public RunObserver {
 public:
  // bin_length: consecutive outputs kept as one bin of the series (snapshot_bins.hpp).
  InSituLines(std::size_t ny, std::size_t nz, std::size_t bin_length) : ny_(ny), nz_(nz), bin_length_(bin_length) {}
  void on_output(const OutputContext& ctx) override;
  void write_results(h5::Location run_file) const override;
  void save(h5::Location group) const override;
  void restore(h5::Location group) override;

 private:
  std::size_t ny_, nz_, bin_length_;
  bool started_ = false;
  coarsegrain::LineSeries series_;
};

}  // namespace gr::dem
