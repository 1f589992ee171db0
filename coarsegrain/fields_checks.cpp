#include "coarsegrain/fields_checks.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/case_info.hpp"
#include "common/errors.hpp"

#include "coarsegrain/fields_file.hpp"

namespace gr::coarsegrain {
namespace {

// The fields every planar / line group holds, each with NAME_error beside it.
const char* const kPlanarFields[] = {"phi", "vx",       "Txx",       "Tyy", "Tzz", "sigma_xz", "sigma_zz",
                                     "sigma_xx", "P", "tau", "gamma_dot", "mu", "I",   "Theta"};
const char* const kLineFields[] = {"phi", "vx", "Txx", "P", "tau", "gamma_dot", "mu", "I", "Theta", "n_y", "n_z"};
constexpr unsigned kAllCutBits = kCutLowShear | kCutDilute | kCutNearWall | kCutNoPressure;

std::string show(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

class Checker {
 public:
  Checker(h5::Location file, std::string group) : file_(file), group_(std::move(group)), name_(h5::file_name(file)) {}

  [[noreturn]] void damaged(const std::string& dataset, const std::string& what) const {
    throw IoError(name_ + ": damaged fields file: " + group_ + "/" + dataset + ": " + what);
  }

  // A float dataset of the given shape, every value finite (and >= 0 when
  // `non_negative`).
  std::vector<double> finite(const std::string& dataset, const h5::Dims& shape, bool non_negative = false) const {
    const std::string path = group_ + "/" + dataset;
    if (!h5::exists(file_, path)) damaged(dataset, "missing");
    h5::Dims dims;
    std::vector<double> v = h5::read_array<double>(file_, path, &dims);
    if (dims != shape) damaged(dataset, "shape " + text(dims) + ", expected " + text(shape));
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (!std::isfinite(v[k])) damaged(dataset, "non-finite value " + show(v[k]) + " at index " + std::to_string(k));
      if (non_negative && v[k] < 0) damaged(dataset, "negative value " + show(v[k]) + " at index " + std::to_string(k));
    }
    return v;
  }

  // A 1-D coordinate: non-empty, finite and strictly increasing.
  std::vector<double> axis(const std::string& dataset) const {
    const std::string path = group_ + "/" + dataset;
    if (!h5::exists(file_, path)) damaged(dataset, "missing");
    const h5::Dims dims = h5::shape(file_, path);
    if (dims.size() != 1 || dims[0] == 0) damaged(dataset, "shape " + text(dims) + ", expected a non-empty list");
    std::vector<double> v = finite(dataset, dims);
    for (std::size_t k = 1; k < v.size(); ++k)
      if (!(v[k] > v[k - 1]))
        damaged(dataset, "not increasing at index " + std::to_string(k) + " (" + show(v[k - 1]) + ", " + show(v[k]) + ")");
    return v;
  }

  // The fields present (a reader that needs one that is missing says so
  // itself; fit, for one, reads only I, mu, Theta and phi).
  void fields(const char* const* names, std::size_t count, const h5::Dims& shape) const {
    for (std::size_t i = 0; i < count; ++i) {
      const std::string error = std::string(names[i]) + "_error";
      if (h5::exists(file_, group_ + "/" + names[i])) finite(names[i], shape);
      if (h5::exists(file_, group_ + "/" + error)) finite(error, shape, /*non_negative=*/true);
    }
  }

  void cut(const h5::Dims& shape) const {
    const std::string path = group_ + "/cut";
    if (!h5::exists(file_, path)) damaged("cut", "missing");
    h5::Dims dims;
    const auto c = h5::read_array<std::uint8_t>(file_, path, &dims);
    if (dims != shape) damaged("cut", "shape " + text(dims) + ", expected " + text(shape));
    for (std::size_t k = 0; k < c.size(); ++k)
      if (c[k] & ~kAllCutBits) damaged("cut", "flags " + std::to_string(c[k]) + " at index " + std::to_string(k) + " (bits 1, 2, 4, 8 only)");
  }

  // Attributes of the group that readers use as counts or lengths.
  void count_attribute(const char* name, long long max) const {
    const h5::Handle g = h5::open_group(file_, group_);
    if (!h5::has_attribute(g.id(), name)) return;
    long long v = 0;
    try {
      v = h5::read_integer_attribute(g.id(), name);
    } catch (const IoError&) {
      damaged(std::string("@") + name, "not an integer");
    }
    if (v < 0 || v > max) damaged(std::string("@") + name, std::to_string(v) + " outside [0, " + std::to_string(max) + "]");
  }
  void real_attribute(const char* name) const {
    const h5::Handle g = h5::open_group(file_, group_);
    if (!h5::has_attribute(g.id(), name)) return;
    double v = 0;
    try {
      v = h5::read_double_attribute(g.id(), name);
    } catch (const IoError&) {
      damaged(std::string("@") + name, "not a number");
    }
    if (!std::isfinite(v)) damaged(std::string("@") + name, "non-finite value " + show(v));
  }

 private:
  static std::string text(const h5::Dims& d) {
    std::string s = "(";
    for (std::size_t i = 0; i < d.size(); ++i) s += (i ? ", " : "") + std::to_string(d[i]);
    return s + ")";
  }

  h5::Location file_;
  std::string group_, name_;
};

void check_planar(h5::Location file) {
  const Checker c(file, kPlanarGroup);
  const h5::Dims shape{c.axis("z").size()};
  c.fields(kPlanarFields, std::size(kPlanarFields), shape);
  c.cut(shape);
  constexpr long long kMaxSnapshots = 1LL << 40;
  for (const char* n : {"start_snapshot", "snapshots_used", "snapshots_total", "jackknife_blocks"})
    c.count_attribute(n, kMaxSnapshots);
  c.count_attribute("steady_state_doubtful", 1);
  for (const char* n : {"start_time", "statistical_inefficiency", "averaging_time", "wall_bottom", "wall_top",
                        "plane_spacing"})
    c.real_attribute(n);
}

void check_lines(h5::Location file) {
  const Checker c(file, kLinesGroup);
  const h5::Dims shape{c.axis("y").size(), c.axis("z").size()};
  c.fields(kLineFields, std::size(kLineFields), shape);
  c.cut(shape);
  for (const char* n : {"start_snapshot", "snapshots_used", "jackknife_blocks"}) c.count_attribute(n, 1LL << 40);
  for (const char* n : {"statistical_inefficiency", "averaging_time", "floor"}) c.real_attribute(n);
}

}  // namespace

void check_fields_file(h5::Location file) {
  h5::check_format(file, "fields file", kFieldsFormat);
  if (h5::exists(file, kPlanarGroup)) check_planar(file);
  if (h5::exists(file, kLinesGroup)) check_lines(file);
}

}  // namespace gr::coarsegrain
