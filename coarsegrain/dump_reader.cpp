#include "coarsegrain/dump_reader.hpp"

#include <algorithm>
#include <cmath>

#include "common/case_info.hpp"
#include "common/errors.hpp"

namespace gr::coarsegrain {
namespace {

const std::string kAll = "particles/all/";

// A frame's numbers must be finite: a NaN position would index outside every
// bin. Damaged data is an I/O error (exit 4) naming the file, dataset and frame.
void require_finite(const std::vector<double>& v, const std::string& file, const std::string& dataset,
                    std::size_t frame, std::size_t per_particle) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw IoError(file + ": damaged dump: " + dataset + " frame " + std::to_string(frame) + " holds " +
                    std::to_string(v[i]) + (per_particle ? " for particle " + std::to_string(i / per_particle) : ""));
}

}  // namespace

DumpReader::DumpReader(const std::string& path) : file_(path, h5::Mode::ReadOnly) {
  const h5::Location f = file_.id();
  if (!h5::exists(f, "h5md") || !h5::exists(f, kAll + "position/value") || !h5::exists(f, kAll + "box/edges/value"))
    throw InputError(path, 0, "", "not an H5MD particle dump (or one older than the layout of docs/file-formats.md)");
  h5::check_format(f, "particle dump", kDumpFormat);
  // The frames are read one at a time (read_rows, unverified), so their
  // checksums are verified here, streaming, before any frame is used.
  for (const char* d : {"position/value", "velocity/value", "contact_stress/value", "box/edges/value"})
    h5::verify_checksum(f, kAll + d);
  h5::Handle box = h5::open_group(f, kAll + "box");
  dimension_ = static_cast<int>(h5::read_integer_attribute(box.id(), "dimension"));
  if (dimension_ != 2 && dimension_ != 3)
    throw InputError(path, 0, "", "box dimension " + std::to_string(dimension_) + " (2 or 3 expected)");
  const std::vector<std::string> boundary = h5::read_string_list_attribute(box.id(), "boundary");
  if (boundary.size() != static_cast<std::size_t>(dimension_))
    throw InputError(path, 0, "", "box boundary has " + std::to_string(boundary.size()) + " entries");
  const auto D = static_cast<h5::Size>(dimension_);

  frames_ = h5::rows(f, kAll + "position/value");
  radius_ = h5::read_array<double>(f, kAll + "radius");
  n_ = radius_.size();
  const auto species = h5::read_array_shaped<std::int32_t>(f, kAll + "species", {n_});
  kind_.assign(species.begin(), species.end());
  {
    time_ = h5::read_array<double>(f, kAll + "position/time");
    if (time_.size() != frames_)
      throw IoError(path + ": damaged dump: " + kAll + "position/time has " + std::to_string(time_.size()) +
                    " entries for " + std::to_string(frames_) + " frames of position/value");
    require_finite(time_, path, kAll + "position/time", 0, 0);
    for (std::size_t k = 1; k < time_.size(); ++k)
      if (!(time_[k] > time_[k - 1]))
        throw IoError(path + ": damaged dump: " + kAll + "position/time is not increasing at frame " + std::to_string(k));
    require_finite(radius_, path, kAll + "radius", 0, 1);
    for (std::size_t i = 0; i < n_; ++i) {
      if (!(radius_[i] > 0) || radius_[i] > 1e3)
        throw IoError(path + ": damaged dump: " + kAll + "radius of particle " + std::to_string(i) + " is " +
                      std::to_string(radius_[i]));
      if (species[i] < 0 || species[i] > 2)
        throw IoError(path + ": damaged dump: " + kAll + "species of particle " + std::to_string(i) + " is " +
                      std::to_string(species[i]) + " (0 free, 1 bottom wall, 2 top wall)");
    }
    if (n_ == 0) throw IoError(path + ": damaged dump: " + kAll + "radius: no particles");
  }
  const auto check = [&](const std::string& p, h5::Dims row) {
    row.insert(row.begin(), frames_);
    if (h5::shape(f, p) != row) throw InputError(path, 0, "", p + " does not match position/value's frames and particles");
  };
  check(kAll + "position/value", {n_, D});
  check(kAll + "velocity/value", {n_, D});
  check(kAll + "contact_stress/value", {n_, D * D});
  check(kAll + "box/edges/value", {D, D});

  frame_.dimension = dimension_;
  frame_.periodic_z = boundary.back() == "periodic";
  frame_.le_velocity = h5::read_array_shaped<double>(f, "parameters/lees_edwards_velocity", {}).at(0);
  frame_.n = n_;
  for (auto* v : {&x_, &y_, &z_, &vx_, &vy_, &vz_}) v->assign(n_, 0.0);
  stress_.assign(9 * n_, 0.0);
}

// Finite is not enough: the planes and lines are sized from the frame's
// extent, so a box length or a position far beyond any case's would size an
// absurd grid (or overflow an index). Limits well above the largest case.
void DumpReader::check_geometry(std::size_t k) const {
  const std::string& path = file_.path();
  auto bad = [&](const std::string& what) {
    throw IoError(path + ": damaged dump: frame " + std::to_string(k) + ": " + what);
  };
  constexpr double kMaxLength = 1e6, kMaxHeight = 1e5;
  if (!(frame_.Lx > 0) || frame_.Lx > kMaxLength) bad("box/edges/value: Lx = " + std::to_string(frame_.Lx));
  if (dimension_ == 3 && (!(frame_.Ly > 0) || frame_.Ly > kMaxLength)) bad("box/edges/value: Ly = " + std::to_string(frame_.Ly));
  if (frame_.periodic_z && (!(frame_.Lz > 0) || frame_.Lz > kMaxLength)) bad("box/edges/value: Lz = " + std::to_string(frame_.Lz));
  double lo = z_[0], hi = z_[0];
  for (std::size_t i = 0; i < n_; ++i) {
    if (x_[i] < -frame_.Lx || x_[i] > 2 * frame_.Lx) bad("position/value: x of particle " + std::to_string(i) + " far outside the box");
    if (dimension_ == 3 && (y_[i] < -frame_.Ly || y_[i] > 2 * frame_.Ly))
      bad("position/value: y of particle " + std::to_string(i) + " far outside the box");
    lo = std::min(lo, z_[i]);
    hi = std::max(hi, z_[i]);
  }
  if (hi - lo > kMaxHeight) bad("position/value: heights span " + std::to_string(hi - lo) + " d, far beyond a case's");
}

const ParticleFrame& DumpReader::frame(std::size_t k) {
  const h5::Location f = file_.id();
  pos_ = h5::read_rows<double>(f, kAll + "position/value", k, 1);
  vel_ = h5::read_rows<double>(f, kAll + "velocity/value", k, 1);
  sig_ = h5::read_rows<double>(f, kAll + "contact_stress/value", k, 1);
  const std::vector<double> edges = h5::read_rows<double>(f, kAll + "box/edges/value", k, 1);
  const std::string& path = file_.path();
  const std::size_t D = static_cast<std::size_t>(dimension_);
  require_finite(pos_, path, kAll + "position/value", k, D);
  require_finite(vel_, path, kAll + "velocity/value", k, D);
  require_finite(sig_, path, kAll + "contact_stress/value", k, D * D);
  require_finite(edges, path, kAll + "box/edges/value", k, 0);
  if (dimension_ == 3) {
    for (std::size_t i = 0; i < n_; ++i) {
      x_[i] = pos_[3 * i];
      y_[i] = pos_[3 * i + 1];
      z_[i] = pos_[3 * i + 2];
      vx_[i] = vel_[3 * i];
      vy_[i] = vel_[3 * i + 1];
      vz_[i] = vel_[3 * i + 2];
    }
    stress_ = sig_;
    frame_.Lx = edges[0];
    frame_.Ly = edges[4];
    frame_.Lz = frame_.periodic_z ? edges[8] : 0.0;
  } else {
    // (x, z) -> (x, y = 0, z); sigma's xx xz zx zz -> the 3x3 tensor's 0 2 6 8.
    for (std::size_t i = 0; i < n_; ++i) {
      x_[i] = pos_[2 * i];
      z_[i] = pos_[2 * i + 1];
      vx_[i] = vel_[2 * i];
      vz_[i] = vel_[2 * i + 1];
      stress_[9 * i + 0] = sig_[4 * i + 0];
      stress_[9 * i + 2] = sig_[4 * i + 1];
      stress_[9 * i + 6] = sig_[4 * i + 2];
      stress_[9 * i + 8] = sig_[4 * i + 3];
    }
    frame_.Lx = edges[0];
    frame_.Ly = 0.0;
    frame_.Lz = frame_.periodic_z ? edges[3] : 0.0;
  }
  check_geometry(k);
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

}  // namespace gr::coarsegrain
