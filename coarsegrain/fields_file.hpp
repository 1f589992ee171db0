#pragma once
// Fields files (docs/file-formats.md, "Fields"): the time-averaged profiles
// with their errors and cut flags, the snapshot series they came from, and the
// case they came from. One layout for both producers: dem-run's run file and
// cg's output hold the planar fields at /fields/planar, the inclined chute's
// line fields at /fields/lines, and the run's case at /case
// (common/case_info.hpp). Every reader of a fields file goes through here.

#include <cstdint>
#include <string>

#include "common/case_info.hpp"
#include "common/hdf5_file.hpp"

#include "coarsegrain/line_fields.hpp"
#include "coarsegrain/line_series.hpp"
#include "coarsegrain/planar_profiles.hpp"
#include "coarsegrain/planar_series.hpp"

namespace gr::coarsegrain {

// Where the fields live, in a run file and in a cg output alike.
inline constexpr const char* kPlanarGroup = "fields/planar";
inline constexpr const char* kLinesGroup = "fields/lines";

// True when the file (root location) holds planar profiles / line fields.
bool has_planar_fields(h5::Location file);
bool has_line_fields(h5::Location file);

// The run's case, from /case (written by dem-run, copied by cg). Throws
// InputError naming the file when /case is absent (not a dem-run run file or
// a cg output of one) or a value is out of range; IoError when an attribute
// has the wrong type.
CaseInfo read_case_info(h5::Location file);

// Copies /case from one file to another, values unchanged.
void copy_case_group(h5::Location from, h5::Location to);

// Writes group `group` (created) with the profiles; with_series also stores
// the raw snapshot series (time and one [snapshot][plane] dataset per component).
void write_planar_group(h5::Location loc, const std::string& group, const PlanarProfiles& profiles,
                        const PlanarSeries& series, bool with_series);

// Reads the stored profiles back (as written, not re-derived).
PlanarProfiles read_planar_profiles(h5::Location loc, const std::string& group);

// Stores only the snapshot series (checkpoints), under group/series.
void write_planar_series(h5::Location loc, const std::string& group, const PlanarSeries& series);

// Reads a series stored by write_planar_group(..., with_series = true).
PlanarSeries read_planar_series(h5::Location loc, const std::string& group);

// The two-dimensional (line) fields: datasets of shape (ny, nz) plus y and z;
// the series as one [snapshot][ny][nz] dataset per component.
void write_line_group(h5::Location loc, const std::string& group, const LineFields& fields, const LineSeries& series,
                      bool with_series);
void write_line_series(h5::Location loc, const std::string& group, const LineSeries& series);
LineSeries read_line_series(h5::Location loc, const std::string& group);

// A CSV with one row per plane: z, every field and its error, the cut flags;
// a header line of names, then a line starting with "# " of the columns' units.
void write_planar_csv(const std::string& path, const PlanarProfiles& profiles);

// A short human-readable table of the kept points.
std::string planar_summary(const PlanarProfiles& profiles);

}  // namespace gr::coarsegrain
