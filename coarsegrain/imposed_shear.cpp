#include "coarsegrain/imposed_shear.hpp"

#include <cmath>
#include <iterator>
#include <numbers>
#include <stdexcept>

#include "coarsegrain/block_jackknife.hpp"

namespace gr::coarsegrain {

std::vector<double> imposed_profile_velocity(const ParticleFrame& f, double shear_rate) {
  double mass = 0, momentum = 0;
  for (std::size_t i = 0; i < f.n; ++i) {
    if (f.kind[i] != kFreeParticle) continue;
    const double m = std::pow(f.radius[i], f.dimension);
    mass += m;
    momentum += m * (f.vx[i] - shear_rate * f.z[i]);
  }
  const double c = mass > 0 ? momentum / mass : 0.0;
  std::vector<double> v(f.n, 0.0);
  for (std::size_t i = 0; i < f.n; ++i)
    if (f.kind[i] == kFreeParticle) v[i] = shear_rate * f.z[i] + c;
  return v;
}

double mean_square_plane_offset(const ParticleFrame& f) {
  // Cross-section-weighted <dz^2> of one particle: int w(x) x^2 / int w(x)
  // over |x| < r, w the chord (2D: r^2/4) or the slice area (3D: r^2/5).
  const double factor = f.dimension == 3 ? 0.2 : 0.25;
  double volume = 0, sum = 0;
  for (std::size_t i = 0; i < f.n; ++i) {
    if (f.kind[i] != kFreeParticle) continue;
    const double v = std::pow(f.radius[i], f.dimension);
    volume += v;
    sum += v * factor * f.radius[i] * f.radius[i];
  }
  return volume > 0 ? sum / volume : 0.0;
}

namespace {

// Columns of one snapshot's bulk row; then nk plane velocities and nk squares.
enum BulkColumn : std::size_t { kBWeight = 0, kBPaper, kBCentre, kBImposed, kBPressure, kBShear, kBPhi, kBFixed };

}  // namespace

ImposedShearComparison compare_with_imposed_profile(const PlanarSeries& s,
                                                    const std::vector<std::vector<double>>& txx_imposed,
                                                    double shear_rate, double mean_square_offset, std::size_t start,
                                                    std::size_t blocks) {
  const std::size_t ns = s.snapshots(), nk = s.grid.count;
  if (s.bins.bin_length != 1 || s.bins.bins() != ns)
    throw std::invalid_argument("compare_with_imposed_profile: needs every snapshot (a series of bin length 1)");
  if (txx_imposed.size() != ns) throw std::invalid_argument("compare_with_imposed_profile: one row per snapshot");
  if (ns < 2 || start + 2 > ns) throw std::invalid_argument("compare_with_imposed_profile: too few steady snapshots");
  const std::size_t stride = kBFixed + 2 * nk;
  std::vector<double> rows(ns * stride, 0.0);
  for (std::size_t t = 0; t < ns; ++t) {
    if (txx_imposed[t].size() != nk) throw std::invalid_argument("compare_with_imposed_profile: one value per plane");
    double* r = &rows[t * stride];
    for (std::size_t k = 0; k < nk; ++k) {
      const double w = s.at(t, k, kWeight);
      r[kBWeight] += w;
      r[kBPaper] += w * s.at(t, k, kTxx);
      r[kBCentre] += w * s.at(t, k, kTxxCentre);
      r[kBImposed] += w * txx_imposed[t][k];
      r[kBPressure] -= s.at(t, k, kSzz) / static_cast<double>(nk);
      r[kBShear] += s.at(t, k, kSxz) / static_cast<double>(nk);
      r[kBPhi] += s.at(t, k, kPhi) / static_cast<double>(nk);
      r[kBFixed + k] = s.at(t, k, kVx);
      r[kBFixed + nk + k] = s.at(t, k, kVx) * s.at(t, k, kVx);
    }
  }
  const double m_inertial = s.dimension == 3 ? 1.0 : std::numbers::pi / 4.0;  // I's mass (coarse-graining.md)
  const double gd = std::fabs(shear_rate);
  auto derive = [&](const std::vector<double>& m) {
    const double W = m[kBWeight], P = m[kBPressure];
    double variance = 0;  // plane mean of the variance over snapshots of each plane's velocity
    for (std::size_t k = 0; k < nk; ++k)
      variance += std::max(0.0, m[kBFixed + nk + k] - m[kBFixed + k] * m[kBFixed + k]) / static_cast<double>(nk);
    const double tp = m[kBPaper] / W, tc = m[kBCentre] / W, ti = m[kBImposed] / W;
    return std::vector<std::vector<double>>{
        {m[kBPhi]}, {P}, {std::fabs(m[kBShear]) / P}, {gd * std::sqrt(m_inertial / P)},
        {tp / P},   {tc / P}, {(tc + variance) / P}, {ti / P},
        {tp / ti - 1}, {tc / ti - 1}, {(tc + variance) / ti - 1}};
  };
  const JackknifeResult jk = block_jackknife(rows, stride, start, ns, blocks, derive);
  ImposedShearComparison out;
  out.shear_rate = shear_rate;
  out.start = start;
  out.snapshots_used = ns - start;
  out.blocks = blocks;
  const double dt_out = (s.time.back() - s.time.front()) / static_cast<double>(ns - 1);
  out.strain = gd * (s.time.back() - s.time[start] + dt_out);
  BulkValue* fields[] = {&out.phi,          &out.P,           &out.mu,           &out.I,
                         &out.theta_paper,  &out.theta_centre, &out.theta_collective, &out.theta_imposed,
                         &out.excess_paper, &out.excess_centre, &out.excess_collective};
  for (std::size_t f = 0; f < std::size(fields); ++f) *fields[f] = BulkValue{jk.value[f][0], jk.error[f][0]};
  out.predicted_paper_excess = gd * gd * mean_square_offset / out.P.value;
  return out;
}

}  // namespace gr::coarsegrain
