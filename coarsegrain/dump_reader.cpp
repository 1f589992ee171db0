#include "coarsegrain/dump_reader.hpp"

#include "common/errors.hpp"

namespace gr::cg {

DumpReader::DumpReader(const std::string& path) : file_(path, h5::Mode::ReadOnly) {
  const h5::Location f = file_.id();
  if (!h5::exists(f, "h5md") || !h5::exists(f, "particles/all/position/value"))
    throw InputError(path, 0, "", "not an H5MD particle dump");
  frames_ = h5::rows(f, "particles/all/position/value");
  radius_ = h5::read_array<double>(f, "particles/all/radius");
  n_ = radius_.size();
  const auto species = h5::read_array<std::int32_t>(f, "particles/all/species");
  kind_.assign(species.begin(), species.end());
  time_ = h5::read_array<double>(f, "particles/all/position/time");
  const auto edges = h5::read_array<double>(f, "particles/all/box/edges");
  h5::Handle box = h5::open_group(f, "particles/all/box");
  frame_.dimension = static_cast<int>(h5::read_integer_attribute(box.id(), "spatial_dimension"));
  frame_.Lx = edges.at(0);
  frame_.Ly = frame_.dimension == 3 ? edges.at(1) : 0.0;
  frame_.le_velocity = h5::read_double_attribute(box.id(), "lees_edwards_velocity");
  frame_.periodic_z = h5::read_integer_attribute(box.id(), "periodic_z") != 0;
  frame_.Lz = frame_.periodic_z ? edges.at(2) : 0.0;
  frame_.n = n_;
  for (auto* v : {&x_, &y_, &z_, &vx_, &vy_, &vz_}) v->resize(n_);
}

const ParticleFrame& DumpReader::frame(std::size_t k) {
  const h5::Location f = file_.id();
  pos_ = h5::read_rows<double>(f, "particles/all/position/value", k, 1);
  vel_ = h5::read_rows<double>(f, "particles/all/velocity/value", k, 1);
  stress_ = h5::read_rows<double>(f, "particles/all/contact_stress/value", k, 1);
  for (std::size_t i = 0; i < n_; ++i) {
    x_[i] = pos_[3 * i];
    y_[i] = pos_[3 * i + 1];
    z_[i] = pos_[3 * i + 2];
    vx_[i] = vel_[3 * i];
    vy_[i] = vel_[3 * i + 1];
    vz_[i] = vel_[3 * i + 2];
  }
  frame_.x = x_.data();
  frame_.y = y_.data();
  frame_.z = z_.data();
  frame_.vx = vx_.data();
  frame_.vy = vy_.data();
  frame_.vz = vz_.data();
  frame_.radius = radius_.data();
  frame_.kind = kind_.data();
  frame_.contact_stress = stress_.data();
  frame_.time = time_.at(k);
  return frame_;
}

}  // namespace gr::cg
