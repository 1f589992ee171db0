#include "dem/checkpoint.hpp"

#include <filesystem>
#include <iterator>
#include <string>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/hdf5_file.hpp"
#include "common/version.hpp"
#include "dem/observables.hpp"

namespace gr::dem {
namespace {

// Format 2 (this writer): one dataset per scalar and per series column, each
// with its unit; format 1 (still read) kept the scalars and the series in
// mixed-unit arrays.
constexpr long long kFormat = 2;

template <class T>
std::vector<T> widen(const std::vector<std::int8_t>& v) {
  return std::vector<T>(v.begin(), v.end());
}

std::vector<std::int8_t> narrow(const std::vector<std::int32_t>& v) {
  return std::vector<std::int8_t>(v.begin(), v.end());
}

// Units that depend on the dimension: [0] for 3D, [1] for 2D (a 2D mass is
// rho_s times an area, a 2D force P0 times a length).
struct Unit {
  const char* d3;
  const char* d2;
  const char* operator()(int dimension) const { return dimension == 2 ? d2 : d3; }
};
constexpr Unit kOne{"1", "1"}, kLength{"d", "d"}, kVelocity{"d t0-1", "d t0-1"}, kRate{"t0-1", "t0-1"},
    kForce{"P0 d+2", "P0 d"}, kTorque{"P0 d+3", "P0 d+2"}, kMass{"rho_s d+3", "rho_s d+2"},
    kInvMass{"rho_s-1 d-3", "rho_s-1 d-2"}, kInvInertia{"rho_s-1 d-5", "rho_s-1 d-4"};

struct NamedArray {
  const char* name;
  std::vector<double> ParticleState::*member;
  Unit unit;
  const char* description;
};

const NamedArray kParticleArrays[] = {
    {"x", &ParticleState::x, kLength, "position x, particles in memory order (not id order)"},
    {"y", &ParticleState::y, kLength, "position y (unused in 2D)"},
    {"z", &ParticleState::z, kLength, "position z"},
    {"vx", &ParticleState::vx, kVelocity, "velocity x"},
    {"vy", &ParticleState::vy, kVelocity, "velocity y (unused in 2D)"},
    {"vz", &ParticleState::vz, kVelocity, "velocity z"},
    {"wx", &ParticleState::wx, kRate, "angular velocity x (unused in 2D)"},
    {"wy", &ParticleState::wy, kRate, "angular velocity y (the only component in 2D)"},
    {"wz", &ParticleState::wz, kRate, "angular velocity z (unused in 2D)"},
    {"fx", &ParticleState::fx, kForce, "force x of the last evaluation"},
    {"fy", &ParticleState::fy, kForce, "force y of the last evaluation (unused in 2D)"},
    {"fz", &ParticleState::fz, kForce, "force z of the last evaluation"},
    {"tx", &ParticleState::tx, kTorque, "torque x of the last evaluation (unused in 2D)"},
    {"ty", &ParticleState::ty, kTorque, "torque y of the last evaluation"},
    {"tz", &ParticleState::tz, kTorque, "torque z of the last evaluation (unused in 2D)"},
    {"radius", &ParticleState::radius, kLength, "current contact radius (grows to final_radius in preparation)"},
    {"final_radius", &ParticleState::final_radius, kLength, "radius after preparation"},
    {"inv_mass", &ParticleState::inv_mass, kInvMass, "inverse mass; 0 for wall particles"},
    {"inv_inertia", &ParticleState::inv_inertia, kInvInertia, "inverse moment of inertia; 0 for wall particles"},
    {"mass", &ParticleState::mass, kMass, "physical mass (wall particles too)"},
};

struct NamedScalar {
  const char* name;
  // Exactly one of these is set: a member of the state, its pair list, box or top wall.
  double SimulationState::*member;
  double PairList::*pairs;
  double Box::*box;
  double TopWallBody::*wall;
  Unit unit;
  const char* description;
};

const NamedScalar kScalars[] = {
    {"Lx", nullptr, nullptr, &Box::Lx, nullptr, kLength, "periodic box length in x"},
    {"Ly", nullptr, nullptr, &Box::Ly, nullptr, kLength, "periodic box length in y (unused in 2D)"},
    {"Lz", nullptr, nullptr, &Box::Lz, nullptr, kLength, "periodic box height (Lees-Edwards only, else 0)"},
    {"shear_rate", nullptr, nullptr, &Box::shear_rate, nullptr, kRate, "Lees-Edwards shear rate dv_x/dz"},
    {"le_shift", nullptr, nullptr, &Box::le_shift, nullptr, kLength, "current x offset of the upper periodic image"},
    {"le_shift0", nullptr, &PairList::le_shift0, nullptr, nullptr, kLength, "le_shift at the last pair-list build"},
    {"top_wall_z", nullptr, nullptr, nullptr, &TopWallBody::z, kLength, "top wall rigid-body reference height"},
    {"top_wall_vz", nullptr, nullptr, nullptr, &TopWallBody::vz, kVelocity, "top wall velocity z"},
    {"top_wall_vx", nullptr, nullptr, nullptr, &TopWallBody::vx, kVelocity, "top wall velocity x"},
    {"top_wall_force_x", nullptr, nullptr, nullptr, &TopWallBody::force_x, kForce,
     "force x of the particles on the top wall, last step"},
    {"top_wall_force_z", nullptr, nullptr, nullptr, &TopWallBody::force_z, kForce,
     "force z of the particles on the top wall, last step"},
    {"top_wall_mass", nullptr, nullptr, nullptr, &TopWallBody::mass, kMass, "top wall feedback mass"},
    {"top_wall_surface_offset", nullptr, nullptr, nullptr, &TopWallBody::surface_offset, kLength,
     "lowest top-wall particle bottom minus top_wall_z"},
    {"bottom_surface", &SimulationState::bottom_surface, nullptr, nullptr, nullptr, kLength,
     "highest bottom-wall particle top"},
    {"growth_start_scale", &SimulationState::growth_start_scale, nullptr, nullptr, nullptr, kOne,
     "Lees-Edwards: initial radius scale of the growth"},
    {"bottom_force_x", &SimulationState::bottom_force_x, nullptr, nullptr, nullptr, kForce,
     "force x of the particles on the bottom wall, last step"},
    {"bottom_force_z", &SimulationState::bottom_force_z, nullptr, nullptr, nullptr, kForce,
     "force z of the particles on the bottom wall, last step"},
};

// The scalar's place in a state (const or not).
template <class State>
auto& scalar(State& s, const NamedScalar& n) {
  if (n.member) return s.*(n.member);
  if (n.pairs) return s.pairs.*(n.pairs);
  if (n.box) return s.box.*(n.box);
  return s.top_wall.*(n.wall);
}

// scalars/integers, in this order (format 1 and 2).
const std::vector<std::string> kIntegerNames = {"dimension", "periodic_z",  "pair_list_builds", "phase",
                                                "step",      "phase_step",  "dump_frames",      "compaction_steps"};
const char* kIntegersDoc =
    "integer state, in the order of the attribute `names`: dimension (2 or 3), periodic_z (1 for Lees-Edwards), "
    "pair_list_builds, phase (0 compaction, 1 production, 2 done), step (steps taken in all phases), phase_step "
    "(steps taken in the current phase), dump_frames (frames in the dump), compaction_steps";

void describe(h5::Location loc, const std::string& path, const std::string& unit, const std::string& description) {
  const h5::Handle d = h5::open_dataset(loc, path);
  if (!unit.empty()) h5::write_attribute(d.id(), "unit", unit);
  h5::write_attribute(d.id(), "description", description);
}

// The arrays are written bit for bit (-0 kept): the restart must be the same computation.
template <class T>
void put(h5::Location loc, const std::string& path, const std::vector<T>& data, const std::string& unit,
         const std::string& description) {
  h5::write_array_bitwise(loc, path, data, {data.size()});
  describe(loc, path, unit, description);
}

}  // namespace

void write_checkpoint(const std::string& path, const SimulationState& s, const RunSeries& series,
                      std::int64_t dump_frames, std::uint64_t seed, const std::string& case_effective,
                      const std::function<void(h5::Location root)>& extra) {
  PartialFile out(path);  // removes the .part unless committed below
  {
    h5::File f(out.part(), h5::Mode::Truncate);
    const h5::Location root = f.id();
    const int dim = s.box.dimension;
    h5::write_attribute(root, "format", kFormat);
    h5::write_attribute(root, "version", std::string(kGitDescribe));
    h5::write_attribute(root, "seed", static_cast<long long>(seed));
    h5::write_attribute(root, "units", std::string(kUnitsConvention));
    h5::write_attribute(root, "description",
                        std::string("dem-run checkpoint: the complete simulation state and the run's time series so "
                                    "far, bit for bit (negative zeros kept); `dem-run --restart` continues it"));
    h5::write_string(root, "case_effective", case_effective);
    describe(root, "case_effective", "", "the effective case (every key, defaults included) the run was started with");

    const ParticleState& p = s.particles;
    for (const auto& a : kParticleArrays)
      put(root, std::string("particles/") + a.name, p.*(a.member), a.unit(dim), a.description);
    put(root, "particles/id", p.id, "1", "particle id (stable identity 0..n-1) of each memory slot");
    put(root, "particles/kind", p.kind, "1", "particle kind: 0 free, 1 bottom wall, 2 top wall");

    const PairList& l = s.pairs;
    put(root, "pairs/offset", l.offset, "1", "pairs of particle i (memory index): [offset[i], offset[i+1])");
    put(root, "pairs/i", l.i, "1", "first particle (memory index) of each pair, i < j");
    put(root, "pairs/j", l.j, "1", "second particle (memory index) of each pair");
    put(root, "pairs/img_x", widen<std::int32_t>(l.img_x), "1", "periodic image of j in x used by the pair");
    put(root, "pairs/img_y", widen<std::int32_t>(l.img_y), "1", "periodic image of j in y used by the pair");
    put(root, "pairs/img_z", widen<std::int32_t>(l.img_z), "1", "periodic image of j in z used by the pair");
    put(root, "pairs/xi_x", l.xi_x, "d", "tangential displacement history of the contact, x");
    put(root, "pairs/xi_y", l.xi_y, "d", "tangential displacement history of the contact, y");
    put(root, "pairs/xi_z", l.xi_z, "d", "tangential displacement history of the contact, z");
    put(root, "pairs/as_j_offset", l.as_j_offset, "1",
        "transpose: pairs in which particle k is the j, [as_j_offset[k], as_j_offset[k+1]) of as_j_pair");
    put(root, "pairs/as_j_pair", l.as_j_pair, "1", "transpose: pair indices grouped by their j");
    put(root, "pairs/x0", l.x0, "d", "particle position x at the last pair-list build (rebuild criterion)");
    put(root, "pairs/y0", l.y0, "d", "particle position y at the last pair-list build");
    put(root, "pairs/z0", l.z0, "d", "particle position z at the last pair-list build");

    for (const auto& n : kScalars)
      put(root, std::string("scalars/") + n.name, std::vector<double>{scalar(s, n)}, n.unit(dim), n.description);
    const std::vector<std::int64_t> ints = {s.box.dimension, s.box.periodic_z ? 1 : 0, l.builds,
                                            static_cast<std::int64_t>(s.phase), s.step, s.phase_step, dump_frames, s.compaction_steps};
    put(root, "scalars/integers", ints, "1", kIntegersDoc);
    {
      const h5::Handle d = h5::open_dataset(root, "scalars/integers");
      h5::write_attribute(d.id(), "names", kIntegerNames);
    }

    const auto& cols = series_columns();
    {
      const h5::Handle g = h5::ensure_group(root, "series");
      h5::write_attribute(g.id(), "description",
                          std::string("the run file's /timeseries so far, one dataset per column"));
    }
    for (std::size_t c = 0; c < cols.size(); ++c) {
      std::vector<double> column(series.rows.size());
      for (std::size_t r = 0; r < series.rows.size(); ++r) column[r] = series.rows[r][c];
      put(root, std::string("series/") + cols[c].name, column, cols[c].unit_for(dim), cols[c].doc);
    }
    if (extra) extra(root);
    f.close();  // a write error (a full disk) surfaces here, before the rename
  }
  // The new checkpoint is complete: the current one becomes the previous one
  // (kept until the next checkpoint succeeds), then the new one takes its name.
  // A crash in between leaves only the previous one, which --restart falls
  // back to.
  const std::string prev = previous_checkpoint_name(path);
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    std::filesystem::rename(path, prev, ec);
    if (ec) throw IoError(path + ": cannot keep it as " + prev + ": " + ec.message());
  }
  out.commit();
}

std::string previous_checkpoint_name(const std::string& path) {
  const std::string ext = ".h5";
  if (path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0)
    return path.substr(0, path.size() - ext.size()) + ".prev" + ext;
  return path + ".prev";
}

CheckpointData read_checkpoint(const std::string& path) {
  h5::File f(path, h5::Mode::ReadOnly);
  const h5::Location root = f.id();
  const long long format = h5::read_integer_attribute(root, "format");
  if (format != 1 && format != kFormat) throw IoError(path + ": unknown checkpoint format " + std::to_string(format));
  CheckpointData out;
  out.seed = static_cast<std::uint64_t>(h5::read_integer_attribute(root, "seed"));
  out.case_effective = h5::read_string(root, "case_effective");
  SimulationState& s = out.state;
  ParticleState& p = s.particles;
  for (const auto& a : kParticleArrays) p.*(a.member) = h5::read_array<double>(root, std::string("particles/") + a.name);
  p.id = h5::read_array<std::int64_t>(root, "particles/id");
  p.kind = h5::read_array<std::uint8_t>(root, "particles/kind");
  PairList& l = s.pairs;
  l.offset = h5::read_array<std::uint32_t>(root, "pairs/offset");
  l.i = h5::read_array<std::uint32_t>(root, "pairs/i");
  l.j = h5::read_array<std::uint32_t>(root, "pairs/j");
  l.img_x = narrow(h5::read_array<std::int32_t>(root, "pairs/img_x"));
  l.img_y = narrow(h5::read_array<std::int32_t>(root, "pairs/img_y"));
  l.img_z = narrow(h5::read_array<std::int32_t>(root, "pairs/img_z"));
  l.xi_x = h5::read_array<double>(root, "pairs/xi_x");
  l.xi_y = h5::read_array<double>(root, "pairs/xi_y");
  l.xi_z = h5::read_array<double>(root, "pairs/xi_z");
  l.as_j_offset = h5::read_array<std::uint32_t>(root, "pairs/as_j_offset");
  l.as_j_pair = h5::read_array<std::uint32_t>(root, "pairs/as_j_pair");
  l.x0 = h5::read_array<double>(root, "pairs/x0");
  l.y0 = h5::read_array<double>(root, "pairs/y0");
  l.z0 = h5::read_array<double>(root, "pairs/z0");
  const auto ints = h5::read_array<std::int64_t>(root, "scalars/integers");
  if (ints.size() != kIntegerNames.size()) throw IoError(path + ": corrupt checkpoint scalars");
  if (format == 1) {
    const auto reals = h5::read_array<double>(root, "scalars/reals");
    if (reals.size() != std::size(kScalars)) throw IoError(path + ": corrupt checkpoint scalars");
    for (std::size_t k = 0; k < reals.size(); ++k) scalar(s, kScalars[k]) = reals[k];
  } else {
    for (const auto& n : kScalars) scalar(s, n) = h5::read_array_shaped<double>(root, std::string("scalars/") + n.name, {1})[0];
  }
  s.box.dimension = static_cast<int>(ints[0]);
  s.box.periodic_z = ints[1] != 0;
  l.builds = ints[2];
  s.phase = static_cast<Phase>(ints[3]);
  s.step = ints[4];
  s.phase_step = ints[5];
  out.dump_frames = ints[6];
  s.compaction_steps = ints[7];
  if (format == 1) {
    std::vector<h5::Size> dims;
    const auto flat = h5::read_array<double>(root, "series", &dims);
    if (dims.size() == 2) {
      for (h5::Size r = 0; r < dims[0]; ++r)
        out.series.rows.emplace_back(flat.begin() + static_cast<long>(r * dims[1]),
                                     flat.begin() + static_cast<long>((r + 1) * dims[1]));
    }
  } else {
    const auto& cols = series_columns();
    std::vector<std::vector<double>> columns;
    for (const auto& c : cols) {
      columns.push_back(h5::read_array<double>(root, std::string("series/") + c.name));
      if (columns.back().size() != columns.front().size()) throw IoError(path + ": series columns of different lengths");
    }
    for (std::size_t r = 0; r < columns.front().size(); ++r) {
      std::vector<double> row(cols.size());
      for (std::size_t c = 0; c < cols.size(); ++c) row[c] = columns[c][r];
      out.series.rows.push_back(std::move(row));
    }
  }
  return out;
}

}  // namespace gr::dem
