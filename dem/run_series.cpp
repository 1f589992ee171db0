#include "dem/run_series.hpp"

#include <cstdio>

#include "common/atomic_file.hpp"
#include "common/file_seal.hpp"
#include "common/version.hpp"
#include "dem/observables.hpp"

namespace gr::dem {

const char* const kUnitsConvention =
    "simulation units: d = 1 (mean diameter), rho_s = 1 (solid density), P0 = 1 (stress: force/area in 3D, "
    "force/length in 2D); time t0 = d sqrt(rho_s/P0). Every dataset has a `unit` attribute over the symbols d, t0, "
    "rho_s, P0 (e.g. velocity \"d t0-1\", shear rate \"t0-1\", \"1\" dimensionless; docs/file-formats.md)";

CaseInfo case_info(const DemCase& dem_case, std::uint64_t seed) {
  const DemConfig& c = dem_case.config;
  CaseInfo info;
  info.source = dem_case.source;
  info.text = dem_case.text;
  info.effective = dem_case.effective;
  info.dem_version = kGitDescribe;
  info.seed = seed;
  info.dimension = c.dimension;
  info.geometry = to_string(c.geometry);
  info.mu_p = c.mu_p;
  info.Lx = c.Lx;
  if (c.dimension == 3) info.Ly = c.Ly;
  if (c.has_top_wall()) {
    info.P_wall = c.P_wall;
    info.V_wall = c.V_wall;
  }
  const Geometry g = c.geometry;
  if (g == Geometry::ShearGravity || g == Geometry::Chute || g == Geometry::Concave || g == Geometry::InclinedChute)
    info.G = c.G;
  if (g == Geometry::Chute) info.theta_deg = c.theta_deg;
  if (g == Geometry::InclinedChute) info.tan_theta = c.tan_theta;
  if (g == Geometry::LeesEdwards) info.shear_rate = c.shear_rate;
  return info;
}

void write_provenance(h5::Location file, const RunMetadata& meta, const std::string& program) {
  h5::write_attribute(file, "program", program);
  h5::write_attribute(file, "version", std::string(kGitDescribe));
  h5::write_attribute(file, "format", kFieldsFormat);
  h5::mark_checksummed(file);
  write_case_group(file, meta.case_info);
  h5::write_attribute(file, "units", std::string(kUnitsConvention));
}

void write_run_file(const std::string& path, const RunMetadata& meta, const RunSeries& series,
                    const std::string& fingerprint, bool finished, const std::vector<RunFileExtra>& extras) {
  PartialFile out(path);  // removes the .part unless committed below
  {
    h5::File f(out.part(), h5::Mode::Truncate, kSealBytes);
    write_provenance(f.id(), meta, "dem-run");
    {
      h5::Handle g = h5::ensure_group(f.id(), "run");
      h5::write_attribute(g.id(), "description",
                          std::string("run parameters and state, as attributes: dt (time step, unit dt_unit), tau_c "
                                      "(binary collision time, unit tau_c_unit), compaction_steps (steps of the "
                                      "compaction phase), delta_n (steps between outputs), outputs_written (rows of "
                                      "/timeseries), finished (1 when the run completed, 0 while it runs or after a "
                                      "stop), fingerprint (hash of the final state, empty until finished)"));
      h5::write_attribute(g.id(), "dt", meta.dt);
      h5::write_attribute(g.id(), "dt_unit", std::string("t0"));
      h5::write_attribute(g.id(), "tau_c", meta.tau_c);
      h5::write_attribute(g.id(), "tau_c_unit", std::string("t0"));
      h5::write_attribute(g.id(), "compaction_steps", static_cast<long long>(meta.compaction_steps));
      h5::write_attribute(g.id(), "delta_n", static_cast<long long>(meta.delta_n));
      h5::write_attribute(g.id(), "outputs_written", static_cast<long long>(series.rows.size()));
      h5::write_attribute(g.id(), "finished", static_cast<long long>(finished ? 1 : 0));
      h5::write_attribute(g.id(), "fingerprint", fingerprint);
    }
    const auto& cols = series_columns();
    h5::Handle ts = h5::ensure_group(f.id(), "timeseries");
    h5::write_attribute(ts.id(), "description",
                        std::string("scalar observables, one row per output (every delta_n production steps), to "
                                    "judge when the run reaches steady state; every dataset has the same length"));
    for (std::size_t c = 0; c < cols.size(); ++c) {
      std::vector<double> column(series.rows.size());
      for (std::size_t r = 0; r < series.rows.size(); ++r) column[r] = series.rows[r][c];
      h5::create_extendible<double>(ts.id(), cols[c].name, {}, 256);
      if (!column.empty()) h5::append_rows<double>(ts.id(), cols[c].name, column);
      h5::Handle d = h5::open_dataset(ts.id(), cols[c].name);
      h5::write_attribute(d.id(), "unit", std::string(cols[c].unit_for(meta.case_info.dimension)));
      h5::write_attribute(d.id(), "description", std::string(cols[c].doc));
    }
    for (const auto& extra : extras) extra(f.id());
    f.close();  // a write error (a full disk) surfaces here, before the rename
  }
  seal_file(out.part());  // readers verify it before HDF5 parses the file
  out.commit();
}

}  // namespace gr::dem
