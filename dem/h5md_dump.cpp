#include "dem/h5md_dump.hpp"

#include <algorithm>
#include <filesystem>
#include <cstdio>
#include <fstream>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "common/case_info.hpp"
#include "common/hdf5_file.hpp"
#include "common/version.hpp"

namespace gr::dem {
namespace {

// The time-dependent elements, in the order of the XDMF attributes.
const char* const kElements[] = {"position", "velocity", "angular_velocity", "contact_stress"};
const std::string kAll = "particles/all/";
const std::string kStep = "particles/all/position/step";
const std::string kTime = "particles/all/position/time";
const std::string kEdges = "particles/all/box/edges/value";

const char* const kUnitSystem =
    "granular-rheology reduced units: d = mean particle diameter, rho_s = solid density, P0 = confining "
    "stress, t0 = d sqrt(rho_s/P0); unit strings follow the H5MD units-module grammar over the symbols d, "
    "t0, rho_s, P0, rad, degree";

std::string base_name(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Values per particle of an element's row: position, velocity D; angular
// velocity 3 (3D) or 1 (omega_y in 2D, a rank-2 dataset); contact stress D*D.
h5::Dims row_dims(const std::string& element, int dim) {
  if (element == "angular_velocity") return dim == 3 ? h5::Dims{3} : h5::Dims{};
  if (element == "contact_stress") return {static_cast<h5::Size>(dim * dim)};
  return {static_cast<h5::Size>(dim)};
}

std::string view_path(const std::string& element, std::int64_t frame) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%06lld", static_cast<long long>(frame));
  return "xdmf/" + element + "/" + digits;
}

void describe(h5::Location loc, const std::string& path, const std::string& unit, const std::string& description) {
  h5::Handle d = h5::open_dataset(loc, path);
  h5::write_attribute(d.id(), "unit", unit);
  h5::write_attribute(d.id(), "description", description);
}

std::string components(int dim) { return dim == 3 ? "x y z" : "x z"; }

// Stress components kept in 2D (the x-z plane): xx xz zx zz of the 3x3 tensor.
constexpr int kStress2d[4] = {0, 2, 6, 8};

// A restart continues the dump at the checkpoint's frame count: the frames
// written after the checkpoint (and their views) are dropped.
void truncate_to_frames(const std::string& path, const std::string& part, std::int64_t keep_frames) {
  // A run killed after its dump was renamed into place (the last steps of a
  // finished run: the run file, then the dump, then the xdmf) restarts from
  // its checkpoint too: the finished dump becomes the live one again, and
  // the frames after the checkpoint are dropped below like any others.
  std::error_code ec;
  if (!std::filesystem::exists(part, ec) && std::filesystem::exists(path, ec)) {
    std::filesystem::rename(path, part, ec);
    if (ec) throw IoError(path + ": cannot reopen as " + part + " to restart: " + ec.message());
  }
  h5::File f(part, h5::Mode::ReadWrite);
  const h5::Location root = f.id();
  const auto keep = static_cast<h5::Size>(keep_frames);
  // Views of frames being dropped: they can only exist for rows that exist.
  h5::Size written = h5::rows(root, kStep);
  for (const char* e : kElements) written = std::max(written, h5::rows(root, kAll + e + "/value"));
  for (h5::Size k = keep; k < written; ++k)
    for (const char* e : kElements) h5::remove(root, view_path(e, static_cast<std::int64_t>(k)));
  // step and time are one dataset each, linked into every element.
  h5::set_rows(root, kStep, keep);
  h5::set_rows(root, kTime, keep);
  h5::set_rows(root, kEdges, keep);
  for (const char* e : kElements) h5::set_rows(root, kAll + e + "/value", keep);
  f.close();
}

// The H5MD metadata: version, author, creator, units module; the particle group.
void write_h5md_header(h5::Location root) {
  {
    h5::Handle h = h5::ensure_group(root, "h5md");
    h5::write_attribute(h.id(), "version", std::vector<std::int32_t>{1, 1});
    h5::Handle author = h5::ensure_group(root, "h5md/author");
    h5::write_fixed_ascii_attribute(author.id(), "name", "granular-rheology dem-run");
    h5::Handle creator = h5::ensure_group(root, "h5md/creator");
    h5::write_fixed_ascii_attribute(creator.id(), "name", "dem-run");
    h5::write_fixed_ascii_attribute(creator.id(), "version", std::string(kGitDescribe));
    h5::Handle units = h5::ensure_group(root, "h5md/modules/units");
    h5::write_attribute(units.id(), "version", std::vector<std::int32_t>{1, 0});
    h5::write_attribute(units.id(), "system", kUnitSystem);
  }
  {
    h5::Handle all = h5::ensure_group(root, "particles/all");
    h5::write_attribute(all.id(), "description", "every particle of the run, free and wall, in id order");
  }
}

// The time-dependent elements, empty: one step and one time series for the
// file, linked into every element, and each element's extendible value.
void create_frame_datasets(h5::Location root, h5::Size n, int D) {
  h5::create_extendible<std::int64_t>(root, kStep, {}, 64);
  describe(root, kStep, "1", "integration step of each frame (steps of all phases, compaction included)");
  h5::create_extendible<double>(root, kTime, {}, 64);
  describe(root, kTime, "t0",
           "physical time of each frame (time since the start of production; the run file's timeseries/time)");
  for (const char* e : kElements) {
    const std::string g = kAll + e;
    if (g != kAll + "position") {
      h5::hard_link(root, kStep, g + "/step");
      h5::hard_link(root, kTime, g + "/time");
    }
    h5::Dims rd{n};
    for (auto w : row_dims(e, D)) rd.push_back(w);
    h5::create_extendible<double>(root, g + "/value", rd, 1);
  }
  describe(root, kAll + "position/value", "d",
           "particle centre, x (and y) wrapped into the periodic box; components " + components(D));
  describe(root, kAll + "velocity/value", "d t0-1", "translational velocity; components " + components(D));
  describe(root, kAll + "angular_velocity/value", "t0-1",
           D == 3 ? std::string("angular velocity; components x y z")
                  : std::string("angular velocity about the y axis (the 2D runs lie in the x-z plane): the y "
                                "component of the 3D angular-velocity vector"));
  const std::vector<std::string> stress_components =
      D == 3 ? std::vector<std::string>{"xx", "xy", "xz", "yx", "yy", "yz", "zx", "zy", "zz"}
             : std::vector<std::string>{"xx", "xz", "zx", "zz"};
  std::string list;
  for (const auto& c : stress_components) list += (list.empty() ? "" : " ") + c;
  const std::string path = kAll + "contact_stress/value";
  describe(root, path, "P0",
           "per-particle contact stress sigma_i[a][b] = (1/V_i) sum_c f_c[a] l_c[b] (tension positive; V_i the "
           "particle volume, area in 2D), flattened row-major: " + list);
  h5::Handle d = h5::open_dataset(root, path);
  h5::write_attribute(d.id(), "components", stress_components);
}

// The box: its boundaries and its per-frame edges (empty).
void create_box(h5::Location root, int D, bool periodic_z) {
  h5::Handle box = h5::ensure_group(root, "particles/all/box");
  h5::write_int32_attribute(box.id(), "dimension", D);
  const std::string z = periodic_z ? "periodic" : "none";
  h5::write_fixed_ascii_attribute(box.id(), "boundary",
                                  D == 3 ? std::vector<std::string>{"periodic", "periodic", z}
                                         : std::vector<std::string>{"periodic", z});
  h5::write_attribute(box.id(), "description", "cuboid box; edges stored as a diagonal matrix per frame");
  h5::hard_link(root, kStep, "particles/all/box/edges/step");
  h5::hard_link(root, kTime, "particles/all/box/edges/time");
  h5::create_extendible<double>(root, kEdges, {static_cast<h5::Size>(D), static_cast<h5::Size>(D)}, 64);
  describe(root, kEdges, "d",
           "box edge vectors as the rows of a D x D (diagonal) matrix: Lx (, Ly), and along z Lz when z is "
           "periodic (Lees-Edwards), else the top of the highest particle in that frame (the top wall's "
           "height: the extent of the particles' container)");
}

// What does not change over the frames: species, radius and id, in id order.
void write_particle_constants(h5::Location root, const ParticleState& p, h5::Size n) {
  const std::vector<std::uint32_t> at = p.index_of_id();
  std::vector<double> radius(n);
  std::vector<std::int32_t> species(n);
  std::vector<std::int64_t> ids(n);
  for (std::size_t id = 0; id < n; ++id) {
    radius[id] = p.final_radius[at[id]];
    species[id] = p.kind[at[id]];
    ids[id] = static_cast<std::int64_t>(id);
  }
  h5::write_array(root, kAll + "species", species, {n});
  describe(root, kAll + "species", "1", "particle kind; meanings in the attributes values/meanings");
  {
    h5::Handle d = h5::open_dataset(root, kAll + "species");
    h5::write_attribute(d.id(), "values", std::vector<std::int32_t>{0, 1, 2});
    h5::write_attribute(d.id(), "meanings", std::vector<std::string>{"free", "bottom_wall", "top_wall"});
  }
  h5::write_array(root, kAll + "radius", radius, {n});
  describe(root, kAll + "radius", "d", "particle radius (its final radius, reached at the end of compaction)");
  h5::write_array(root, kAll + "id", ids, {n});
  describe(root, kAll + "id", "1", "particle identifier; equal to the index (particles are stored in id order)");
}

// The Lees-Edwards velocity, and the group of per-frame views for the sidecar.
void write_parameters_and_views(h5::Location root, double lees_edwards_velocity) {
  h5::write_array(root, "parameters/lees_edwards_velocity", std::vector<double>{lees_edwards_velocity}, {});
  describe(root, "parameters/lees_edwards_velocity", "d t0-1",
           "x velocity of the periodic image above the box (Lees-Edwards: shear rate times Lz); 0 without");
  h5::Handle x = h5::ensure_group(root, "xdmf");
  h5::write_attribute(x.id(), "description",
                      "per-frame virtual views <element>/%06d of particles/all/<element>/value (no copy), "
                      "referenced by the .xdmf sidecar; not part of H5MD");
}

}  // namespace

H5mdDump::H5mdDump(const std::string& path, const SimulationState& s, bool restart, std::int64_t keep_frames,
                   double lees_edwards_velocity)
    : path_(path), n_(s.particles.size()), dimension_(s.box.dimension) {
  const std::string part = partial_name(path);
  if (restart) {
    truncate_to_frames(path, part, keep_frames);
    frames_ = keep_frames;
    return;
  }
  h5::File f(part, h5::Mode::Truncate);
  const h5::Location root = f.id();
  h5::write_attribute(root, "format", kDumpFormat);
  h5::mark_checksummed(root);  // every dataset's checksum grows with its frames (append_rows)
  write_h5md_header(root);
  create_frame_datasets(root, n_, dimension_);
  create_box(root, dimension_, s.box.periodic_z);
  write_particle_constants(root, s.particles, n_);
  write_parameters_and_views(root, lees_edwards_velocity);
  f.close();
}

void H5mdDump::append(const SimulationState& s, double time, const std::vector<double>& contact_stress) {
  h5::File f(partial_name(path_), h5::Mode::ReadWrite);
  const h5::Location root = f.id();
  const ParticleState& p = s.particles;
  const std::vector<std::uint32_t> at = p.index_of_id();
  const bool three = dimension_ == 3;
  const std::size_t D = three ? 3 : 2;
  std::vector<double> pos(D * n_), vel(D * n_), ang((three ? 3 : 1) * n_), sig(D * D * n_);
  double top = 0;
  for (std::size_t id = 0; id < n_; ++id) {
    const std::uint32_t k = at[id];
    top = std::max(top, p.z[k] + p.radius[k]);
    // Positions wrapped into the periodic box for viewing.
    const double x = wrap(p.x[k], s.box.Lx);
    if (three) {
      pos[3 * id] = x;
      pos[3 * id + 1] = wrap(p.y[k], s.box.Ly);
      pos[3 * id + 2] = p.z[k];
      vel[3 * id] = p.vx[k];
      vel[3 * id + 1] = p.vy[k];
      vel[3 * id + 2] = p.vz[k];
      ang[3 * id] = p.wx[k];
      ang[3 * id + 1] = p.wy[k];
      ang[3 * id + 2] = p.wz[k];
      for (int c = 0; c < 9; ++c) sig[9 * id + c] = contact_stress[9 * k + c];
    } else {
      pos[2 * id] = x;
      pos[2 * id + 1] = p.z[k];
      vel[2 * id] = p.vx[k];
      vel[2 * id + 1] = p.vz[k];
      ang[id] = p.wy[k];
      for (int c = 0; c < 4; ++c) sig[4 * id + c] = contact_stress[9 * k + kStress2d[c]];
    }
  }
  const double Lz = s.box.periodic_z ? s.box.Lz : top;
  std::vector<double> edges(D * D, 0.0);
  edges[0] = s.box.Lx;
  if (three) edges[4] = s.box.Ly;
  edges[D * D - 1] = Lz;

  h5::append_rows<std::int64_t>(root, kStep, {s.step});
  h5::append_rows<double>(root, kTime, {time});
  h5::append_rows<double>(root, kEdges, edges);
  const std::vector<const std::vector<double>*> values = {&pos, &vel, &ang, &sig};
  for (std::size_t e = 0; e < 4; ++e) h5::append_rows<double>(root, kAll + kElements[e] + "/value", *values[e]);
  for (const char* e : kElements) {
    const std::string view = view_path(e, frames_);
    h5::create_row_view(root, view, kAll + e + "/value", static_cast<h5::Size>(frames_));
    describe(root, view, h5::read_string_attribute(h5::open_dataset(root, kAll + e + "/value").id(), "unit"),
             "frame " + std::to_string(frames_) + " of particles/all/" + e +
                 "/value (HDF5 virtual dataset, no copy; for XDMF readers)");
  }
  f.close();
  ++frames_;
}

void H5mdDump::flush() {}

void H5mdDump::finish() {
  commit_partial(path_);
  write_xdmf();
}

void H5mdDump::write_xdmf() const {
  std::vector<double> times;
  {
    h5::File f(path_, h5::Mode::ReadOnly);
    times = h5::read_array<double>(f.id(), kTime);
  }
  if (static_cast<std::int64_t>(times.size()) != frames_)
    throw IoError(path_ + ": " + std::to_string(times.size()) + " frame times for " + std::to_string(frames_) +
                  " frames");
  const std::string xdmf = path_ + ".xdmf";
  const std::string h5 = base_name(path_);
  const bool three = dimension_ == 3;
  const std::string N = std::to_string(n_);
  auto item = [&](const std::string& path, const std::string& dims, const char* type, int precision) {
    return "     <DataItem Dimensions=\"" + dims + "\" NumberType=\"" + type + "\" Precision=\"" +
           std::to_string(precision) + "\" Format=\"HDF\">" + h5 + ":/" + path + "</DataItem>\n";
  };
  auto attribute = [&](const std::string& name, const char* kind, const std::string& data) {
    return "    <Attribute Name=\"" + name + "\" AttributeType=\"" + kind + "\" Center=\"Node\">\n" + data +
           "    </Attribute>\n";
  };
  const std::string vec = N + (three ? " 3" : " 2");
  PartialFile partial(xdmf);  // removes the .part unless committed
  {
    std::ofstream o(partial.part());
    if (!o) throw IoError(xdmf + ": cannot create " + partial.part() + ": " + errno_text(errno));
    o << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::int64_t k = 0; k < frames_; ++k) {
      char t[40];
      std::snprintf(t, sizeof t, "%.17g", times[static_cast<std::size_t>(k)]);
      o << "   <Grid Name=\"frame" << k << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << t << "\"/>\n"
        << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << N << "\"/>\n"
        << "    <Geometry GeometryType=\"" << (three ? "XYZ" : "XY") << "\">\n"
        << item(view_path("position", k), vec, "Float", 8) << "    </Geometry>\n"
        << attribute("velocity", "Vector", item(view_path("velocity", k), vec, "Float", 8))
        << attribute("angular_velocity", three ? "Vector" : "Scalar",
                     item(view_path("angular_velocity", k), three ? N + " 3" : N, "Float", 8))
        << attribute("contact_stress", three ? "Tensor" : "Matrix",
                     item(view_path("contact_stress", k), N + (three ? " 9" : " 4"), "Float", 8))
        << attribute("radius", "Scalar", item(kAll + "radius", N, "Float", 8))
        << attribute("species", "Scalar", item(kAll + "species", N, "Int", 4))
        << attribute("id", "Scalar", item(kAll + "id", N, "Int", 8)) << "   </Grid>\n";
    }
    o << "  </Grid>\n </Domain>\n</Xdmf>\n";
    close_checked(o, xdmf);
  }
  partial.commit();
}

}  // namespace gr::dem
