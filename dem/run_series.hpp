#pragma once
// The run file (docs/file-formats.md): metadata, the case text and the time series.
// The series is kept in memory (it is small) and the whole file is rewritten
// under a temporary name and renamed at every checkpoint and at the end, so the
// file on disk is always complete and consistent with the last checkpoint.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/case_info.hpp"
#include "common/hdf5_file.hpp"
#include "dem/case_config.hpp"

namespace gr::dem {

struct RunMetadata {
  CaseInfo case_info;  // written as /case
  double dt = 0, tau_c = 0;
  std::int64_t compaction_steps = 0;
  std::int64_t delta_n = 0;
};

struct RunSeries {
  std::vector<std::vector<double>> rows;  // one row per output, columns as series_columns()
};

// The root `units` attribute of the files dem-run writes: the convention.
extern const char* const kUnitsConvention;

// What /case says about a parsed case run with `seed` (values in simulation
// units, from the DemConfig; the optional ones only where the geometry has them).
CaseInfo case_info(const DemCase& dem_case, std::uint64_t seed);

// Writes the run file's provenance: root attributes program, version and
// units, and the group /case (common/case_info.hpp).
void write_provenance(h5::Location file, const RunMetadata& meta, const std::string& program);

// Extra content for the run file: a hook for in-situ products (coarse-grained
// fields, in a later module) written into the same file at the same moments.
using RunFileExtra = std::function<void(h5::Location file)>;

void write_run_file(const std::string& path, const RunMetadata& meta, const RunSeries& series,
                    const std::string& fingerprint, bool finished, const std::vector<RunFileExtra>& extras);

}  // namespace gr::dem
