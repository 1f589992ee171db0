#pragma once
// Shared by the coarsegrain command-line tests: small 2D case files written
// into a scratch directory, the two programs, and readers for the planar
// fields groups (/fields/planar, in a run file and in a cg fields file alike).
#include <cstdint>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "coarsegrain/fields_file.hpp"
#include "coarsegrain/planar_series.hpp"
#include "common/hdf5_file.hpp"
#include "support/subprocess.hpp"

namespace gr::testing::cg {

inline const std::string kDemRun = GR_DEM_RUN;
inline const std::string kCg = GR_CG;

// A 2D case of 800 disks in Lx = 40 (the cases/small shear2d / chute2d
// family: kappa = 1e4, mu_p = 0.4, e = 0.24, dt = 0.06 tau_c); `load` and
// `extra` are INI lines appended to [load] and after [run].
inline std::string case_2d(const std::string& geometry, const std::string& load, long delta_n, long n_out,
                           const std::string& extra = "") {
  return "[system]\ndimension = 2\ngeometry = " + geometry +
         "\nn_particles = 800\nLx = 40\npolydispersity = 0.2\n"
         "[contact]\nkappa = 1e4\nrestitution = 0.24\nmu_p = 0.4\nkt_over_kn = 0.2857142857142857\n"
         "dt_over_tc = 0.06\n"
         "[load]\n" + load +
         "[run]\ndelta_n = " + std::to_string(delta_n) + "\nn_out = " + std::to_string(n_out) + "\n" + extra;
}

inline std::string write_case(const ScratchDir& dir, const std::string& name, const std::string& text) {
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

// Runs dem-run quietly, on one thread unless told (the tests' budget is one core).
inline ProcessResult dem_run(const ScratchDir& dir, const std::string& case_path, const std::string& prefix,
                             std::vector<std::string> more = {}, const std::string& threads = "1") {
  std::vector<std::string> args = {kDemRun, case_path, "-q", "-o", prefix, "--threads", threads, "--seed", "1"};
  args.insert(args.end(), more.begin(), more.end());
  return run_process(args, dir.path());
}

// Every dataset and attribute of a planar fields group.
struct PlanarGroup {
  std::map<std::string, std::vector<double>> profiles;  // z, phi, ..., *_error
  std::vector<std::uint8_t> cut;
  std::vector<double> series_time, series_values;
  std::vector<h5::Size> series_dims;  // [snapshot][plane][component], as gr::coarsegrain::PlanarSeries holds them
  long long start = -1, snapshots_used = -1;
  double averaging_time = 0, wall_bottom = 0, wall_top = 0;
};

inline const std::vector<std::string>& profile_names() {
  static const std::vector<std::string> names = {"phi", "vx", "Txx", "Tyy", "Tzz", "sigma_xz", "sigma_zz",
                                                 "sigma_xx", "P", "tau", "gamma_dot", "mu", "I", "Theta",
                                                 "Txx_centre", "vx_variance", "Theta_centre", "Theta_collective"};
  return names;
}

inline PlanarGroup read_planar_group(const std::string& file, const std::string& group) {
  PlanarGroup g;
  h5::File f(file, h5::Mode::ReadOnly);
  g.profiles["z"] = h5::read_array<double>(f.id(), group + "/z");
  for (const auto& name : profile_names()) {
    g.profiles[name] = h5::read_array<double>(f.id(), group + "/" + name);
    g.profiles[name + "_error"] = h5::read_array<double>(f.id(), group + "/" + name + "_error");
  }
  g.cut = h5::read_array<std::uint8_t>(f.id(), group + "/cut");
  const gr::coarsegrain::PlanarSeries series = gr::coarsegrain::read_planar_series(f.id(), group);
  g.series_time = series.time;
  if (series.bins.bin_length != 1) throw std::runtime_error(file + ": the tests read every snapshot (bin length 1)");
  g.series_values = series.bins.means;
  g.series_dims = {series.snapshots(), series.grid.count, gr::coarsegrain::kPlanarComponents};
  h5::Handle grp = h5::open_group(f.id(), group);
  g.start = h5::read_integer_attribute(grp.id(), "start_snapshot");
  g.snapshots_used = h5::read_integer_attribute(grp.id(), "snapshots_used");
  g.averaging_time = h5::read_double_attribute(grp.id(), "averaging_time");
  g.wall_bottom = h5::read_double_attribute(grp.id(), "wall_bottom");
  g.wall_top = h5::read_double_attribute(grp.id(), "wall_top");
  return g;
}

inline std::vector<double> read_timeseries(const std::string& run_file, const std::string& name) {
  h5::File f(run_file, h5::Mode::ReadOnly);
  return h5::read_array<double>(f.id(), "timeseries/" + name);
}

}  // namespace gr::testing::cg
