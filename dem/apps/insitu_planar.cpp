#include "insitu_planar.hpp"

#include "coarsegrain/fields_file.hpp"
#include "coarsegrain/planar_profiles.hpp"
#include "common/hdf5_file.hpp"
#include "insitu_frame.hpp"

namespace gr::dem {

void InSituPlanar::on_output(const OutputContext& ctx) {
  const coarsegrain::ParticleFrame f = frame_of(ctx.sim, ctx.contact_stress);
  if (!started_) {
    series_ = coarsegrain::make_planar_series(f, spacing_, bin_length_);
    started_ = true;
  }
  coarsegrain::add_planar_snapshot(series_, f);
}

void InSituPlanar::write_results(h5::Location run_file) const {
  // Nothing to average yet.
  if (series_.snapshots() < 2 || coarsegrain::closed_bin_count(series_.bins) < 2) return;
  const coarsegrain::PlanarProfiles profiles = coarsegrain::planar_profiles(series_);
  coarsegrain::write_planar_group(run_file, coarsegrain::kPlanarGroup, profiles, series_, true);
}

void InSituPlanar::save(h5::Location group) const {
  h5::write_attribute(group, "started", static_cast<long long>(started_ ? 1 : 0));
  if (started_) coarsegrain::write_planar_series(group, "planar", series_);
}

void InSituPlanar::restore(h5::Location group) {
  started_ = h5::read_integer_attribute(group, "started") != 0;
  if (started_) series_ = coarsegrain::read_planar_series(group, "planar");
}

}  // namespace gr::dem
