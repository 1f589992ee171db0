#pragma once
// fields.h5 and its CSV (docs/file-formats.md): the time-averaged profiles with
// their errors and cut flags, the snapshot series they came from, and the
// provenance of the run. The same writer serves the in-situ products inside a
// run file (group /fields) and the offline `cg` output.

#include <cstdint>
#include <string>

#include "common/hdf5_file.hpp"

#include "coarsegrain/line_fields.hpp"
#include "coarsegrain/line_series.hpp"
#include "coarsegrain/planar_profiles.hpp"
#include "coarsegrain/planar_series.hpp"

namespace gr::cg {

// Writes group `group` (created) with the profiles; with_series also stores
// the raw snapshot series (time and [snapshot][plane][component]).
void write_planar_group(h5::Location loc, const std::string& group, const PlanarProfiles& profiles,
                        const PlanarSeries& series, bool with_series);

// Reads the stored profiles back (as written, not re-derived).
PlanarProfiles read_planar_profiles(h5::Location loc, const std::string& group);

// Stores only the snapshot series (checkpoints), under group/series.
void write_planar_series(h5::Location loc, const std::string& group, const PlanarSeries& series);

// Reads a series stored by write_planar_group(..., with_series = true).
PlanarSeries read_planar_series(h5::Location loc, const std::string& group);

// The two-dimensional (line) fields: datasets of shape (ny, nz) plus y and z.
void write_line_group(h5::Location loc, const std::string& group, const LineFields& fields, const LineSeries& series,
                      bool with_series);
void write_line_series(h5::Location loc, const std::string& group, const LineSeries& series);
LineSeries read_line_series(h5::Location loc, const std::string& group);

// A CSV with one row per plane: z, every field and its error, the cut flags.
void write_planar_csv(const std::string& path, const PlanarProfiles& profiles);

// A short human-readable table of the kept points.
std::string planar_summary(const PlanarProfiles& profiles);

}  // namespace gr::cg
