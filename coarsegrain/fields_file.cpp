#include "coarsegrain/fields_file.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "common/hdf5_file.hpp"

namespace gr::cg {

void write_planar_group(h5::Location loc, const std::string& group, const PlanarProfiles& p, const PlanarSeries& s,
                        bool with_series) {
  h5::Handle g = h5::ensure_group(loc, group);
  const h5::Size nk = p.z.size();
  h5::write_array(g.id(), "z", p.z, {nk});
  {
    h5::Handle d = h5::open_dataset(g.id(), "z");
    h5::write_attribute(d.id(), "unit", std::string("d"));
    h5::write_attribute(d.id(), "description", std::string("plane heights z_k"));
  }
  for (const auto& f : p.fields) {
    h5::write_array(g.id(), f.name, f.value, {nk});
    h5::write_array(g.id(), f.name + "_error", f.error, {nk});
    for (const std::string& name : {f.name, f.name + "_error"}) {
      h5::Handle d = h5::open_dataset(g.id(), name);
      h5::write_attribute(d.id(), "unit", f.unit);
      h5::write_attribute(d.id(), "description",
                          name == f.name ? f.description
                                         : "standard error (block jackknife over the steady snapshots) of " + f.name);
    }
  }
  h5::write_array(g.id(), "cut", p.cut, {nk});
  {
    h5::Handle d = h5::open_dataset(g.id(), "cut");
    h5::write_attribute(d.id(), "description",
                        std::string("bit flags; a point is kept where cut == 0: 1 total local shear < 1, "
                                    "2 phi < 0.4, 4 closer than 3 d to a wall, 8 P <= 0"));
  }
  h5::write_attribute(g.id(), "start_snapshot", static_cast<long long>(p.start));
  h5::write_attribute(g.id(), "start_time", s.time.empty() ? 0.0 : s.time[p.start]);
  h5::write_attribute(g.id(), "start_method",
                      std::string("Chodera 2016 (J. Chem. Theory Comput. 12, 1799): maximal effective sample "
                                  "count, latest over the indicators"));
  h5::write_attribute(g.id(), "start_indicator", p.start_indicator);
  h5::write_attribute(g.id(), "steady_state_doubtful", static_cast<long long>(p.steady_state_doubtful ? 1 : 0));
  h5::write_attribute(g.id(), "snapshots_used", static_cast<long long>(p.snapshots_used));
  h5::write_attribute(g.id(), "snapshots_total", static_cast<long long>(s.snapshots()));
  h5::write_attribute(g.id(), "jackknife_blocks", static_cast<long long>(p.blocks));
  h5::write_attribute(g.id(), "statistical_inefficiency", p.inefficiency);
  h5::write_attribute(g.id(), "averaging_time", p.averaging_time);
  h5::write_attribute(g.id(), "wall_bottom", p.wall_bottom);
  h5::write_attribute(g.id(), "wall_top", p.wall_top);
  h5::write_attribute(g.id(), "plane_spacing", s.grid.spacing);
  if (with_series) write_planar_series(loc, group, s);
}

void write_planar_series(h5::Location loc, const std::string& group, const PlanarSeries& s) {
  h5::Handle g = h5::ensure_group(loc, group);
  h5::write_array(g.id(), "series/time", s.time, {s.time.size()});
  h5::write_array(g.id(), "series/values", s.values, {s.snapshots(), s.grid.count, kPlanarComponents});
  h5::Handle sg = h5::ensure_group(g.id(), "series");
  std::vector<std::string> names;
  for (std::size_t c = 0; c < kPlanarComponents; ++c) names.push_back(planar_component_name(c));
  h5::write_attribute(sg.id(), "components", names);
  h5::write_attribute(sg.id(), "z0", s.grid.z0);
  h5::write_attribute(sg.id(), "spacing", s.grid.spacing);
  h5::write_attribute(sg.id(), "dimension", static_cast<long long>(s.dimension));
  h5::write_attribute(sg.id(), "area", s.area);
  h5::write_attribute(sg.id(), "periodic_z", static_cast<long long>(s.periodic_z ? 1 : 0));
}

PlanarProfiles read_planar_profiles(h5::Location loc, const std::string& group) {
  PlanarProfiles p;
  if (!h5::exists(loc, group + "/z")) throw IoError("no planar profiles at " + group);
  h5::Handle g = h5::open_group(loc, group);
  p.z = h5::read_array<double>(g.id(), "z");
  for (const char* name : {"phi", "vx", "Txx", "Tyy", "Tzz", "sigma_xz", "sigma_zz", "sigma_xx", "P", "tau",
                           "gamma_dot", "mu", "I", "Theta"}) {
    Profile f;
    f.name = name;
    f.value = h5::read_array<double>(g.id(), name);
    f.error = h5::read_array<double>(g.id(), std::string(name) + "_error");
    p.fields.push_back(std::move(f));
  }
  p.cut = h5::read_array<std::uint8_t>(g.id(), "cut");
  p.start = static_cast<std::size_t>(h5::read_integer_attribute(g.id(), "start_snapshot"));
  p.start_indicator = h5::read_string_attribute(g.id(), "start_indicator");
  p.steady_state_doubtful = h5::has_attribute(g.id(), "steady_state_doubtful") &&
                            h5::read_integer_attribute(g.id(), "steady_state_doubtful") != 0;
  p.snapshots_used = static_cast<std::size_t>(h5::read_integer_attribute(g.id(), "snapshots_used"));
  p.blocks = static_cast<std::size_t>(h5::read_integer_attribute(g.id(), "jackknife_blocks"));
  p.inefficiency = h5::read_double_attribute(g.id(), "statistical_inefficiency");
  p.averaging_time = h5::read_double_attribute(g.id(), "averaging_time");
  p.wall_bottom = h5::read_double_attribute(g.id(), "wall_bottom");
  p.wall_top = h5::read_double_attribute(g.id(), "wall_top");
  return p;
}

PlanarSeries read_planar_series(h5::Location loc, const std::string& group) {
  PlanarSeries s;
  const std::string sg_path = group + "/series";
  h5::Handle sg = h5::open_group(loc, sg_path);
  if (!sg) throw IoError("no coarse-graining series at " + sg_path);
  s.grid.z0 = h5::read_double_attribute(sg.id(), "z0");
  s.grid.spacing = h5::read_double_attribute(sg.id(), "spacing");
  s.dimension = static_cast<int>(h5::read_integer_attribute(sg.id(), "dimension"));
  s.area = h5::read_double_attribute(sg.id(), "area");
  s.periodic_z = h5::read_integer_attribute(sg.id(), "periodic_z") != 0;
  s.time = h5::read_array<double>(sg.id(), "time");
  std::vector<h5::Size> dims;
  s.values = h5::read_array<double>(sg.id(), "values", &dims);
  if (dims.size() != 3 || dims[2] != kPlanarComponents || dims[0] != s.time.size())
    throw IoError("coarse-graining series at " + sg_path + " has an unexpected shape");
  s.grid.count = dims[1];
  return s;
}

void write_line_group(h5::Location loc, const std::string& group, const LineFields& p, const LineSeries& s,
                      bool with_series) {
  h5::Handle g = h5::ensure_group(loc, group);
  const LineGrid& grid = s.grid;
  std::vector<double> y(grid.ny), z(grid.nz);
  for (std::size_t j = 0; j < grid.ny; ++j) y[j] = grid.y(j);
  for (std::size_t k = 0; k < grid.nz; ++k) z[k] = grid.z(k);
  h5::write_array(g.id(), "y", y, {grid.ny});
  h5::write_array(g.id(), "z", z, {grid.nz});
  for (const auto& f : p.fields) {
    h5::write_array(g.id(), f.name, f.value, {grid.ny, grid.nz});
    h5::write_array(g.id(), f.name + "_error", f.error, {grid.ny, grid.nz});
    for (const std::string& name : {f.name, f.name + "_error"}) {
      h5::Handle d = h5::open_dataset(g.id(), name);
      h5::write_attribute(d.id(), "unit", f.unit);
      h5::write_attribute(d.id(), "description", name == f.name ? f.description : "block-jackknife standard error of " + f.name);
    }
  }
  h5::write_array(g.id(), "cut", p.cut, {grid.ny, grid.nz});
  h5::write_attribute(g.id(), "start_snapshot", static_cast<long long>(p.start));
  h5::write_attribute(g.id(), "start_indicator", p.start_indicator);
  h5::write_attribute(g.id(), "snapshots_used", static_cast<long long>(p.snapshots_used));
  h5::write_attribute(g.id(), "jackknife_blocks", static_cast<long long>(p.blocks));
  h5::write_attribute(g.id(), "statistical_inefficiency", p.inefficiency);
  h5::write_attribute(g.id(), "averaging_time", p.averaging_time);
  h5::write_attribute(g.id(), "floor", p.floor);
  h5::write_attribute(g.id(), "basis", std::string("Depken et al. 2007 shearing-plane basis: n = grad<v_x>/|grad<v_x>|"));
  if (with_series) write_line_series(loc, group, s);
}

void write_line_series(h5::Location loc, const std::string& group, const LineSeries& s) {
  h5::Handle g = h5::ensure_group(loc, group);
  h5::write_array(g.id(), "series/time", s.time, {s.time.size()});
  h5::write_array(g.id(), "series/values", s.values, {s.snapshots(), s.grid.lines(), kLineComponents});
  h5::Handle sg = h5::ensure_group(g.id(), "series");
  std::vector<std::string> names;
  for (std::size_t c = 0; c < kLineComponents; ++c) names.push_back(line_component_name(c));
  h5::write_attribute(sg.id(), "components", names);
  h5::write_attribute(sg.id(), "ny", static_cast<long long>(s.grid.ny));
  h5::write_attribute(sg.id(), "nz", static_cast<long long>(s.grid.nz));
  h5::write_attribute(sg.id(), "Ly", s.grid.Ly);
  h5::write_attribute(sg.id(), "z0", s.grid.z0);
  h5::write_attribute(sg.id(), "dz", s.grid.dz);
  h5::write_attribute(sg.id(), "Lx", s.Lx);
  h5::write_attribute(sg.id(), "floor", s.floor);
}

LineSeries read_line_series(h5::Location loc, const std::string& group) {
  LineSeries s;
  const std::string sg_path = group + "/series";
  h5::Handle sg = h5::open_group(loc, sg_path);
  if (!sg) throw IoError("no line series at " + sg_path);
  s.grid.ny = static_cast<std::size_t>(h5::read_integer_attribute(sg.id(), "ny"));
  s.grid.nz = static_cast<std::size_t>(h5::read_integer_attribute(sg.id(), "nz"));
  s.grid.Ly = h5::read_double_attribute(sg.id(), "Ly");
  s.grid.z0 = h5::read_double_attribute(sg.id(), "z0");
  s.grid.dz = h5::read_double_attribute(sg.id(), "dz");
  s.Lx = h5::read_double_attribute(sg.id(), "Lx");
  s.floor = h5::read_double_attribute(sg.id(), "floor");
  s.time = h5::read_array<double>(sg.id(), "time");
  s.values = h5::read_array<double>(sg.id(), "values");
  if (s.values.size() != s.time.size() * s.grid.lines() * kLineComponents)
    throw IoError("line series at " + sg_path + " has an unexpected size");
  return s;
}

void write_planar_csv(const std::string& path, const PlanarProfiles& p) {
  {
    std::ofstream o(partial_name(path));
    o << "z";
    for (const auto& f : p.fields) o << "," << f.name << "," << f.name << "_error";
    o << ",cut\n";
    char buf[32];
    for (std::size_t k = 0; k < p.z.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.6g", p.z[k]);
      o << buf;
      for (const auto& f : p.fields) {
        std::snprintf(buf, sizeof buf, ",%.9g", f.value[k]);
        o << buf;
        std::snprintf(buf, sizeof buf, ",%.3g", f.error[k]);
        o << buf;
      }
      o << "," << static_cast<int>(p.cut[k]) << "\n";
    }
    if (!o) throw IoError(path + ": write failed");
  }
  commit_partial(path);
}

std::string planar_summary(const PlanarProfiles& p) {
  std::ostringstream o;
  char line[256];
  std::snprintf(line, sizeof line,
                "steady from snapshot %zu (%s), %zu snapshots averaged over %.4g t0, g = %.3g, %zu jackknife blocks\n",
                p.start, p.start_indicator.c_str(), p.snapshots_used, p.averaging_time, p.inefficiency, p.blocks);
  o << line;
  if (p.steady_state_doubtful)
    o << "WARNING: the transient detection hit its search limit (3/4 of the series): the run may not have "
         "reached steady state; run longer\n";
  std::size_t kept = 0;
  for (auto c : p.cut) kept += c == 0;
  std::snprintf(line, sizeof line, "%zu of %zu planes kept (walls at z = %.3g and %.3g)\n", kept, p.z.size(),
                p.wall_bottom, p.wall_top);
  o << line;
  o << "      z      phi           vx            P           mu            I        Theta  cut\n";
  const auto &phi = p.field("phi"), &vx = p.field("vx"), &P = p.field("P"), &mu = p.field("mu"), &I = p.field("I"),
             &Th = p.field("Theta");
  const std::size_t step = std::max<std::size_t>(1, p.z.size() / 24);
  for (std::size_t k = 0; k < p.z.size(); k += step) {
    std::snprintf(line, sizeof line, "%7.2f  %6.3f  %11.4g  %11.4g  %6.3f±%-5.3f  %10.3g  %10.3g  %s\n", p.z[k],
                  phi.value[k], vx.value[k], P.value[k], mu.value[k], mu.error[k], I.value[k], Th.value[k],
                  p.cut[k] ? "cut" : "");
    o << line;
  }
  return o.str();
}

}  // namespace gr::cg
