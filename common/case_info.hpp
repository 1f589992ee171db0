#pragma once
// The group /case of a run file and of every file made from one (cg output):
// the case text as given, every key's effective value, and typed attributes
// for what readers need, in simulation units (docs/units.md,
// docs/file-formats.md "Run file"). dem-run writes it once from the parsed
// DemConfig (dem/run_series.cpp); cg copies it verbatim; the one reader is
// gr::coarsegrain::read_case_info (coarsegrain/fields_file.hpp). Nobody re-parses the
// case text.
#include <cstdint>
#include <optional>
#include <string>

#include "common/hdf5_file.hpp"

namespace gr {

struct CaseInfo {
  std::string source;       // the case file as given to dem-run
  std::string text;         // the case file verbatim (/case/text)
  std::string effective;    // every key = its effective value, overrides applied (/case/effective)
  std::string dem_version;  // git describe of the dem-run that ran the case
  std::uint64_t seed = 0;
  int dimension = 0;        // 2 or 3
  std::string geometry;     // simple_shear, shear_gravity, chute, concave, inclined_chute, lees_edwards
  double mu_p = 0;          // 1: interparticle friction
  double Lx = 0;            // d
  std::optional<double> Ly;          // d; 3D only
  std::optional<double> P_wall;      // P0; geometries with a top wall
  std::optional<double> V_wall;      // d t0-1; geometries with a top wall
  std::optional<double> G;           // d t0-2 (= P0/(rho_s d)); geometries with a body force
  std::optional<double> theta_deg;   // degree; chute
  std::optional<double> tan_theta;   // 1; inclined_chute
  std::optional<double> shear_rate;  // t0-1; lees_edwards
};

// The group's path and the `units` attribute it carries (every typed
// attribute's unit, in the vocabulary of docs/file-formats.md).
inline constexpr const char* kCaseGroup = "case";
inline constexpr const char* kCaseUnits =
    "seed, dimension, mu_p, tan_theta: 1; Lx, Ly: d; P_wall: P0; V_wall: d t0-1; G: d t0-2; theta_deg: degree; "
    "shear_rate: t0-1 (simulation units d = rho_s = P0 = 1, t0 = d sqrt(rho_s/P0); docs/units.md)";

// The format version of run files and fields files (the root attribute
// `format`, h5::check_format): 2 = every dataset checksummed
// (h5::mark_checksummed); 1 (no attribute) = the files written before,
// still read with every structural check but no checksums.
inline constexpr long long kFieldsFormat = 2;
// The same for particle dumps (dem/h5md_dump.cpp writes, coarsegrain/dump_reader.cpp reads).
inline constexpr long long kDumpFormat = 2;

// Writes /case (created) under `file`: the datasets text and effective and
// the attributes; an absent optional is not written.
void write_case_group(h5::Location file, const CaseInfo& info);

}  // namespace gr
