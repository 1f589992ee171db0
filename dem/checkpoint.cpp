#include "dem/checkpoint.hpp"

#include "common/atomic_file.hpp"
#include "common/hdf5_file.hpp"
#include "common/version.hpp"
#include "dem/observables.hpp"

namespace gr::dem {
namespace {

constexpr long long kFormat = 1;

template <class T>
std::vector<T> widen(const std::vector<std::int8_t>& v) {
  return std::vector<T>(v.begin(), v.end());
}

std::vector<std::int8_t> narrow(const std::vector<std::int32_t>& v) {
  return std::vector<std::int8_t>(v.begin(), v.end());
}

struct NamedArray {
  const char* name;
  std::vector<double> ParticleState::*member;
};

const NamedArray kParticleArrays[] = {
    {"x", &ParticleState::x},       {"y", &ParticleState::y},       {"z", &ParticleState::z},
    {"vx", &ParticleState::vx},     {"vy", &ParticleState::vy},     {"vz", &ParticleState::vz},
    {"wx", &ParticleState::wx},     {"wy", &ParticleState::wy},     {"wz", &ParticleState::wz},
    {"fx", &ParticleState::fx},     {"fy", &ParticleState::fy},     {"fz", &ParticleState::fz},
    {"tx", &ParticleState::tx},     {"ty", &ParticleState::ty},     {"tz", &ParticleState::tz},
    {"radius", &ParticleState::radius}, {"final_radius", &ParticleState::final_radius},
    {"inv_mass", &ParticleState::inv_mass}, {"inv_inertia", &ParticleState::inv_inertia},
    {"mass", &ParticleState::mass},
};

}  // namespace

void write_checkpoint(const std::string& path, const SimulationState& s, const RunSeries& series,
                      std::int64_t dump_frames, std::uint64_t seed, const std::string& case_effective,
                      const std::function<void(h5::Location root)>& extra) {
  {
    h5::File f(partial_name(path), h5::Mode::Truncate);
    const h5::Location root = f.id();
    h5::write_attribute(root, "format", kFormat);
    h5::write_attribute(root, "version", std::string(kGitDescribe));
    h5::write_attribute(root, "seed", static_cast<long long>(seed));
    h5::write_string(root, "case_effective", case_effective);

    const ParticleState& p = s.particles;
    const h5::Size n = p.size();
    for (const auto& a : kParticleArrays) h5::write_array_bitwise(root, std::string("particles/") + a.name, p.*(a.member), {n});
    h5::write_array_bitwise(root, "particles/id", p.id, {n});
    h5::write_array_bitwise(root, "particles/kind", p.kind, {n});

    const PairList& l = s.pairs;
    const h5::Size m = l.size();
    h5::write_array_bitwise(root, "pairs/offset", l.offset, {l.offset.size()});
    h5::write_array_bitwise(root, "pairs/i", l.i, {m});
    h5::write_array_bitwise(root, "pairs/j", l.j, {m});
    h5::write_array_bitwise(root, "pairs/img_x", widen<std::int32_t>(l.img_x), {m});
    h5::write_array_bitwise(root, "pairs/img_y", widen<std::int32_t>(l.img_y), {m});
    h5::write_array_bitwise(root, "pairs/img_z", widen<std::int32_t>(l.img_z), {m});
    h5::write_array_bitwise(root, "pairs/xi_x", l.xi_x, {m});
    h5::write_array_bitwise(root, "pairs/xi_y", l.xi_y, {m});
    h5::write_array_bitwise(root, "pairs/xi_z", l.xi_z, {m});
    h5::write_array_bitwise(root, "pairs/as_j_offset", l.as_j_offset, {l.as_j_offset.size()});
    h5::write_array_bitwise(root, "pairs/as_j_pair", l.as_j_pair, {m});
    h5::write_array_bitwise(root, "pairs/x0", l.x0, {l.x0.size()});
    h5::write_array_bitwise(root, "pairs/y0", l.y0, {l.y0.size()});
    h5::write_array_bitwise(root, "pairs/z0", l.z0, {l.z0.size()});

    h5::Handle g = h5::ensure_group(root, "scalars");
    const std::vector<double> reals = {
        s.box.Lx, s.box.Ly, s.box.Lz, s.box.shear_rate, s.box.le_shift, l.le_shift0,
        s.top_wall.z, s.top_wall.vz, s.top_wall.vx, s.top_wall.force_x, s.top_wall.force_z, s.top_wall.mass,
        s.top_wall.surface_offset, s.bottom_surface, s.growth_start_scale, s.bottom_force_x, s.bottom_force_z};
    h5::write_array_bitwise(g.id(), "reals", reals, {reals.size()});
    const std::vector<std::int64_t> ints = {s.box.dimension, s.box.periodic_z ? 1 : 0, l.builds,
                                            static_cast<std::int64_t>(s.phase), s.step, s.phase_step, dump_frames, s.compaction_steps};
    h5::write_array_bitwise(g.id(), "integers", ints, {ints.size()});

    const std::size_t cols = series_columns().size();
    std::vector<double> flat;
    for (const auto& r : series.rows) flat.insert(flat.end(), r.begin(), r.end());
    h5::write_array_bitwise(root, "series", flat, {series.rows.size(), cols});
    if (extra) extra(root);
    f.close();  // a write error (a full disk) surfaces here, before the rename
  }
  commit_partial(path);
}

CheckpointData read_checkpoint(const std::string& path) {
  h5::File f(path, h5::Mode::ReadOnly);
  const h5::Location root = f.id();
  if (h5::read_integer_attribute(root, "format") != kFormat) throw IoError(path + ": unknown checkpoint format");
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
  const auto reals = h5::read_array<double>(root, "scalars/reals");
  const auto ints = h5::read_array<std::int64_t>(root, "scalars/integers");
  if (reals.size() != 17 || ints.size() != 8) throw IoError(path + ": corrupt checkpoint scalars");
  s.box.Lx = reals[0];
  s.box.Ly = reals[1];
  s.box.Lz = reals[2];
  s.box.shear_rate = reals[3];
  s.box.le_shift = reals[4];
  l.le_shift0 = reals[5];
  s.top_wall.z = reals[6];
  s.top_wall.vz = reals[7];
  s.top_wall.vx = reals[8];
  s.top_wall.force_x = reals[9];
  s.top_wall.force_z = reals[10];
  s.top_wall.mass = reals[11];
  s.top_wall.surface_offset = reals[12];
  s.bottom_surface = reals[13];
  s.growth_start_scale = reals[14];
  s.bottom_force_x = reals[15];
  s.bottom_force_z = reals[16];
  s.box.dimension = static_cast<int>(ints[0]);
  s.box.periodic_z = ints[1] != 0;
  l.builds = ints[2];
  s.phase = static_cast<Phase>(ints[3]);
  s.step = ints[4];
  s.phase_step = ints[5];
  out.dump_frames = ints[6];
  s.compaction_steps = ints[7];
  std::vector<h5::Size> dims;
  const auto flat = h5::read_array<double>(root, "series", &dims);
  if (dims.size() == 2) {
    for (h5::Size r = 0; r < dims[0]; ++r)
      out.series.rows.emplace_back(flat.begin() + static_cast<long>(r * dims[1]),
                                   flat.begin() + static_cast<long>((r + 1) * dims[1]));
  }
  return out;
}

}  // namespace gr::dem
