#include "insitu_planar.hpp"

#include "coarsegrain/fields_file.hpp"
#include "coarsegrain/planar_profiles.hpp"
#include "common/hdf5_file.hpp"
#include "insitu_frame.hpp"

namespace gr::dem {

void InSituPlanar::on_output(const OutputContext& ctx) {
  const cg::ParticleFrame f = frame_of(ctx.sim, ctx.contact_stress);
  if (!started_) {
    series_ = cg::make_planar_series(f, spacing_, bin_length_);
    started_ = true;
  }
  cg::add_planar_snapshot(series_, f);
}

void InSituPlanar::write_results(h5::Location run_file) const {
  // Nothing to average yet.
  if (series_.snapshots() < 2 || cg::closed_bin_count(series_.bins) < 2) return;
  const cg::PlanarProfiles profiles = cg::planar_profiles(series_);
  cg::write_planar_group(run_file, cg::kPlanarGroup, profiles, series_, true);
}

void InSituPlanar::save(h5::Location group) const {
  h5::write_attribute(group, "started", static_cast<long long>(started_ ? 1 : 0));
  if (started_) cg::write_planar_series(group, "planar", series_);
}

void InSituPlanar::restore(h5::Location group) {
  started_ = h5::read_integer_attribute(group, "started") != 0;
  if (started_) series_ = cg::read_planar_series(group, "planar");
}

}  // namespace gr::dem
