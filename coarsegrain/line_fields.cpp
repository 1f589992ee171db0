#include "coarsegrain/line_fields.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "coarsegrain/block_jackknife.hpp"
#include "coarsegrain/time_statistics.hpp"

namespace gr::coarsegrain {
namespace {

const std::vector<std::array<const char*, 3>>& line_field_table() {
  static const std::vector<std::array<const char*, 3>> t = {
      {"phi", "1", "packing fraction <phi> (plain time mean)"},
      {"vx", "d t0-1", "mean flow velocity <v_x> = <phi v_x>/<phi>"},
      {"Txx", "d+2 t0-2", "granular temperature <T_xx> = <phi T_xx>/<phi>, T about the line's instantaneous velocity"},
      {"P", "P0", "pressure -n.sigma.n in the shearing-plane basis"},
      {"tau", "P0", "shear stress |x.sigma.n|"},
      {"gamma_dot", "t0-1", "shear rate |grad <v_x>|"},
      {"mu", "1", "stress ratio mu = tau/P (0 where P <= 0)"},
      {"I", "1", "inertial number gamma_dot d / sqrt(P/rho_s) (0 where P <= 0)"},
      {"Theta", "1", "dimensionless temperature Theta = rho_s T_xx / P (0 where P <= 0)"},
      {"n_y", "1", "y component of the gradient direction n = grad<v_x>/|grad<v_x>| (n = z where the gradient vanishes)"},
      {"n_z", "1", "z component of the gradient direction n = grad<v_x>/|grad<v_x>| (n = z where the gradient vanishes)"},
  };
  return t;
}

// As for planes: time averages of v and T are phi-weighted, so that empty
// snapshots of a line do not count as zero velocity.
bool is_weighted(std::size_t c) { return line_bin_rule().is_weighted(c); }

std::vector<double> weighted_values(const SnapshotBins& b) {
  std::vector<double> w = b.means;
  for (std::size_t r = 0; r < w.size() / kLineComponents; ++r) {
    double* p = &w[r * kLineComponents];
    for (std::size_t c = 0; c < kLineComponents; ++c)
      if (is_weighted(c)) p[c] *= p[kLPhi];
  }
  return w;
}

std::vector<std::vector<double>> derive(const std::vector<double>& m, const LineGrid& g) {
  const std::size_t nc = kLineComponents, ny = g.ny, nz = g.nz;
  auto at = [&](std::size_t j, std::size_t k, std::size_t c) {
    const std::size_t base = (j * nz + k) * nc;
    if (!is_weighted(c)) return m[base + c];
    return m[base + kLPhi] > 0 ? m[base + c] / m[base + kLPhi] : 0.0;
  };
  std::vector<std::vector<double>> v(line_field_table().size(), std::vector<double>(ny * nz, 0.0));
  const double hy = g.Ly / static_cast<double>(ny);
  for (std::size_t j = 0; j < ny; ++j) {
    const std::size_t jm = (j + ny - 1) % ny, jp = (j + 1) % ny;  // y periodic
    for (std::size_t k = 0; k < nz; ++k) {
      const std::size_t km = k == 0 ? 0 : k - 1, kp = k + 1 < nz ? k + 1 : nz - 1;
      const double gy = (at(jp, k, kLVx) - at(jm, k, kLVx)) / (2.0 * hy);
      const double gz = (at(j, kp, kLVx) - at(j, km, kLVx)) / (g.dz * static_cast<double>(kp - km));
      const double gd = std::sqrt(gy * gy + gz * gz);
      const double ny_ = gd > 0 ? gy / gd : 0.0, nz_ = gd > 0 ? gz / gd : 1.0;
      const double P = -(ny_ * ny_ * at(j, k, kLSyy) + 2.0 * ny_ * nz_ * at(j, k, kLSyz) + nz_ * nz_ * at(j, k, kLSzz));
      const double tau = std::fabs(ny_ * at(j, k, kLSxy) + nz_ * at(j, k, kLSxz));
      const bool ok = P > 0;
      const double vals[] = {at(j, k, kLPhi), at(j, k, kLVx), at(j, k, kLTxx), P, tau, gd,
                             ok ? tau / P : 0.0, ok ? gd / std::sqrt(P) : 0.0, ok ? at(j, k, kLTxx) / P : 0.0,
                             ny_, nz_};
      for (std::size_t f = 0; f < v.size(); ++f) v[f][j * nz + k] = vals[f];
    }
  }
  return v;
}

}  // namespace

const Profile& LineFields::field(const std::string& name) const {
  for (const auto& f : fields)
    if (f.name == name) return f;
  throw std::out_of_range("no field named " + name);
}

LineFields line_fields(const LineSeries& s, const ProfileOptions& o) {
  const std::size_t ns = s.snapshots(), nl = s.grid.lines(), nc = kLineComponents;
  if (ns < 2) throw std::invalid_argument("coarse-graining needs at least two snapshots");
  LineFields out;
  out.grid = s.grid;
  out.floor = s.floor;
  // Transient indicators, on every snapshot; the average starts with the
  // first bin that starts there or later.
  std::vector<double> speed(ns), phi(ns);
  for (std::size_t t = 0; t < ns; ++t) {
    speed[t] = s.indicators[t * kLineIndicators + kSpeedIndicator];
    phi[t] = s.indicators[t * kLineIndicators + kLinePackingIndicator];
  }
  std::size_t start = 0;
  if (o.start == static_cast<std::size_t>(-1)) {
    const Equilibration a = detect_equilibration(speed), b = detect_equilibration(phi);
    start = std::max(a.start, b.start);
    out.start_indicator = line_indicator_name(a.start >= b.start ? kSpeedIndicator : kLinePackingIndicator);
  } else {
    start = std::min(o.start, ns - 2);
    out.start_indicator = "none (given)";
  }
  const SnapshotBins bins = closed_bins(s.bins, line_bin_rule());
  const BinSpan span = bins_from(bins, start);
  out.start = span.first_snapshot;
  out.snapshots_used = ns - out.start;
  for (const auto* series : {&speed, &phi}) {
    const std::vector<double> tail(series->begin() + static_cast<long>(out.start), series->end());
    out.inefficiency = std::max(out.inefficiency, statistical_inefficiency(tail));
  }
  out.averaging_time = s.time.back() - s.time[out.start] +
                       (s.time.back() - s.time.front()) / static_cast<double>(ns - 1);
  const std::size_t min_len = static_cast<std::size_t>(std::ceil(2.0 * out.inefficiency));
  out.blocks = std::clamp<std::size_t>(out.snapshots_used / std::max<std::size_t>(1, min_len), 2, o.max_blocks);
  out.blocks = std::min(out.blocks, bins.bins() - span.first_bin);
  const JackknifeResult jk = block_jackknife(weighted_values(bins), nl * nc, span.first_bin, bins.bins(), out.blocks,
                                             [&](const std::vector<double>& m) { return derive(m, s.grid); },
                                             bin_weights(bins));
  for (std::size_t f = 0; f < jk.value.size(); ++f) {
    Profile p;
    p.name = line_field_table()[f][0];
    p.unit = line_field_table()[f][1];
    p.description = line_field_table()[f][2];
    p.value = jk.value[f];
    p.error = jk.error[f];
    out.fields.push_back(std::move(p));
  }
  out.cut.assign(nl, 0);
  const auto &gd = out.field("gamma_dot").value, &ph = out.field("phi").value, &P = out.field("P").value;
  for (std::size_t j = 0; j < s.grid.ny; ++j) {
    for (std::size_t k = 0; k < s.grid.nz; ++k) {
      const std::size_t l = j * s.grid.nz + k;
      std::uint8_t c = 0;
      if (gd[l] * out.averaging_time < o.min_total_shear) c |= kCutLowShear;
      if (ph[l] < o.min_phi) c |= kCutDilute;
      if (s.grid.z(k) - s.floor < o.wall_distance) c |= kCutNearWall;
      if (!(P[l] > 0)) c |= kCutNoPressure;
      out.cut[l] = c;
    }
  }
  return out;
}

}  // namespace gr::coarsegrain
