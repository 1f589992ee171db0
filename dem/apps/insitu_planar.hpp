#pragma once
// The in-situ planar coarse-grainer as a run observer: it bridges the DEM's
// state to coarsegrain's ParticleFrame at every output, keeps the snapshot
// series (saved in checkpoints, so restarts stay bitwise identical) and writes
// the profiles into the run file under /fields/planar.
#include "coarsegrain/line_series.hpp"
#include "coarsegrain/planar_series.hpp"
#include "dem/run_driver.hpp"

namespace gr::dem {

// A frame view of the simulation's current state (memory order).
cg::ParticleFrame frame_of(const Simulation& sim, const std::vector<double>& contact_stress);

class InSituPlanar : public RunObserver {
 public:
  explicit InSituPlanar(double plane_spacing) : spacing_(plane_spacing) {}
  void on_output(const OutputContext& ctx) override;
  void write_results(h5::Location run_file) const override;
  void save(h5::Location group) const override;
  void restore(h5::Location group) override;
  const cg::PlanarSeries& series() const { return series_; }

 private:
  double spacing_;
  bool started_ = false;
  cg::PlanarSeries series_;
};

// The inclined chute's (y, z) fields on lines along x, in situ.
class InSituLines : public RunObserver {
 public:
  InSituLines(std::size_t ny, std::size_t nz) : ny_(ny), nz_(nz) {}
  void on_output(const OutputContext& ctx) override;
  void write_results(h5::Location run_file) const override;
  void save(h5::Location group) const override;
  void restore(h5::Location group) override;

 private:
  std::size_t ny_, nz_;
  bool started_ = false;
  cg::LineSeries series_;
};

}  // namespace gr::dem
