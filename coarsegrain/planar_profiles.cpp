#include "coarsegrain/planar_profiles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "coarsegrain/block_jackknife.hpp"
#include "coarsegrain/time_statistics.hpp"

namespace gr::coarsegrain {
namespace {

// The derived profiles, computed from per-plane means of the components.
struct Derived {
  std::vector<std::vector<double>> v;  // [field][plane]
};

const std::vector<std::array<const char*, 3>>& field_table() {
  static const std::vector<std::array<const char*, 3>> t = {
      {"phi", "1", "packing fraction <phi> (plain time mean)"},
      {"vx", "d t0-1", "mean flow velocity <v_x> = <phi v_x>/<phi>"},
      {"Txx", "d+2 t0-2", "granular temperature <T_xx> = <phi T_xx>/<phi>, T about the plane's instantaneous velocity"},
      {"Tyy", "d+2 t0-2", "granular temperature <T_yy>, as T_xx"},
      {"Tzz", "d+2 t0-2", "granular temperature <T_zz>, as T_xx"},
      {"sigma_xz", "P0", "symmetrised shear stress (tension positive), kinetic + contact"},
      {"sigma_zz", "P0", "normal stress sigma_zz (tension positive), kinetic + contact"},
      {"sigma_xx", "P0", "normal stress sigma_xx (tension positive), kinetic + contact"},
      {"P", "P0", "pressure -sigma_zz"},
      {"tau", "P0", "shear stress tau = |sigma_xz|"},
      {"gamma_dot", "t0-1", "shear rate |d<v_x>/dz| (central differences)"},
      {"mu", "1", "stress ratio mu = tau/P (0 where P <= 0)"},
      {"I", "1", "inertial number (3D: gamma_dot d/sqrt(P/rho_s); 2D: gamma_dot/sqrt(P/m), m = rho_s pi d^2/4; 0 where P <= 0)"},
      {"Theta", "1", "dimensionless temperature Theta = rho_s T_xx / P (0 where P <= 0); the paper's definition"},
      {"Txx_centre", "d+2 t0-2",
       "granular temperature <T_xx> about the mean velocity at each particle's own centre (interpolated linearly "
       "between the snapshot's plane velocities), phi-weighted"},
      {"vx_variance", "d+2 t0-2",
       "variance over the steady snapshots of the plane's instantaneous velocity v_x(z_k, t), phi-weighted: "
       "<phi v_x^2>/<phi> - <v_x>^2 (the collective motion the plane mean removes)"},
      {"Theta_centre", "1", "Theta_centre = rho_s T_xx_centre / P (0 where P <= 0)"},
      {"Theta_collective", "1",
       "Theta_collective = rho_s (T_xx_centre + vx_variance) / P: the fluctuation about the time-mean flow "
       "at the particle's centre (0 where P <= 0)"},
  };
  return t;
}

// The averaged rows hold phi-weighted velocity and temperature (see
// weighted_values), so that snapshots in which a plane is empty do not count
// as zero velocity: <v> = <phi v>/<phi>, <T> = <phi T>/<phi>. They also hold
// one column more than the series, phi (v_x - s_k)^2, so that the variance
// over snapshots of the plane velocity comes out of the same (jackknifed)
// means. The shift s_k (the plane's mean bin velocity over all snapshots)
// leaves the variance unchanged and keeps <(v - s)^2> - (<v> - s)^2 from
// cancelling away its digits when the flow is fast and its fluctuations small.
// The rows are bins of snapshots (snapshot_bins.hpp): a bin's phi (v - s)^2
// summed over its snapshots is n phi_b (var_b + (v_b - s)^2), the within-bin
// variance var_b plus the bin mean's own offset.
constexpr std::size_t kPhiVx2 = kPlanarComponents;      // the extra column
constexpr std::size_t kAveraged = kPlanarComponents + 1;  // columns of an averaged row

bool is_weighted(std::size_t c) { return planar_bin_rule().is_weighted(c) || c == kPhiVx2; }

std::vector<double> velocity_shift(const PlanarSeries& s, const SnapshotBins& b) {
  const std::size_t nk = s.grid.count, nb = b.bins();
  std::vector<double> shift(nk, 0.0);
  std::size_t n = 0;
  for (std::size_t t = 0; t < nb; ++t) {
    const double w = static_cast<double>(b.counts[t]);
    for (std::size_t k = 0; k < nk; ++k) shift[k] += w * b.means[(t * nk + k) * kPlanarComponents + kVx];
    n += b.counts[t];
  }
  for (double& v : shift) v /= static_cast<double>(std::max<std::size_t>(n, 1));
  return shift;
}

std::vector<double> weighted_values(const PlanarSeries& s, const SnapshotBins& b, const std::vector<double>& shift) {
  const std::size_t rows = b.means.size() / kPlanarComponents, nk = s.grid.count;
  std::vector<double> w(rows * kAveraged);
  for (std::size_t r = 0; r < rows; ++r) {
    const double* in = &b.means[r * kPlanarComponents];
    double* p = &w[r * kAveraged];
    for (std::size_t c = 0; c < kPlanarComponents; ++c) p[c] = in[c];
    const double dv = in[kVx] - shift[r % nk];
    p[kPhiVx2] = in[kVxBinVariance] + dv * dv;
    for (std::size_t c = 0; c < kAveraged; ++c)
      if (is_weighted(c)) p[c] *= p[kPhi];
  }
  return w;
}

Derived derive(const std::vector<double>& mean, const std::vector<double>& shift, std::size_t nk, double h,
              int dimension) {
  const std::size_t nc = kAveraged;
  Derived d;
  d.v.assign(field_table().size(), std::vector<double>(nk, 0.0));
  auto m = [&](std::size_t k, std::size_t c) {
    if (!is_weighted(c)) return mean[k * nc + c];
    const double phi = mean[k * nc + kPhi];
    return phi > 0 ? mean[k * nc + c] / phi : 0.0;
  };
  // Empty planes (outside the material) take no part in the differences.
  auto occupied = [&](std::size_t k) { return mean[k * nc + kPhi] > 0; };
  const double m_disk = std::numbers::pi / 4.0;  // 2D characteristic mass
  for (std::size_t k = 0; k < nk; ++k) {
    const double sxz = m(k, kSxz);  // symmetrised as accumulated (contact_stress.hpp)
    const double P = -m(k, kSzz);
    double dv = 0;
    if (nk > 1 && occupied(k)) {
      std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 < nk ? k + 1 : nk - 1;
      if (!occupied(a)) a = k;
      if (!occupied(b)) b = k;
      if (b > a) dv = (m(b, kVx) - m(a, kVx)) / (h * static_cast<double>(b - a));
    }
    const double gd = std::fabs(dv);
    const double tau = std::fabs(sxz);
    const bool ok = P > 0;
    const double I = ok ? (dimension == 3 ? gd / std::sqrt(P) : gd * std::sqrt(m_disk / P)) : 0.0;
    const double vx = m(k, kVx), tc = m(k, kTxxCentre);
    // <v^2> - <v>^2 is not negative in exact arithmetic; round-off can make it so.
    const double var = std::max(0.0, m(k, kPhiVx2) - (vx - shift[k]) * (vx - shift[k]));
    const double vals[] = {m(k, kPhi), vx, m(k, kTxx), m(k, kTyy), m(k, kTzz), sxz, m(k, kSzz),
                           m(k, kSxx), P, tau, gd, ok ? tau / P : 0.0, I, ok ? m(k, kTxx) / P : 0.0,
                           tc, var, ok ? tc / P : 0.0, ok ? (tc + var) / P : 0.0};
    for (std::size_t f = 0; f < field_table().size(); ++f) d.v[f][k] = vals[f];
  }
  return d;
}

}  // namespace

const Profile& PlanarProfiles::field(const std::string& name) const {
  for (const auto& f : fields)
    if (f.name == name) return f;
  throw std::out_of_range("no profile named " + name);
}

PlanarProfiles planar_profiles(const PlanarSeries& s, const ProfileOptions& o) {
  const std::size_t ns = s.snapshots(), nk = s.grid.count;
  if (ns < 2) throw std::invalid_argument("coarse-graining needs at least two snapshots");
  PlanarProfiles out;
  out.z.resize(nk);
  for (std::size_t k = 0; k < nk; ++k) out.z[k] = s.grid.z(k);

  // Transient: the latest start any indicator asks for, on every snapshot;
  // the average then starts with the first bin that starts there or later.
  std::vector<std::vector<double>> ind(kPlanarIndicators, std::vector<double>(ns));
  for (std::size_t t = 0; t < ns; ++t)
    for (std::size_t i = 0; i < kPlanarIndicators; ++i) ind[i][t] = s.indicators[t * kPlanarIndicators + i];
  std::size_t start = 0;
  out.start_indicator = "none (given)";
  if (o.start == static_cast<std::size_t>(-1)) {
    out.start_indicator = planar_indicator_name(0);
    for (std::size_t i = 0; i < kPlanarIndicators; ++i) {
      const Equilibration e = detect_equilibration(ind[i]);
      out.steady_state_doubtful = out.steady_state_doubtful || e.at_limit;
      if (e.start > start) {
        start = e.start;
        out.start_indicator = planar_indicator_name(i);
      }
    }
  } else {
    start = std::min(o.start, ns - 2);
  }
  const SnapshotBins bins = closed_bins(s.bins, planar_bin_rule());
  const BinSpan span = bins_from(bins, start);
  out.start = span.first_snapshot;
  out.snapshots_used = ns - out.start;
  for (const auto& series : ind) {
    const std::vector<double> tail(series.begin() + static_cast<long>(out.start), series.end());
    out.inefficiency = std::max(out.inefficiency, statistical_inefficiency(tail));
  }
  out.averaging_time = s.time.back() - s.time[out.start] +
                       (ns > 1 ? (s.time.back() - s.time.front()) / static_cast<double>(ns - 1) : 0.0);

  // Block jackknife: blocks at least two correlation times long, of whole bins.
  const std::size_t used = out.snapshots_used;
  const std::size_t min_len = static_cast<std::size_t>(std::ceil(2.0 * out.inefficiency));
  out.blocks = std::clamp<std::size_t>(used / std::max<std::size_t>(1, min_len), 2, o.max_blocks);
  out.blocks = std::min(out.blocks, bins.bins() - span.first_bin);

  const std::vector<double> shift = velocity_shift(s, bins);
  const JackknifeResult jk = block_jackknife(
      weighted_values(s, bins, shift), nk * kAveraged, span.first_bin, bins.bins(), out.blocks,
      [&](const std::vector<double>& mean) { return derive(mean, shift, nk, s.grid.spacing, s.dimension).v; },
      bin_weights(bins));
  const std::vector<double>& mean = jk.mean;
  for (std::size_t f = 0; f < jk.value.size(); ++f) {
    Profile p;
    p.name = field_table()[f][0];
    p.unit = field_table()[f][1];
    p.description = field_table()[f][2];
    p.value = jk.value[f];
    p.error = jk.error[f];
    out.fields.push_back(std::move(p));
  }

  // Walls: the mean surfaces over the averaged snapshots.
  out.wall_bottom = mean[kWallBottom];
  out.wall_top = mean[kWallTop];
  out.cut.assign(nk, 0);
  const auto& gd = out.field("gamma_dot").value;
  const auto& phi = out.field("phi").value;
  const auto& P = out.field("P").value;
  for (std::size_t k = 0; k < nk; ++k) {
    std::uint8_t c = 0;
    if (gd[k] * out.averaging_time < o.min_total_shear) c |= kCutLowShear;
    if (phi[k] < o.min_phi) c |= kCutDilute;
    if (!s.periodic_z && (out.z[k] - out.wall_bottom < o.wall_distance || out.wall_top - out.z[k] < o.wall_distance))
      c |= kCutNearWall;
    if (!(P[k] > 0)) c |= kCutNoPressure;
    out.cut[k] = c;
  }
  return out;
}

}  // namespace gr::coarsegrain
