#include "dem/h5md_dump.hpp"

#include <fstream>
#include <memory>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/hdf5_file.hpp"
#include "common/version.hpp"

namespace gr::dem {
namespace {

const char* const kElements[] = {"position", "velocity", "angular_velocity", "contact_stress"};

std::string base_name(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

H5mdDump::H5mdDump(const std::string& path, const SimulationState& s, bool restart, std::int64_t keep_frames,
                   double lees_edwards_velocity)
    : path_(path), n_(s.particles.size()), dimension_(s.box.dimension) {
  const std::string part = partial_name(path);
  if (restart) {
    h5::File f(part, h5::Mode::ReadWrite);
    for (const char* e : kElements) {
      const std::string g = std::string("particles/all/") + e;
      for (const char* d : {"/step", "/time", "/value"}) h5::set_rows(f.id(), g + d, static_cast<h5::Size>(keep_frames));
    }
    f.close();
    frames_ = keep_frames;
    return;
  }
  h5::File f(part, h5::Mode::Truncate);
  const h5::Location root = f.id();
  {
    h5::Handle h = h5::ensure_group(root, "h5md");
    // H5MD keeps its version as an attribute of /h5md.
    h5::write_attribute(h.id(), "version", std::vector<std::int32_t>{1, 1});
    h5::Handle author = h5::ensure_group(root, "h5md/author");
    h5::write_attribute(author.id(), "name", std::string("granular-rheology dem-run"));
    h5::Handle creator = h5::ensure_group(root, "h5md/creator");
    h5::write_attribute(creator.id(), "name", std::string("dem-run"));
    h5::write_attribute(creator.id(), "version", std::string(kGitDescribe));
  }
  const ParticleState& p = s.particles;
  const std::vector<std::uint32_t> at = p.index_of_id();
  const h5::Size n = n_;
  {
    h5::Handle box = h5::ensure_group(root, "particles/all/box");
    h5::write_attribute(box.id(), "dimension", static_cast<long long>(3));
    // Not H5MD: the Lees-Edwards image velocity, needed to coarse-grain across z.
    h5::write_attribute(box.id(), "lees_edwards_velocity", lees_edwards_velocity);
    h5::write_attribute(box.id(), "spatial_dimension", static_cast<long long>(s.box.dimension));
    h5::write_attribute(box.id(), "periodic_z", static_cast<long long>(s.box.periodic_z ? 1 : 0));
    h5::write_attribute(box.id(), "boundary",
                        std::vector<std::string>{"periodic", s.box.dimension == 3 ? "periodic" : "none",
                                                 s.box.periodic_z ? "periodic" : "none"});
    double top = 0;
    for (double z : p.z) top = std::max(top, z);
    h5::write_array<double>(root, "particles/all/box/edges",
                            {s.box.Lx, s.box.dimension == 3 ? s.box.Ly : 1.0, s.box.periodic_z ? s.box.Lz : top}, {3});
  }
  std::vector<double> radius(n);
  std::vector<std::int32_t> species(n);
  std::vector<std::int64_t> ids(n);
  for (std::size_t id = 0; id < n; ++id) {
    radius[id] = p.final_radius[at[id]];
    species[id] = p.kind[at[id]];
    ids[id] = static_cast<std::int64_t>(id);
  }
  h5::write_array(root, "particles/all/radius", radius, {n});
  h5::write_array(root, "particles/all/species", species, {n});
  h5::write_array(root, "particles/all/id", ids, {n});
  for (const char* e : kElements) {
    const std::string g = std::string("particles/all/") + e;
    const h5::Size width = std::string(e) == "contact_stress" ? 9 : 3;
    h5::create_extendible<std::int64_t>(root, g + "/step", {}, 64);
    h5::create_extendible<double>(root, g + "/time", {}, 64);
    h5::create_extendible<double>(root, g + "/value", {n, width}, 1);
  }
}

void H5mdDump::append(const SimulationState& s, double time, const std::vector<double>& contact_stress) {
  h5::File f(partial_name(path_), h5::Mode::ReadWrite);
  const ParticleState& p = s.particles;
  const std::vector<std::uint32_t> at = p.index_of_id();
  std::vector<double> pos(3 * n_), vel(3 * n_), ang(3 * n_), sig(9 * n_);
  for (std::size_t id = 0; id < n_; ++id) {
    const std::uint32_t k = at[id];
    // Positions wrapped into the periodic box for viewing.
    pos[3 * id] = wrap(p.x[k], s.box.Lx);
    pos[3 * id + 1] = s.box.dimension == 3 ? wrap(p.y[k], s.box.Ly) : p.y[k];
    pos[3 * id + 2] = p.z[k];
    vel[3 * id] = p.vx[k];
    vel[3 * id + 1] = p.vy[k];
    vel[3 * id + 2] = p.vz[k];
    ang[3 * id] = p.wx[k];
    ang[3 * id + 1] = p.wy[k];
    ang[3 * id + 2] = p.wz[k];
    for (int c = 0; c < 9; ++c) sig[9 * id + c] = contact_stress[9 * k + c];
  }
  const std::vector<std::vector<double>*> values = {&pos, &vel, &ang, &sig};
  for (std::size_t e = 0; e < 4; ++e) {
    const std::string g = std::string("particles/all/") + kElements[e];
    h5::append_rows<std::int64_t>(f.id(), g + "/step", {s.step});
    h5::append_rows<double>(f.id(), g + "/time", {time});
    h5::append_rows<double>(f.id(), g + "/value", *values[e]);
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
  const std::string xdmf = path_ + ".xdmf";
  const std::string h5 = base_name(path_);
  {
    std::ofstream o(partial_name(xdmf));
    o << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    auto slab = [&](const char* element, std::int64_t frame, int width) {
      std::ostringstream s;
      s << "      <DataItem ItemType=\"HyperSlab\" Dimensions=\"" << n_ << " " << width << "\">\n"
        << "       <DataItem Dimensions=\"3 3\" Format=\"XML\">" << frame << " 0 0  1 1 1  1 " << n_ << " " << width
        << "</DataItem>\n"
        << "       <DataItem Dimensions=\"" << frames_ << " " << n_ << " " << width
        << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << ":/particles/all/" << element
        << "/value</DataItem>\n      </DataItem>\n";
      return s.str();
    };
    for (std::int64_t k = 0; k < frames_; ++k) {
      o << "   <Grid Name=\"frame" << k << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << k << "\"/>\n"
        << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n_ << "\"/>\n"
        << "    <Geometry GeometryType=\"XYZ\">\n"
        << slab("position", k, 3) << "    </Geometry>\n"
        << "    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n"
        << slab("velocity", k, 3) << "    </Attribute>\n"
        << "    <Attribute Name=\"angular_velocity\" AttributeType=\"Vector\" Center=\"Node\">\n"
        << slab("angular_velocity", k, 3) << "    </Attribute>\n"
        << "    <Attribute Name=\"contact_stress\" AttributeType=\"Tensor\" Center=\"Node\">\n"
        << slab("contact_stress", k, 9) << "    </Attribute>\n"
        << "    <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">\n"
        << "     <DataItem Dimensions=\"" << n_ << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5
        << ":/particles/all/radius</DataItem>\n    </Attribute>\n"
        << "    <Attribute Name=\"species\" AttributeType=\"Scalar\" Center=\"Node\">\n"
        << "     <DataItem Dimensions=\"" << n_ << "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << h5
        << ":/particles/all/species</DataItem>\n    </Attribute>\n"
        << "   </Grid>\n";
    }
    o << "  </Grid>\n </Domain>\n</Xdmf>\n";
    if (!o) throw IoError(xdmf + ": write failed");
  }
  commit_partial(xdmf);
}

}  // namespace gr::dem
