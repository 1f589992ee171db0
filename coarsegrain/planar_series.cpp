#include "coarsegrain/planar_series.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coarsegrain/weights.hpp"

namespace gr::cg {

const char* planar_component_name(std::size_t c) {
  static const char* const names[kPlanarComponents] = {
      "weight", "phi", "vx", "vy", "vz", "Txx", "Tyy", "Tzz", "Txy", "Txz", "Tyz",
      "Sxx", "Syy", "Szz", "Sxy", "Sxz", "Szx", "Syz", "wall_bottom", "wall_top"};
  return c < kPlanarComponents ? names[c] : "?";
}

PlanarGrid planar_grid_for(const ParticleFrame& f, double spacing) {
  if (!(spacing > 0) || spacing > 0.5) throw std::invalid_argument("plane spacing must be in (0, 0.5] d");
  if (f.periodic_z) {
    PlanarGrid g;
    g.spacing = f.Lz / std::ceil(f.Lz / spacing);  // whole number of planes over the period
    g.z0 = 0;
    g.count = static_cast<std::size_t>(std::llround(f.Lz / g.spacing));
    return g;
  }
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < f.n; ++i) {
    if (f.kind[i] != 0) continue;
    lo = std::min(lo, f.z[i]);
    hi = std::max(hi, f.z[i]);
  }
  if (lo > hi) throw std::invalid_argument("frame has no free particles");
  PlanarGrid g;
  g.spacing = spacing;
  g.z0 = std::floor((lo - 1.0) / spacing) * spacing;
  g.count = static_cast<std::size_t>(std::ceil((hi + 1.0 - g.z0) / spacing)) + 1;
  return g;
}

PlanarSeries make_planar_series(const ParticleFrame& f, double spacing) {
  PlanarSeries s;
  s.grid = planar_grid_for(f, spacing);
  s.dimension = f.dimension;
  s.area = f.dimension == 3 ? f.Lx * f.Ly : f.Lx;
  s.periodic_z = f.periodic_z;
  return s;
}

void add_planar_snapshot(PlanarSeries& s, const ParticleFrame& f) {
  const std::size_t nk = s.grid.count;
  const std::size_t nc = kPlanarComponents;
  std::vector<double> row(nk * nc, 0.0);
  const double h = s.grid.spacing;
  // Each particle touches the planes within its radius only.
  auto plane_range = [&](double z, double r, std::size_t* k0, std::size_t* k1) {
    const double a = std::ceil((z - r - s.grid.z0) / h), b = std::floor((z + r - s.grid.z0) / h);
    *k0 = static_cast<std::size_t>(std::max(0.0, a));
    *k1 = static_cast<std::size_t>(std::min(static_cast<double>(nk) - 1.0, b));
    return a <= b && b >= 0 && a <= static_cast<double>(nk) - 1.0;
  };
  // In a periodic box a particle near z = 0 or Lz also cuts the planes of its
  // neighbouring image (moving with the Lees-Edwards image velocity).
  const int images = s.periodic_z ? 1 : 0;
  // Visits every plane that free particle i (or its image) cuts, with the
  // weight and the particle's x velocity as seen on that side.
  auto for_planes = [&](std::size_t i, auto&& fn) {
    const double r = f.radius[i];
    for (int image = -images; image <= images; ++image) {
      const double zi = f.z[i] + image * f.Lz;
      const double vxi = f.vx[i] + image * f.le_velocity;
      std::size_t k0, k1;
      if (!plane_range(zi, r, &k0, &k1)) continue;
      for (std::size_t k = k0; k <= k1; ++k) {
        const double a = plane_weight(f.dimension, r, zi - s.grid.z(k));
        if (a != 0.0) fn(&row[k * nc], a, vxi);
      }
    }
  };
  double wall_bottom = s.grid.z(0), wall_top = s.grid.z(nk - 1);
  bool has_bottom = false, has_top = false;
  // Pass 1: weights, velocity field, contact stress.
  for (std::size_t i = 0; i < f.n; ++i) {
    const double r = f.radius[i];
    if (f.kind[i] != 0) {  // frozen wall particles: they locate the walls only
      if (f.kind[i] == 1) {
        wall_bottom = has_bottom ? std::max(wall_bottom, f.z[i] + r) : f.z[i] + r;
        has_bottom = true;
      } else if (f.kind[i] == 2) {
        wall_top = has_top ? std::min(wall_top, f.z[i] - r) : f.z[i] - r;
        has_top = true;
      }
      continue;
    }
    const double* sig = f.contact_stress ? f.contact_stress + 9 * i : nullptr;
    for_planes(i, [&](double* p, double a, double vxi) {
      p[kWeight] += a;
      p[kVx] += a * vxi;
      p[kVy] += a * f.vy[i];
      p[kVz] += a * f.vz[i];
      if (sig) {
        p[kSxx] += a * sig[0];
        p[kSxy] += a * sig[1];
        p[kSxz] += a * sig[2];
        p[kSzx] += a * sig[6];
        p[kSyy] += a * sig[4];
        p[kSyz] += a * sig[5];
        p[kSzz] += a * sig[8];
      }
    });
  }
  for (std::size_t k = 0; k < nk; ++k) {
    double* p = &row[k * nc];
    const double w = p[kWeight];
    p[kPhi] = w / s.area;
    if (w > 0) {
      p[kVx] /= w;
      p[kVy] /= w;
      p[kVz] /= w;
    }
    for (std::size_t c : {kSxx, kSyy, kSzz, kSxy, kSxz, kSzx, kSyz}) p[c] /= s.area;
  }
  // Pass 2: temperature about the instantaneous field (two passes avoid the
  // cancellation of <v v> - <v><v>).
  for (std::size_t i = 0; i < f.n; ++i) {
    if (f.kind[i] != 0) continue;
    for_planes(i, [&](double* p, double a, double vxi) {
      const double dx = vxi - p[kVx], dy = f.vy[i] - p[kVy], dz = f.vz[i] - p[kVz];
      p[kTxx] += a * dx * dx;
      p[kTyy] += a * dy * dy;
      p[kTzz] += a * dz * dz;
      p[kTxy] += a * dx * dy;
      p[kTxz] += a * dx * dz;
      p[kTyz] += a * dy * dz;
    });
  }
  for (std::size_t k = 0; k < nk; ++k) {
    double* p = &row[k * nc];
    const double w = p[kWeight];
    if (w > 0)
      for (std::size_t c : {kTxx, kTyy, kTzz, kTxy, kTxz, kTyz}) p[c] /= w;
    // Kinetic stress sigma_K = -rho_s phi T (rho_s = 1).
    const double phi = p[kPhi];
    p[kSxx] -= phi * p[kTxx];
    p[kSyy] -= phi * p[kTyy];
    p[kSzz] -= phi * p[kTzz];
    p[kSxy] -= phi * p[kTxy];
    p[kSxz] -= phi * p[kTxz];
    p[kSzx] -= phi * p[kTxz];
    p[kSyz] -= phi * p[kTyz];
    p[kWallBottom] = has_bottom ? wall_bottom : s.grid.z(0);
    p[kWallTop] = has_top ? wall_top : s.grid.z(nk - 1);
  }
  s.time.push_back(f.time);
  s.values.insert(s.values.end(), row.begin(), row.end());
}

}  // namespace gr::cg
