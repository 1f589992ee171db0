#include "coarsegrain/fields_file.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <fstream>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "common/hdf5_file.hpp"

namespace gr::coarsegrain {
namespace {

void describe(h5::Location loc, const std::string& path, const std::string& unit, const std::string& description) {
  const h5::Handle d = h5::open_dataset(loc, path);
  h5::write_attribute(d.id(), "unit", unit);
  h5::write_attribute(d.id(), "description", description);
}

const char* error_description() {
  return "standard error (block jackknife over the steady snapshots, correlation-aware) of ";
}

// The cut flags: unit "1", the bits as CF-style flag_masks / flag_meanings.
void write_cut(h5::Location g, const std::vector<std::uint8_t>& cut, const h5::Dims& dims, bool lines) {
  h5::write_array(g, "cut", cut, dims);
  describe(g, "cut", "1",
           "bit flags (CutFlag of coarsegrain/planar_profiles.hpp); a point is kept only where cut == 0: 1 total "
           "local shear gamma_dot x averaging time < 1, 2 phi < 0.4, 4 closer than 3 d to a wall surface" +
               std::string(lines ? " (the floor)" : "") + ", 8 P <= 0 (mu, I, Theta reported as 0)");
  const h5::Handle d = h5::open_dataset(g, "cut");
  h5::write_attribute(d.id(), "flag_masks", std::vector<std::int32_t>{kCutLowShear, kCutDilute, kCutNearWall,
                                                                      kCutNoPressure});
  h5::write_attribute(d.id(), "flag_meanings",
                      std::vector<std::string>{"low_shear: total local shear gamma_dot x averaging_time < 1",
                                               "dilute: phi < 0.4",
                                               lines ? "near_wall: closer than 3 d to the floor surface"
                                                     : "near_wall: closer than 3 d to a wall surface",
                                               "no_pressure: P <= 0"});
}

void write_profiles(h5::Location g, const std::vector<Profile>& fields, const h5::Dims& dims) {
  for (const auto& f : fields) {
    h5::write_array(g, f.name, f.value, dims);
    h5::write_array(g, f.name + "_error", f.error, dims);
    describe(g, f.name, f.unit, f.description);
    describe(g, f.name + "_error", f.unit, error_description() + f.name);
  }
}

// Unit and meaning of a series component (per snapshot and plane or line).
struct ComponentDoc {
  std::string unit, description;
};

ComponentDoc planar_component_doc(std::size_t c, int dimension) {
  if (c == kWeight)
    return {dimension == 3 ? "d+2" : "d",
            "sum of the free particles' cross-sections with the plane (area in 3D, chord length in 2D)"};
  if (c == kPhi) return {"1", "packing fraction of the plane"};
  if (c >= kVx && c <= kVz) return {"d t0-1", std::string("instantaneous velocity ") + planar_component_name(c)};
  if (c >= kTxx && c <= kTyz)
    return {"d+2 t0-2", std::string("instantaneous temperature ") + planar_component_name(c) +
                            " about the plane's velocity (the paper's definition)"};
  if (c == kTxxCentre)
    return {"d+2 t0-2",
            "instantaneous temperature T_xx about the mean velocity at each particle's own centre, interpolated "
            "linearly between this snapshot's plane velocities"};
  if (c >= kSxx && c <= kSyz)
    return {"P0", std::string("instantaneous total stress ") + planar_component_name(c) +
                      " (tension positive, kinetic + symmetrised contact)"};
  if (c == kWallBottom) return {"d", "bottom wall surface (highest bottom-wall particle top), the same on every plane"};
  if (c == kVxBinVariance)
    return {"d+2 t0-2", "phi-weighted variance of the plane's instantaneous v_x over the bin's snapshots (0 for a bin of one)"};
  return {"d", "top wall surface (lowest top-wall particle bottom), the same on every plane"};
}

ComponentDoc line_component_doc(std::size_t c) {
  if (c == kLWeight) return {"d", "sum of the free particles' overlap lengths with the line"};
  if (c == kLPhi) return {"1", "packing fraction of the line"};
  if (c >= kLVx && c <= kLVz) return {"d t0-1", std::string("instantaneous velocity ") + line_component_name(c)};
  if (c >= kLTxx && c <= kLTyz)
    return {"d+2 t0-2", std::string("instantaneous temperature ") + line_component_name(c) +
                            " about the line's velocity"};
  return {"P0", std::string("instantaneous total stress ") + line_component_name(c) +
                    " (tension positive, kinetic + symmetrised contact)"};
}

// One dataset per component, [snapshot][points...], from [snapshot][point][component].
void write_components(h5::Location sg, const std::vector<double>& values, std::size_t ncomp, const h5::Dims& dims,
                      const std::function<const char*(std::size_t)>& name,
                      const std::function<ComponentDoc(std::size_t)>& doc) {
  std::size_t rows = 1;
  for (auto n : dims) rows *= static_cast<std::size_t>(n);
  std::vector<double> column(rows);
  for (std::size_t c = 0; c < ncomp; ++c) {
    for (std::size_t r = 0; r < rows; ++r) column[r] = values[r * ncomp + c];
    h5::write_array(sg, name(c), column, dims);
    const ComponentDoc d = doc(c);
    describe(sg, name(c), d.unit, d.description);
  }
}

// A component absent from the file (optional(c), one added after the file
// was written) reads as zeros.
std::vector<double> read_components(h5::Location sg, std::size_t ncomp, const h5::Dims& dims,
                                    const std::function<const char*(std::size_t)>& name,
                                    const std::function<bool(std::size_t)>& optional = {}) {
  // The stored shape first: the buffer below is sized from `dims`, which a
  // damaged attribute could make absurd.
  if (h5::shape(sg, name(0)) != dims)
    throw IoError(h5::file_name(sg) + ": damaged fields file: " + name(0) +
                  ": its shape does not match the series' snapshot and grid counts");
  std::size_t rows = 1;
  for (auto n : dims) rows *= static_cast<std::size_t>(n);
  std::vector<double> values(rows * ncomp);
  for (std::size_t c = 0; c < ncomp; ++c) {
    if (optional && optional(c) && !h5::exists(sg, name(c))) continue;
    const std::vector<double> column = h5::read_array_shaped<double>(sg, name(c), dims);
    for (std::size_t r = 0; r < rows; ++r) values[r * ncomp + c] = column[r];
  }
  return values;
}

void write_time(h5::Location sg, const std::vector<double>& time) {
  h5::write_array(sg, "time", time, {time.size()});
  describe(sg, "time", "t0", "production time of each snapshot (since the end of compaction)");
}

// A required /case attribute; absent or of the wrong type: InputError naming the file.
template <class Read>
auto required(h5::Location g, const std::string& file, const std::string& name, Read read) {
  if (!h5::has_attribute(g, name)) throw InputError(file, 0, "/case", "attribute " + name + " is missing");
  try {
    return read(g, name);
  } catch (const IoError& e) {
    throw InputError(file, 0, "/case", "attribute " + name + ": " + e.what());
  }
}

std::string required_string(h5::Location g, const std::string& file, const std::string& name) {
  return required(g, file, name, h5::read_string_attribute);
}

double required_double(h5::Location g, const std::string& file, const std::string& name) {
  const double v = required(g, file, name, h5::read_double_attribute);
  if (!std::isfinite(v)) throw InputError(file, 0, "/case", "attribute " + name + " is not finite");
  return v;
}

long long required_integer(h5::Location g, const std::string& file, const std::string& name) {
  return required(g, file, name, h5::read_integer_attribute);
}

// Series checks: a damaged series is an IoError naming the file and dataset
// (exit 4), caught before it sizes a grid or indexes a snapshot.
[[noreturn]] void damaged_series(h5::Location loc, const std::string& dataset, const std::string& what) {
  throw IoError(h5::file_name(loc) + ": damaged fields file: " + dataset + ": " + what);
}

void require_finite(h5::Location loc, const std::string& dataset, const std::vector<double>& v) {
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k]))
      damaged_series(loc, dataset, "non-finite value at index " + std::to_string(k));
}

// Snapshot times: finite and strictly increasing.
void require_times(h5::Location loc, const std::string& dataset, const std::vector<double>& t) {
  require_finite(loc, dataset, t);
  for (std::size_t k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1])) damaged_series(loc, dataset, "times not increasing at snapshot " + std::to_string(k));
}

double positive_attribute(h5::Handle& g, h5::Location loc, const std::string& group, const char* name) {
  const double v = h5::read_double_attribute(g.id(), name);
  if (!(v > 0) || !std::isfinite(v)) damaged_series(loc, group + "@" + name, "not a positive finite number");
  return v;
}

double finite_attribute(h5::Handle& g, h5::Location loc, const std::string& group, const char* name) {
  const double v = h5::read_double_attribute(g.id(), name);
  if (!std::isfinite(v)) damaged_series(loc, group + "@" + name, "not finite");
  return v;
}

// The shape (rows, points...) of `rows` rows of a series.
h5::Dims rows_of(std::size_t rows, const h5::Dims& point_dims) {
  h5::Dims d{static_cast<h5::Size>(rows)};
  d.insert(d.end(), point_dims.begin(), point_dims.end());
  return d;
}

// A series' bins (snapshot_bins.hpp): one dataset per component [bin][points...]
// of the bins' means, their snapshot counts, and the open bin's raw rows
// (group `pending`, the same layout) that a checkpoint continues.
void write_bins(h5::Location sg, const SnapshotBins& b, std::size_t ncomp, const h5::Dims& point_dims,
                const std::function<const char*(std::size_t)>& name,
                const std::function<ComponentDoc(std::size_t)>& doc) {
  write_components(sg, b.means, ncomp, rows_of(b.bins(), point_dims), name, doc);
  h5::write_array(sg, "bin_count", b.counts, {b.bins()});
  describe(sg, "bin_count", "1", "snapshots averaged in each bin (bin_length; the last bin of a run perhaps fewer)");
  h5::write_attribute(sg, "bin_length", static_cast<long long>(b.bin_length));
  if (b.pending_rows() > 0) {
    const h5::Handle pg = h5::ensure_group(sg, "pending");
    write_components(pg.id(), b.pending, ncomp, rows_of(b.pending_rows(), point_dims), name, doc);
  }
}

// Reads what write_bins wrote, checked against the snapshot count; a file
// written before the bins (no bin_count) holds one bin per snapshot.
SnapshotBins read_bins(h5::Location loc, h5::Location sg, const std::string& sg_path, std::size_t ncomp,
                       const h5::Dims& point_dims, std::size_t snapshots,
                       const std::function<const char*(std::size_t)>& name,
                       const std::function<bool(std::size_t)>& optional) {
  SnapshotBins b;
  std::size_t points = 1;
  for (auto n : point_dims) points *= static_cast<std::size_t>(n);
  b.row_size = points * ncomp;
  if (!h5::exists(sg, "bin_count")) {
    b.counts.assign(snapshots, 1);
  } else {
    const long long length = h5::read_integer_attribute(sg, "bin_length");
    if (length < 1 || length > 1000000000LL)
      damaged_series(loc, sg_path + "@bin_length", std::to_string(length) + ", outside [1, 1e9]");
    b.bin_length = static_cast<std::size_t>(length);
    h5::Dims d;
    b.counts = h5::read_array<std::uint32_t>(sg, "bin_count", &d);
    std::size_t total = 0;
    for (std::size_t i = 0; i < b.counts.size(); ++i) {
      const bool last = i + 1 == b.counts.size();
      if (b.counts[i] < 1 || b.counts[i] > b.bin_length || (!last && b.counts[i] != b.bin_length))
        damaged_series(loc, sg_path + "/bin_count", "bin " + std::to_string(i) + " holds " +
                                                        std::to_string(b.counts[i]) + " snapshots");
      total += b.counts[i];
    }
    if (h5::exists(sg, "pending")) {
      const h5::Handle pg = h5::open_group(sg, "pending");
      const h5::Dims pd = h5::shape(pg.id(), name(1));
      if (pd.empty() || pd[0] < 1 || pd[0] >= b.bin_length || (!b.counts.empty() && b.counts.back() != b.bin_length))
        damaged_series(loc, sg_path + "/pending", "not an open bin after full ones");
      b.pending = read_components(pg.id(), ncomp, rows_of(pd[0], point_dims), name, optional);
      total += pd[0];
    }
    if (total != snapshots)
      damaged_series(loc, sg_path + "/bin_count", std::to_string(total) + " snapshots in the bins, " +
                                                      std::to_string(snapshots) + " times");
  }
  b.means = read_components(sg, ncomp, rows_of(b.counts.size(), point_dims), name, optional);
  return b;
}

// The per-snapshot transient indicators: one dataset per indicator under
// `indicators` (its name with underscores, its unit), [snapshot].
struct IndicatorDoc {
  const char* name;
  const char* unit;
};

std::string dataset_name(const char* name) {
  std::string n = name;
  for (char& ch : n)
    if (ch == ' ') ch = '_';
  return n;
}

void write_indicators(h5::Location sg, const std::vector<double>& v, const std::vector<IndicatorDoc>& docs) {
  const std::size_t n = docs.size(), ns = v.size() / n;
  std::vector<double> column(ns);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t t = 0; t < ns; ++t) column[t] = v[t * n + i];
    const std::string path = std::string("indicators/") + dataset_name(docs[i].name);
    h5::write_array(sg, path, column, {ns});
    describe(sg, path, docs[i].unit,
             std::string("transient indicator at every snapshot: ") + docs[i].name + " (coarse-graining.md)");
  }
}

// Reads them back; false when the series predates them.
bool read_indicators(h5::Location loc, h5::Location sg, const std::string& sg_path, std::size_t snapshots,
                     const std::vector<IndicatorDoc>& docs, std::vector<double>* out) {
  if (!h5::exists(sg, "indicators")) return false;
  const std::size_t n = docs.size();
  out->assign(snapshots * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string path = std::string("indicators/") + dataset_name(docs[i].name);
    const std::vector<double> column = h5::read_array_shaped<double>(sg, path, {snapshots});
    require_finite(loc, sg_path + "/" + path, column);
    for (std::size_t t = 0; t < snapshots; ++t) (*out)[t * n + i] = column[t];
  }
  return true;
}

const std::vector<IndicatorDoc>& planar_indicator_docs() {
  static const std::vector<IndicatorDoc> d = {{planar_indicator_name(kSlopeIndicator), "t0-1"},
                                              {planar_indicator_name(kShearStressIndicator), "P0"},
                                              {planar_indicator_name(kTemperatureIndicator), "d+2 t0-2"},
                                              {planar_indicator_name(kPackingIndicator), "1"}};
  return d;
}

const std::vector<IndicatorDoc>& line_indicator_docs() {
  static const std::vector<IndicatorDoc> d = {{line_indicator_name(kSpeedIndicator), "d t0-1"},
                                              {line_indicator_name(kLinePackingIndicator), "1"}};
  return d;
}

}  // namespace

bool has_planar_fields(h5::Location file) { return h5::exists(file, std::string(kPlanarGroup) + "/z"); }
bool has_line_fields(h5::Location file) { return h5::exists(file, std::string(kLinesGroup) + "/Theta"); }

CaseInfo read_case_info(h5::Location file) {
  const std::string path = h5::file_name(file);
  if (!h5::exists(file, kCaseGroup))
    throw InputError(path, 0, "/case",
                     "no case group: not a dem-run run file or a cg output of one (files of the older layout, "
                     "/planar or /lines with run_case_text, are rewritten by tools/migrate_fields_layout.py)");
  const h5::Handle g = h5::open_group(file, kCaseGroup);
  CaseInfo c;
  for (const char* name : {"text", "effective"})
    if (!h5::exists(g.id(), name)) throw InputError(path, 0, "/case", std::string("dataset ") + name + " is missing");
  c.text = h5::read_string(g.id(), "text");
  c.effective = h5::read_string(g.id(), "effective");
  c.source = required_string(g.id(), path, "source");
  c.dem_version = required_string(g.id(), path, "dem_version");
  const long long seed = required_integer(g.id(), path, "seed");
  if (seed < 0) throw InputError(path, 0, "/case", "seed is negative");
  c.seed = static_cast<std::uint64_t>(seed);
  const long long dimension = required_integer(g.id(), path, "dimension");
  if (dimension != 2 && dimension != 3)
    throw InputError(path, 0, "/case", "dimension is " + std::to_string(dimension) + ", not 2 or 3");
  c.dimension = static_cast<int>(dimension);
  c.geometry = required_string(g.id(), path, "geometry");
  if (c.geometry.empty()) throw InputError(path, 0, "/case", "geometry is empty");
  c.mu_p = required_double(g.id(), path, "mu_p");
  if (c.mu_p < 0) throw InputError(path, 0, "/case", "mu_p is negative");
  c.Lx = required_double(g.id(), path, "Lx");
  const std::pair<const char*, std::optional<double>*> optional[] = {
      {"Ly", &c.Ly},       {"P_wall", &c.P_wall},       {"V_wall", &c.V_wall},         {"G", &c.G},
      {"theta_deg", &c.theta_deg}, {"tan_theta", &c.tan_theta}, {"shear_rate", &c.shear_rate}};
  for (const auto& [name, value] : optional)
    if (h5::has_attribute(g.id(), name)) *value = required_double(g.id(), path, name);
  return c;
}

void copy_case_group(h5::Location from, h5::Location to) { write_case_group(to, read_case_info(from)); }

void write_planar_group(h5::Location loc, const std::string& group, const PlanarProfiles& p, const PlanarSeries& s,
                        bool with_series) {
  h5::Handle g = h5::ensure_group(loc, group);
  const h5::Size nk = p.z.size();
  h5::write_array(g.id(), "z", p.z, {nk});
  describe(g.id(), "z", "d", "plane heights z_k = z0 + k h");
  write_profiles(g.id(), p.fields, {nk});
  write_cut(g.id(), p.cut, {nk}, false);
  h5::write_attribute(g.id(), "units",
                      std::string("start_time, averaging_time: t0; wall_bottom, wall_top, plane_spacing: d; "
                                  "the other attributes: 1"));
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
  h5::Handle sg = h5::ensure_group(loc, group + "/series");
  write_time(sg.id(), s.time);
  write_bins(sg.id(), s.bins, kPlanarComponents, {s.grid.count}, planar_component_name,
             [&](std::size_t c) { return planar_component_doc(c, s.dimension); });
  write_indicators(sg.id(), s.indicators, planar_indicator_docs());
  std::vector<std::string> names;
  for (std::size_t c = 0; c < kPlanarComponents; ++c) names.push_back(planar_component_name(c));
  h5::write_attribute(sg.id(), "components", names);
  h5::write_attribute(sg.id(), "units",
                      std::string(s.dimension == 3 ? "z0, spacing: d; area: d+2" : "z0, spacing: d; area: d"));
  h5::write_attribute(sg.id(), "z0", s.grid.z0);
  h5::write_attribute(sg.id(), "spacing", s.grid.spacing);
  h5::write_attribute(sg.id(), "dimension", static_cast<long long>(s.dimension));
  h5::write_attribute(sg.id(), "area", s.area);
  h5::write_attribute(sg.id(), "periodic_z", static_cast<long long>(s.periodic_z ? 1 : 0));
}

PlanarProfiles read_planar_profiles(h5::Location loc, const std::string& group) {
  PlanarProfiles p;
  if (!h5::exists(loc, group + "/z")) throw IoError(h5::file_name(loc) + ": no planar profiles at " + group);
  h5::Handle g = h5::open_group(loc, group);
  p.z = h5::read_array<double>(g.id(), "z");
  // The centre and collective temperatures came later than the other profiles:
  // files written before lack them and are still read.
  const std::vector<std::pair<const char*, bool>> names = {
      {"phi", true}, {"vx", true}, {"Txx", true}, {"Tyy", true}, {"Tzz", true}, {"sigma_xz", true},
      {"sigma_zz", true}, {"sigma_xx", true}, {"P", true}, {"tau", true}, {"gamma_dot", true}, {"mu", true},
      {"I", true}, {"Theta", true}, {"Txx_centre", false}, {"vx_variance", false}, {"Theta_centre", false},
      {"Theta_collective", false}};
  for (const auto& [name, required] : names) {
    if (!required && !h5::exists(g.id(), name)) continue;
    Profile f;
    f.name = name;
    f.value = h5::read_array_shaped<double>(g.id(), name, {p.z.size()});
    f.error = h5::read_array_shaped<double>(g.id(), std::string(name) + "_error", {p.z.size()});
    p.fields.push_back(std::move(f));
  }
  p.cut = h5::read_array_shaped<std::uint8_t>(g.id(), "cut", {p.z.size()});
  p.start = static_cast<std::size_t>(h5::read_integer_attribute(g.id(), "start_snapshot"));
  p.start_indicator = h5::read_string_attribute(g.id(), "start_indicator");
  p.steady_state_doubtful = h5::read_integer_attribute(g.id(), "steady_state_doubtful") != 0;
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
  if (!h5::exists(loc, sg_path))
    throw IoError(h5::file_name(loc) + ": no coarse-graining series at " + sg_path);
  h5::Handle sg = h5::open_group(loc, sg_path);
  s.grid.z0 = finite_attribute(sg, loc, sg_path, "z0");
  s.grid.spacing = positive_attribute(sg, loc, sg_path, "spacing");
  const long long dimension = h5::read_integer_attribute(sg.id(), "dimension");
  if (dimension != 2 && dimension != 3) damaged_series(loc, sg_path + "@dimension", std::to_string(dimension) + ", not 2 or 3");
  s.dimension = static_cast<int>(dimension);
  s.area = positive_attribute(sg, loc, sg_path, "area");
  const long long periodic = h5::read_integer_attribute(sg.id(), "periodic_z");
  if (periodic != 0 && periodic != 1) damaged_series(loc, sg_path + "@periodic_z", std::to_string(periodic) + ", not 0 or 1");
  s.periodic_z = periodic != 0;
  s.time = h5::read_array<double>(sg.id(), "time");
  require_times(loc, sg_path + "/time", s.time);
  if (!h5::exists(sg.id(), planar_component_name(kTxxCentre)))
    throw IoError(h5::file_name(loc) + ": the coarse-graining series at " + sg_path +
                  " predates the centre temperature (no Txx_centre): it cannot be re-derived; its stored fields "
                  "are still readable, or rerun the case");
  const h5::Dims dims = h5::shape(sg.id(), planar_component_name(kPhi));
  if (dims.size() != 2 || dims[1] == 0) damaged_series(loc, sg_path + "/phi", "not a [bin][plane] array");
  s.grid.count = dims[1];
  s.bins = read_bins(loc, sg.id(), sg_path, kPlanarComponents, {dims[1]}, s.time.size(), planar_component_name,
                     [](std::size_t c) { return c == kVxBinVariance; });
  require_finite(loc, sg_path, s.bins.means);
  require_finite(loc, sg_path + "/pending", s.bins.pending);
  if (!read_indicators(loc, sg.id(), sg_path, s.time.size(), planar_indicator_docs(), &s.indicators)) {
    // Written before the bins: one bin per snapshot.
    for (std::size_t t = 0; t < s.time.size(); ++t) {
      const std::vector<double> ind = planar_indicators(s.grid, &s.bins.means[t * s.bins.row_size]);
      s.indicators.insert(s.indicators.end(), ind.begin(), ind.end());
    }
  }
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
  describe(g.id(), "y", "d", "line positions y_j = (j + 1/2) Ly / ny (y periodic); first index of the fields");
  h5::write_array(g.id(), "z", z, {grid.nz});
  describe(g.id(), "z", "d", "line heights z_k = z0 + (k + 1/2) dz, z0 the floor surface; second index of the fields");
  write_profiles(g.id(), p.fields, {grid.ny, grid.nz});
  write_cut(g.id(), p.cut, {grid.ny, grid.nz}, true);
  h5::write_attribute(g.id(), "units", std::string("averaging_time: t0; floor: d; the other attributes: 1"));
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
  h5::Handle sg = h5::ensure_group(loc, group + "/series");
  write_time(sg.id(), s.time);
  write_bins(sg.id(), s.bins, kLineComponents, {s.grid.ny, s.grid.nz}, line_component_name, line_component_doc);
  write_indicators(sg.id(), s.indicators, line_indicator_docs());
  std::vector<std::string> names;
  for (std::size_t c = 0; c < kLineComponents; ++c) names.push_back(line_component_name(c));
  h5::write_attribute(sg.id(), "components", names);
  h5::write_attribute(sg.id(), "units", std::string("Ly, z0, dz, Lx, floor: d; ny, nz: 1"));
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
  if (!h5::exists(loc, sg_path)) throw IoError(h5::file_name(loc) + ": no line series at " + sg_path);
  h5::Handle sg = h5::open_group(loc, sg_path);
  // The line counts size every array: bounded before they are used.
  for (const char* n : {"ny", "nz"}) {
    const long long v = h5::read_integer_attribute(sg.id(), n);
    if (v < 1 || v > 100000) damaged_series(loc, sg_path + "@" + n, std::to_string(v) + " lines, outside [1, 100000]");
    (n[1] == 'y' ? s.grid.ny : s.grid.nz) = static_cast<std::size_t>(v);
  }
  s.grid.Ly = positive_attribute(sg, loc, sg_path, "Ly");
  s.grid.z0 = finite_attribute(sg, loc, sg_path, "z0");
  s.grid.dz = positive_attribute(sg, loc, sg_path, "dz");
  s.Lx = positive_attribute(sg, loc, sg_path, "Lx");
  s.floor = finite_attribute(sg, loc, sg_path, "floor");
  s.time = h5::read_array<double>(sg.id(), "time");
  require_times(loc, sg_path + "/time", s.time);
  s.bins = read_bins(loc, sg.id(), sg_path, kLineComponents, {s.grid.ny, s.grid.nz}, s.time.size(),
                     line_component_name, {});
  require_finite(loc, sg_path, s.bins.means);
  require_finite(loc, sg_path + "/pending", s.bins.pending);
  if (!read_indicators(loc, sg.id(), sg_path, s.time.size(), line_indicator_docs(), &s.indicators)) {
    // Written before the bins: one bin per snapshot.
    for (std::size_t t = 0; t < s.time.size(); ++t) {
      const std::vector<double> ind = line_indicators(s.grid, &s.bins.means[t * s.bins.row_size]);
      s.indicators.insert(s.indicators.end(), ind.begin(), ind.end());
    }
  }
  return s;
}

void write_planar_csv(const std::string& path, const PlanarProfiles& p) {
  const auto plain = [](double x) { return x == 0 ? 0.0 : x; };  // no "-0" in the file
  PartialFile partial(path);  // removes the .part unless committed
  {
    std::ofstream o(partial.part());
    if (!o) throw IoError(path + ": cannot create " + partial.part() + ": " + errno_text(errno));
    o << "z";
    for (const auto& f : p.fields) o << "," << f.name << "," << f.name << "_error";
    o << ",cut\n# d";
    for (const auto& f : p.fields) o << "," << f.unit << "," << f.unit;
    o << ",1\n";
    char buf[32];
    for (std::size_t k = 0; k < p.z.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.6g", plain(p.z[k]));
      o << buf;
      for (const auto& f : p.fields) {
        std::snprintf(buf, sizeof buf, ",%.9g", plain(f.value[k]));
        o << buf;
        std::snprintf(buf, sizeof buf, ",%.3g", plain(f.error[k]));
        o << buf;
      }
      o << "," << static_cast<int>(p.cut[k]) << "\n";
    }
    close_checked(o, path);
  }
  partial.commit();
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

}  // namespace gr::coarsegrain
