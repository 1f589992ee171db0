#pragma once
// The run file (docs/file-formats.md): metadata, the case text and the time series.
// The series is kept in memory (it is small) and the whole file is rewritten
// under a temporary name and renamed at every checkpoint and at the end, so the
// file on disk is always complete and consistent with the last checkpoint.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/hdf5_file.hpp"

namespace gr::dem {

struct RunMetadata {
  std::string case_source;
  std::string case_text;
  std::string case_effective;
  std::uint64_t seed = 0;
  int dimension = 3;
  std::string geometry;
  double dt = 0, tau_c = 0;
  std::int64_t compaction_steps = 0;
  std::int64_t delta_n = 0;
};

struct RunSeries {
  std::vector<std::vector<double>> rows;  // one row per output, columns as series_columns()
};

// The root `units` attribute of the files dem-run writes: the convention.
extern const char* const kUnitsConvention;

// Writes attributes common to every output file: program, version, seed,
// case text and units.
void write_provenance(h5::Location file, const RunMetadata& meta, const std::string& program);

// Extra content for the run file: a hook for in-situ products (coarse-grained
// fields, in a later module) written into the same file at the same moments.
using RunFileExtra = std::function<void(h5::Location file)>;

void write_run_file(const std::string& path, const RunMetadata& meta, const RunSeries& series,
                    const std::string& fingerprint, bool finished, const std::vector<RunFileExtra>& extras);

}  // namespace gr::dem
