#include "continuum/dem_section.hpp"

#include "continuum/relative_l2.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "coarsegrain/fields_checks.hpp"
#include "common/file_seal.hpp"
#include "coarsegrain/fields_file.hpp"
#include "common/errors.hpp"
#include "common/hdf5_file.hpp"

namespace gr::continuum {
namespace {

constexpr std::uint8_t kDilute = coarsegrain::kCutDilute, kNoPressure = coarsegrain::kCutNoPressure;

// Bilinear interpolation on the line grid, periodic in y, over usable lines
// only (weights renormalised); nullopt outside the z range or without usable
// corners.
std::optional<double> interpolate(const DemLineFields& d, const std::vector<double>& f, double y, double z) {
  const double dy = d.Ly / static_cast<double>(d.ny);
  const double dz = d.nz > 1 ? d.z[1] - d.z[0] : 1.0;
  const double fy = y / dy - 0.5, fz = (z - d.z[0]) / dz;
  if (fz < -0.5 || fz > static_cast<double>(d.nz) - 0.5) return std::nullopt;
  const double jy = std::floor(fy), kz = std::floor(fz);
  const double ty = fy - jy, tz = fz - kz;
  double sum = 0, weight = 0;
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      const long k = static_cast<long>(kz) + b;
      if (k < 0 || k >= static_cast<long>(d.nz)) continue;
      long j = (static_cast<long>(jy) + a) % static_cast<long>(d.ny);
      if (j < 0) j += static_cast<long>(d.ny);
      const std::size_t l = static_cast<std::size_t>(j) * d.nz + static_cast<std::size_t>(k);
      if (!d.usable[l] || !std::isfinite(f[l])) continue;
      const double w = (a ? ty : 1 - ty) * (b ? tz : 1 - tz);
      sum += w * f[l];
      weight += w;
    }
  }
  if (!(weight > 1e-9)) return std::nullopt;
  return sum / weight;
}

}  // namespace

DemLineFields read_dem_line_fields(const std::string& path) {
  DemLineFields d;
  d.path = path;
  verify_seal(path, "fields file");  // before HDF5 parses a byte of it
  h5::File file(path, h5::Mode::ReadOnly);
  if (!coarsegrain::has_line_fields(file.id()))
    throw IoError(path + ": no inclined-chute line fields (/" + std::string(coarsegrain::kLinesGroup) +
                  " with Theta); run dem-run on an inclined_chute case, or cg --lines");
  d.group = coarsegrain::kLinesGroup;
  coarsegrain::check_fields_file(file.id());  // format, shapes, finite values (checksums: on every read)
  d.run_case = coarsegrain::read_case_info(file.id());
  const std::string g = d.group + "/";
  d.y = h5::read_array<double>(file.id(), g + "y");
  d.z = h5::read_array<double>(file.id(), g + "z");
  d.theta = h5::read_array<double>(file.id(), g + "Theta");
  d.vx = h5::read_array<double>(file.id(), g + "vx");
  d.vx_error = h5::read_array<double>(file.id(), g + "vx_error");
  d.phi = h5::read_array<double>(file.id(), g + "phi");
  const std::vector<std::uint8_t> cut = h5::read_array<std::uint8_t>(file.id(), g + "cut");
  d.ny = d.y.size();
  d.nz = d.z.size();
  if (d.ny < 2 || d.nz < 2 || d.theta.size() != d.ny * d.nz || d.vx.size() != d.theta.size() ||
      d.phi.size() != d.theta.size() ||
      cut.size() != d.theta.size())
    throw IoError(path + ": " + d.group + " has inconsistent shapes");
  // Lines sit at y_j = (j + 1/2) Ly / ny (coarsegrain/line_series.hpp), so
  // the files without the snapshot series (cg --no-series) still give Ly.
  d.Ly = 2.0 * static_cast<double>(d.ny) * d.y[0];
  if (!(d.Ly > 0) || std::fabs(d.y[1] - d.y[0] - d.Ly / static_cast<double>(d.ny)) > 1e-9 * d.Ly)
    throw IoError(path + ": " + d.group + "/y is not the uniform line grid y_j = (j + 1/2) Ly / ny");
  {
    h5::Handle group = h5::open_group(file.id(), d.group);
    d.floor = h5::read_double_attribute(group.id(), "floor");
  }
  d.usable.resize(cut.size());
  for (std::size_t l = 0; l < cut.size(); ++l) d.usable[l] = (cut[l] & (kDilute | kNoPressure)) == 0;
  return d;
}

std::optional<double> section_value(const DemLineFields& d, const std::vector<double>& f, double y_c, double z_c,
                                    bool odd) {
  const double q = 0.25 * d.Ly, z = z_c + d.floor;
  const double ys[4] = {q + y_c, 3 * q - y_c, 3 * q + y_c, q - y_c};
  const double sign[4] = {1, 1, odd ? -1.0 : 1.0, odd ? -1.0 : 1.0};
  double sum = 0;
  int n = 0;
  for (int i = 0; i < 4; ++i) {
    double y = std::fmod(ys[i], d.Ly);
    if (y < 0) y += d.Ly;
    if (const auto v = interpolate(d, f, y, z)) {
      sum += sign[i] * *v;
      ++n;
    }
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

std::vector<double> theta_at_cells(const DemLineFields& d, const ChuteGrid& g) {
  const std::size_t cy = g.cells_y(), cz = g.cells_z();
  std::vector<double> theta(g.cells(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t j = 0; j < cy; ++j) {
    for (std::size_t k = 0; k < cz; ++k) {
      const auto v = section_value(d, d.theta, g.y(j) + 0.5 * g.hy(), g.z(k) + 0.5 * g.hz(), false);
      if (v && *v > 0) theta[g.cell(j, k)] = *v;
    }
    for (std::size_t k = 0; k < cz; ++k) {
      if (std::isfinite(theta[g.cell(j, k)])) continue;
      for (std::size_t off = 1; off < cz; ++off) {
        if (k >= off && std::isfinite(theta[g.cell(j, k - off)])) {
          theta[g.cell(j, k)] = theta[g.cell(j, k - off)];
          break;
        }
        if (k + off < cz && std::isfinite(theta[g.cell(j, k + off)])) {
          theta[g.cell(j, k)] = theta[g.cell(j, k + off)];
          break;
        }
      }
      if (!std::isfinite(theta[g.cell(j, k)]))
        throw InputError(d.path, 0, "--theta-file",
                         "no usable Theta (> 0, from lines with phi >= 0.4 and P > 0) in the DEM column at y = " +
                             std::to_string(g.y(j) + 0.5 * g.hy()) + " d: the file cannot drive the theta model");
    }
  }
  return theta;
}

double mass_equivalent_depth(const DemLineFields& d, double phi, const std::string& flag) {
  if (!(phi > 0)) throw std::invalid_argument("mass_equivalent_depth needs phi > 0");
  if (d.nz < 2 || d.phi.size() != d.ny * d.nz) throw InputError(d.path, 0, flag, "no packing fraction on the lines");
  const double dz = d.z[1] - d.z[0];
  double column = 0, top = 0;
  for (std::size_t k = 0; k < d.nz; ++k) {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t j = 0; j < d.ny; ++j) {
      const double p = d.phi[j * d.nz + k];
      if (!std::isfinite(p)) continue;
      sum += p;
      ++n;
    }
    const double mean = n ? sum / static_cast<double>(n) : 0.0;
    column += mean * dz;
    if (k + 1 == d.nz) top = mean;
  }
  // The top row must lie above the surface (dilute, phi < 0.4 like the
  // coarse-graining's cut; in practice ~0): otherwise mass above the grid is missed.
  if (!(column > 0) || top >= 0.4)
    throw InputError(d.path, 0, flag,
                     "cannot measure the DEM layer's depth: " +
                         (column > 0 ? "the line fields end at " + std::to_string(d.z.back() - d.floor) +
                                           " d above the floor inside the layer (mean phi " + std::to_string(top) + ")"
                                     : std::string("no finite packing fraction on the lines")) +
                         "; pass --H");
  return column / phi;
}

SectionComparison compare_with_dem(const DemLineFields& d, const ChuteGrid& g, const std::vector<double>& v) {
  SectionComparison c;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  c.v_dem.assign(g.nodes(), nan);
  c.v_dem_error.assign(g.nodes(), nan);
  for (std::size_t j = 0; j < g.ny; ++j) {
    for (std::size_t k = 0; k < g.nz; ++k) {
      const auto vd = section_value(d, d.vx, g.y(j), g.z(k), true);
      if (!vd) continue;
      c.v_dem[g.node(j, k)] = *vd;
      // Errors of the images averaged as if independent: the rms over sqrt(4).
      c.v_dem_error[g.node(j, k)] = section_value(d, d.vx_error, g.y(j), g.z(k), false).value_or(nan) / 2.0;
      ++c.nodes_compared;
    }
  }
  c.relative_l2 = relative_l2_error(v, c.v_dem);
  return c;
}

}  // namespace gr::continuum
