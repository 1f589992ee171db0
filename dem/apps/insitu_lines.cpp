#include "insitu_lines.hpp"

#include "coarsegrain/fields_file.hpp"
#include "coarsegrain/line_fields.hpp"
#include "common/hdf5_file.hpp"
#include "insitu_frame.hpp"

namespace gr::dem {

void InSituLines::on_output(const OutputContext& ctx) {
  const coarsegrain::ParticleFrame f = frame_of(ctx.sim, ctx.contact_stress);
  if (!started_) {
    series_ = coarsegrain::make_line_series(f, ny_, nz_, bin_length_);
    started_ = true;
  }
  coarsegrain::add_line_snapshot(series_, f);
}

void InSituLines::write_results(h5::Location run_file) const {
  if (series_.snapshots() < 2 || coarsegrain::closed_bin_count(series_.bins) < 2) return;
  coarsegrain::write_line_group(run_file, coarsegrain::kLinesGroup, coarsegrain::line_fields(series_), series_, true);
}

void InSituLines::save(h5::Location group) const {
  h5::write_attribute(group, "started", static_cast<long long>(started_ ? 1 : 0));
  if (started_) coarsegrain::write_line_series(group, "lines", series_);
}

void InSituLines::restore(h5::Location group) {
  started_ = h5::read_integer_attribute(group, "started") != 0;
  if (started_) series_ = coarsegrain::read_line_series(group, "lines");
}

}  // namespace gr::dem
