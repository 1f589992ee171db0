#pragma once
// The in-situ planar coarse-grainer as a run observer: it views the DEM's
// state as a ParticleFrame at every output (insitu_frame.hpp), keeps the snapshot
// series (saved in checkpoints, so restarts stay bitwise identical) and writes
// the profiles into the run file under /fields/planar.
#include "coarsegrain/planar_series.hpp"
#include "dem/run_driver.hpp"

namespace gr::dem {

class InSituPlanar : public RunObserver {
 public:
  // bin_length: consecutive outputs kept as one bin of the series (snapshot_bins.hpp).
  InSituPlanar(double plane_spacing, std::size_t bin_length) : spacing_(plane_spacing), bin_length_(bin_length) {}
  void on_output(const OutputContext& ctx) override;
  void write_results(h5::Location run_file) const override;
  void save(h5::Location group) const override;
  void restore(h5::Location group) override;
  const coarsegrain::PlanarSeries& series() const { return series_; }

 private:
  double spacing_;
  std::size_t bin_length_;
  bool started_ = false;
  coarsegrain::PlanarSeries series_;
};

}  // namespace gr::dem
