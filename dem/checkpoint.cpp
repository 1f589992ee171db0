#include "dem/checkpoint.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "common/file_seal.hpp"
#include "common/fingerprint.hpp"
#include "dem/planar_state.hpp"
#include "common/hdf5_file.hpp"
#include "common/version.hpp"
#include "dem/observables.hpp"

namespace gr::dem {
namespace {

// Format 2 (this writer): one dataset per scalar and per series column, each
// with its unit; format 1 (still read) kept the scalars and the series in
// mixed-unit arrays.
constexpr long long kFormat = 2;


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

// scalars/integers: one int64 array (formats 1 and 2), its slots named here
// and in the dataset's attribute `names`, in this order.
enum IntegerSlot : std::size_t {
  kDimension, kPeriodicZ, kPairListBuilds, kPhase, kStep, kPhaseStep, kDumpFrames, kCompactionSteps, kIntegerSlots
};
constexpr const char* kIntegerNames[kIntegerSlots] = {"dimension", "periodic_z", "pair_list_builds", "phase",
                                                      "step",      "phase_step", "dump_frames",      "compaction_steps"};
const char* kIntegersDoc =
    "integer state, in the order of the attribute `names`: dimension (2 or 3), periodic_z (1 for Lees-Edwards), "
    "pair_list_builds, phase (0 compaction, 1 production, 2 done), step (steps taken in all phases), phase_step "
    "(steps taken in the current phase), dump_frames (frames in the dump), compaction_steps";

std::vector<std::int64_t> integers_of(const SimulationState& s, std::int64_t dump_frames) {
  std::vector<std::int64_t> v(kIntegerSlots);
  v[kDimension] = s.box.dimension;
  v[kPeriodicZ] = s.box.periodic_z ? 1 : 0;
  v[kPairListBuilds] = s.pairs.builds;
  v[kPhase] = static_cast<std::int64_t>(s.phase);
  v[kStep] = s.step;
  v[kPhaseStep] = s.phase_step;
  v[kDumpFrames] = dump_frames;
  v[kCompactionSteps] = s.compaction_steps;
  return v;
}

void set_integers(const std::vector<std::int64_t>& v, SimulationState& s, std::int64_t& dump_frames) {
  s.box.dimension = static_cast<int>(v[kDimension]);
  s.box.periodic_z = v[kPeriodicZ] != 0;
  s.pairs.builds = v[kPairListBuilds];
  s.phase = static_cast<Phase>(v[kPhase]);
  s.step = v[kStep];
  s.phase_step = v[kPhaseStep];
  dump_frames = v[kDumpFrames];
  s.compaction_steps = v[kCompactionSteps];
}

void describe(h5::Location loc, const std::string& path, const std::string& unit, const std::string& description) {
  const h5::Handle d = h5::open_dataset(loc, path);
  if (!unit.empty()) h5::write_attribute(d.id(), "unit", unit);
  h5::write_attribute(d.id(), "description", description);
}

// The arrays are written bit for bit (-0 kept): the restart must be the same
// computation. The HDF5 layer stores each dataset's checksum
// (checksum_fnv1a) and verifies it on every read (common/hdf5_file.hpp), so
// a damaged byte in the data is reported, not restarted from.
template <class T>
void put(h5::Location loc, const std::string& path, const std::vector<T>& data, const std::string& unit,
         const std::string& description) {
  h5::write_array_bitwise(loc, path, data, {data.size()});
  describe(loc, path, unit, description);
}

[[noreturn]] void damaged(const std::string& file, const std::string& dataset, const std::string& what) {
  throw IoError(file + ": damaged checkpoint: " + dataset + ": " + what);
}

template <class T>
std::vector<T> get(h5::Location root, const std::string& /*file*/, const std::string& path) {
  return h5::read_array<T>(root, path);
}

// A periodic image per pair, each in {-1, 0, 1}.
std::vector<std::int32_t> image(h5::Location root, const std::string& file, const std::string& path) {
  const auto v = get<std::int32_t>(root, file, path);
  for (std::size_t k = 0; k < v.size(); ++k)
    if (v[k] < -1 || v[k] > 1)
      damaged(file, path, "pair " + std::to_string(k) + " has image " + std::to_string(v[k]) + " (not -1, 0 or 1)");
  return v;
}

std::string show(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Every invariant the simulation relies on, checked before the state is used:
// a damaged file must be an IoError naming the file and the dataset, never an
// out-of-range index later on.
// A dataset of the wrong length is damage, named with what it should match.
void check_length(const std::string& file, std::size_t got, std::size_t want, const std::string& name,
                  const char* of) {
  if (got != want)
    damaged(file, name, std::to_string(got) + " values, expected " + std::to_string(want) + " (" + of + ")");
}

// Every particle array: length, finite, ids a permutation, kinds, radii and masses.
void validate_particles(const ParticleState& p, const std::string& file) {
  const std::size_t n = p.x.size();
  auto length = [&](std::size_t got, std::size_t want, const std::string& name, const char* of) {
    check_length(file, got, want, name, of);
  };
  for (const auto& a : kParticleArrays) {
    const std::string name = std::string("particles/") + a.name;
    const auto& v = p.*(a.member);
    length(v.size(), n, name, "the particle count");
    for (std::size_t k = 0; k < n; ++k)
      if (!std::isfinite(v[k])) damaged(file, name, "non-finite value " + show(v[k]) + " at index " + std::to_string(k));
  }
  length(p.id.size(), n, "particles/id", "the particle count");
  length(p.kind.size(), n, "particles/kind", "the particle count");
  {
    std::vector<char> seen(n, 0);
    for (std::size_t k = 0; k < n; ++k) {
      const std::int64_t id = p.id[k];
      if (id < 0 || static_cast<std::uint64_t>(id) >= n || seen[static_cast<std::size_t>(id)])
        damaged(file, "particles/id", "id " + std::to_string(id) + " at index " + std::to_string(k) +
                                          " is not a permutation of 0.." + std::to_string(n - 1));
      seen[static_cast<std::size_t>(id)] = 1;
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (p.kind[k] > ParticleKind::TopWall)
      damaged(file, "particles/kind", "kind " + std::to_string(p.kind[k]) + " at index " + std::to_string(k) +
                                          " (0 free, 1 bottom wall, 2 top wall)");
    if (!(p.radius[k] > 0) || !(p.final_radius[k] > 0) || p.radius[k] > 1e3 || p.final_radius[k] > 1e3)
      damaged(file, "particles/radius", "radius " + show(p.radius[k]) + " / final radius " +
                                            show(p.final_radius[k]) + " at index " + std::to_string(k));
    if (!(p.mass[k] > 0)) damaged(file, "particles/mass", "mass " + show(p.mass[k]) + " at index " + std::to_string(k));
    if (p.inv_mass[k] < 0 || p.inv_inertia[k] < 0)
      damaged(file, "particles/inv_mass", "negative inverse mass or inertia at index " + std::to_string(k));
  }
}

// The box, the scalars and the step counters.
void validate_box_and_counters(const CheckpointData& cp, const std::string& file) {
  const SimulationState& s = cp.state;
  const ParticleState& p = s.particles;
  const std::size_t n = p.x.size();
  constexpr std::int64_t kMaxCount = std::int64_t{1} << 53;
  const int dim = s.box.dimension;
  if (dim != 2 && dim != 3) damaged(file, "scalars/integers", "dimension " + std::to_string(dim));
  for (const auto& sc : kScalars)
    if (!std::isfinite(scalar(s, sc))) damaged(file, std::string("scalars/") + sc.name, "non-finite value " + show(scalar(s, sc)));
  auto positive = [&](double v, const char* name) {
    if (!(v > 0) || v > 1e12) damaged(file, std::string("scalars/") + name, "box length " + show(v));
  };
  positive(s.box.Lx, "Lx");
  if (dim == 3) positive(s.box.Ly, "Ly");
  if (s.box.periodic_z) positive(s.box.Lz, "Lz");
  // Positions within a few box lengths: the wrapping loops and the cell grid
  // assume particles at most a skin outside the box.
  auto within = [&](const std::vector<double>& v, double L, const char* name) {
    for (std::size_t k = 0; k < n; ++k)
      if (v[k] < -L || v[k] > 2 * L)
        damaged(file, name, "position " + show(v[k]) + " at index " + std::to_string(k) + " far outside the box");
  };
  within(p.x, s.box.Lx, "particles/x");
  if (dim == 3) within(p.y, s.box.Ly, "particles/y");
  if (s.box.periodic_z) within(p.z, s.box.Lz, "particles/z");
  {
    double lo = p.z[0], hi = p.z[0];
    for (double z : p.z) lo = std::min(lo, z), hi = std::max(hi, z);
    if (hi - lo > 1e9) damaged(file, "particles/z", "height range " + show(hi - lo) + " far beyond a case's");
  }
  if (s.top_wall.mass < 0) damaged(file, "scalars/top_wall_mass", "negative mass " + show(s.top_wall.mass));
  auto count = [&](std::int64_t v, const char* what) {
    if (v < 0 || v >= kMaxCount)
      damaged(file, "scalars/integers", std::string(what) + " = " + std::to_string(v) + " outside [0, 2^53)");
  };
  count(s.step, "step");
  count(s.phase_step, "phase_step");
  count(cp.dump_frames, "dump_frames");
  count(s.compaction_steps, "compaction_steps");
  const auto phase = static_cast<std::int64_t>(s.phase);
  if (phase < 0 || phase > 2) damaged(file, "scalars/integers", "phase " + std::to_string(phase) + " (0, 1 or 2)");
  if (s.phase_step > s.step) damaged(file, "scalars/integers", "phase_step above step");
  count(s.pairs.builds, "pair_list_builds");
}

// The pair list: CSR by i, its transpose by j, images and histories.
void validate_pair_list(const PairList& l, std::size_t n, const std::string& file) {
  auto length = [&](std::size_t got, std::size_t want, const std::string& name, const char* of) {
    check_length(file, got, want, name, of);
  };
  const std::size_t m = l.j.size();
  if (m >= (std::size_t{1} << 32)) damaged(file, "pairs/j", std::to_string(m) + " pairs");
  length(l.i.size(), m, "pairs/i", "the pair count");
  for (const char* name : {"pairs/img_x", "pairs/img_y", "pairs/img_z"}) {
    const auto& v = name[10] == 'x' ? l.img_x : name[10] == 'y' ? l.img_y : l.img_z;
    length(v.size(), m, name, "the pair count");
  }
  length(l.xi_x.size(), m, "pairs/xi_x", "the pair count");
  length(l.xi_y.size(), m, "pairs/xi_y", "the pair count");
  length(l.xi_z.size(), m, "pairs/xi_z", "the pair count");
  length(l.as_j_pair.size(), m, "pairs/as_j_pair", "the pair count");
  length(l.offset.size(), n + 1, "pairs/offset", "the particle count + 1");
  length(l.as_j_offset.size(), n + 1, "pairs/as_j_offset", "the particle count + 1");
  length(l.x0.size(), n, "pairs/x0", "the particle count");
  length(l.y0.size(), n, "pairs/y0", "the particle count");
  length(l.z0.size(), n, "pairs/z0", "the particle count");
  auto csr = [&](const std::vector<std::uint32_t>& off, const char* name) {
    if (off[0] != 0) damaged(file, name, "first offset " + std::to_string(off[0]) + ", expected 0");
    for (std::size_t k = 0; k < n; ++k)
      if (off[k + 1] < off[k]) damaged(file, name, "offsets decrease at index " + std::to_string(k + 1));
    if (off[n] != m)
      damaged(file, name, "last offset " + std::to_string(off[n]) + ", expected the pair count " + std::to_string(m));
  };
  csr(l.offset, "pairs/offset");
  csr(l.as_j_offset, "pairs/as_j_offset");
  for (std::size_t a = 0; a < n; ++a)
    for (std::uint32_t k = l.offset[a]; k < l.offset[a + 1]; ++k) {
      if (l.i[k] != a) damaged(file, "pairs/i", "pair " + std::to_string(k) + " has i = " + std::to_string(l.i[k]) +
                                                    ", its offset says " + std::to_string(a));
      if (l.j[k] >= n || l.j[k] <= l.i[k])
        damaged(file, "pairs/j", "pair " + std::to_string(k) + " has j = " + std::to_string(l.j[k]) +
                                     " (needs i < j < " + std::to_string(n) + ")");
    }
  for (std::size_t b = 0; b < n; ++b)
    for (std::uint32_t k = l.as_j_offset[b]; k < l.as_j_offset[b + 1]; ++k) {
      const std::uint32_t pair = l.as_j_pair[k];
      if (pair >= m || l.j[pair] != b)
        damaged(file, "pairs/as_j_pair", "entry " + std::to_string(k) + " = " + std::to_string(pair) +
                                             " is not a pair whose j is " + std::to_string(b));
    }
  for (std::size_t k = 0; k < m; ++k) {
    if (l.img_x[k] < -1 || l.img_x[k] > 1 || l.img_y[k] < -1 || l.img_y[k] > 1 || l.img_z[k] < -1 || l.img_z[k] > 1)
      damaged(file, "pairs/img_x", "pair " + std::to_string(k) + " has an image outside {-1, 0, 1}");
    if (!std::isfinite(l.xi_x[k]) || !std::isfinite(l.xi_y[k]) || !std::isfinite(l.xi_z[k]))
      damaged(file, "pairs/xi_x", "non-finite history at pair " + std::to_string(k));
  }
  for (std::size_t k = 0; k < n; ++k)
    if (!std::isfinite(l.x0[k]) || !std::isfinite(l.y0[k]) || !std::isfinite(l.z0[k]))
      damaged(file, "pairs/x0", "non-finite reference position at index " + std::to_string(k));
}

void validate(const CheckpointData& cp, const std::string& file) {
  const std::size_t n = cp.state.particles.x.size();
  if (n == 0) damaged(file, "particles/x", "no particles");
  if (n >= (std::size_t{1} << 31)) damaged(file, "particles/x", std::to_string(n) + " particles");
  validate_particles(cp.state.particles, file);
  validate_box_and_counters(cp, file);
  validate_pair_list(cp.state.pairs, n, file);
  if (cp.state.box.dimension == 2) {
    const std::string bad = planar_state_violation(cp.state.particles, cp.state.pairs);
    if (!bad.empty()) {
      const std::string dataset = bad.substr(0, bad.find(' '));
      damaged(file, dataset, "a 2D state keeps every y component at +0 (" + bad + ")");
    }
  }
}

// The whole file is sealed (common/file_seal.hpp) under the checkpoint's own
// magic line, as since the first sealed checkpoints.
constexpr char kSealMagic[] = "granular-rheology checkpoint seal 1\n";

}  // namespace

void seal_checkpoint(const std::string& path) { seal_file(path, kSealMagic); }

void verify_checkpoint_seal(const std::string& path) { verify_seal(path, "checkpoint", kSealMagic); }

void write_checkpoint(const std::string& path, const SimulationState& s, const RunSeries& series,
                      std::int64_t dump_frames, std::uint64_t seed, const std::string& case_effective,
                      const std::function<void(h5::Location root)>& extra) {
  PartialFile out(path);  // removes the .part unless committed below
  {
    h5::File f(out.part(), h5::Mode::Truncate, kSealBytes);
    // Lossless compression of every array, the observers' too: a campaign
    // commits the checkpoint of a run that spans sessions, and a 2D
    // checkpoint is a third arrays of zeros (the out-of-plane position,
    // velocity and force, the in-plane spin components) plus the in-situ
    // series, whose idle components compress to almost nothing.
    const h5::DeflateScope deflated;
    const h5::Location root = f.id();
    const int dim = s.box.dimension;
    h5::write_attribute(root, "format", kFormat);
    h5::mark_checksummed(root);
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
    put(root, "pairs/img_x", l.img_x, "1", "periodic image of j in x used by the pair");
    put(root, "pairs/img_y", l.img_y, "1", "periodic image of j in y used by the pair");
    put(root, "pairs/img_z", l.img_z, "1", "periodic image of j in z used by the pair");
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
    put(root, "scalars/integers", integers_of(s, dump_frames), "1", kIntegersDoc);
    {
      const h5::Handle d = h5::open_dataset(root, "scalars/integers");
      h5::write_attribute(d.id(), "names", std::vector<std::string>(std::begin(kIntegerNames), std::end(kIntegerNames)));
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
  seal_checkpoint(out.part());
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
  verify_checkpoint_seal(path);
  h5::File f(path, h5::Mode::ReadOnly);
  const h5::Location root = f.id();
  const long long format = h5::read_integer_attribute(root, "format");
  if (format != 1 && format != kFormat) throw IoError(path + ": unknown checkpoint format " + std::to_string(format));
  CheckpointData out;
  out.seed = static_cast<std::uint64_t>(h5::read_integer_attribute(root, "seed"));
  out.case_effective = h5::read_string(root, "case_effective");  // its checksum verified by the layer
  SimulationState& s = out.state;
  ParticleState& p = s.particles;
  for (const auto& a : kParticleArrays) p.*(a.member) = get<double>(root, path, std::string("particles/") + a.name);
  p.id = get<std::int64_t>(root, path, "particles/id");
  p.kind = get<std::uint8_t>(root, path, "particles/kind");
  PairList& l = s.pairs;
  l.offset = get<std::uint32_t>(root, path, "pairs/offset");
  l.i = get<std::uint32_t>(root, path, "pairs/i");
  l.j = get<std::uint32_t>(root, path, "pairs/j");
  l.img_x = image(root, path, "pairs/img_x");
  l.img_y = image(root, path, "pairs/img_y");
  l.img_z = image(root, path, "pairs/img_z");
  l.xi_x = get<double>(root, path, "pairs/xi_x");
  l.xi_y = get<double>(root, path, "pairs/xi_y");
  l.xi_z = get<double>(root, path, "pairs/xi_z");
  l.as_j_offset = get<std::uint32_t>(root, path, "pairs/as_j_offset");
  l.as_j_pair = get<std::uint32_t>(root, path, "pairs/as_j_pair");
  l.x0 = get<double>(root, path, "pairs/x0");
  l.y0 = get<double>(root, path, "pairs/y0");
  l.z0 = get<double>(root, path, "pairs/z0");
  const auto ints = get<std::int64_t>(root, path, "scalars/integers");
  if (ints.size() != kIntegerSlots)
    damaged(path, "scalars/integers", std::to_string(ints.size()) + " values, expected " + std::to_string(std::size(kIntegerNames)));
  if (format == 1) {
    const auto reals = get<double>(root, path, "scalars/reals");
    if (reals.size() != std::size(kScalars)) throw IoError(path + ": corrupt checkpoint scalars");
    for (std::size_t k = 0; k < reals.size(); ++k) scalar(s, kScalars[k]) = reals[k];
  } else {
    for (const auto& n : kScalars) {
      const std::string name = std::string("scalars/") + n.name;
      const auto v = get<double>(root, path, name);
      if (v.size() != 1) damaged(path, name, std::to_string(v.size()) + " values, expected 1");
      scalar(s, n) = v[0];
    }
  }
  set_integers(ints, s, out.dump_frames);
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
      columns.push_back(get<double>(root, path, std::string("series/") + c.name));
      if (columns.back().size() != columns.front().size()) throw IoError(path + ": series columns of different lengths");
    }
    for (std::size_t r = 0; r < columns.front().size(); ++r) {
      std::vector<double> row(cols.size());
      for (std::size_t c = 0; c < cols.size(); ++c) row[c] = columns[c][r];
      out.series.rows.push_back(std::move(row));
    }
  }
  validate(out, path);
  return out;
}

void check_matches_case(const CheckpointData& cp, const DemConfig& c, const std::string& path) {
  const SimulationState& s = cp.state;
  if (s.box.dimension != c.dimension)
    damaged(path, "scalars/integers", "dimension " + std::to_string(s.box.dimension) + ", the case has " +
                                          std::to_string(c.dimension));
  if (s.box.periodic_z != (c.geometry == Geometry::LeesEdwards))
    damaged(path, "scalars/integers", "periodic_z does not match the case's geometry");
  if (s.box.Lx != c.Lx) damaged(path, "scalars/Lx", show(s.box.Lx) + ", the case has " + show(c.Lx));
  if (c.dimension == 3 && s.box.Ly != c.Ly) damaged(path, "scalars/Ly", show(s.box.Ly) + ", the case has " + show(c.Ly));
  std::int64_t free = 0;
  for (auto k : s.particles.kind) free += k == ParticleKind::Free ? 1 : 0;
  if (free != c.n_particles)
    damaged(path, "particles/kind", std::to_string(free) + " free particles, the case has " +
                                        std::to_string(c.n_particles));
  if (s.phase == Phase::Production && s.phase_step > c.delta_n * c.n_out)
    damaged(path, "scalars/integers", "phase_step beyond the production steps");
}

}  // namespace gr::dem
