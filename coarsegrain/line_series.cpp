#include "coarsegrain/line_series.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "coarsegrain/contact_stress.hpp"
#include "coarsegrain/weights.hpp"

namespace gr::cg {

const char* line_component_name(std::size_t c) {
  static const char* const names[kLineComponents] = {"weight", "phi", "vx", "vy", "vz", "Txx", "Tyy", "Tzz", "Txy",
                                                     "Txz", "Tyz", "Sxx", "Syy", "Szz", "Sxy", "Sxz", "Syz"};
  return c < kLineComponents ? names[c] : "?";
}

LineGrid line_grid_for(const ParticleFrame& f, std::size_t ny, std::size_t nz) {
  if (f.dimension != 3) throw std::invalid_argument("line coarse-graining needs a 3D frame");
  if (ny < 2 || nz < 2) throw std::invalid_argument("line grid needs at least 2 x 2 lines");
  double floor = 1e300, top = -1e300, lowest_free = 1e300;
  bool has_floor = false;
  for (std::size_t i = 0; i < f.n; ++i) {
    if (f.kind[i] == 1) {
      floor = has_floor ? std::max(floor, f.z[i] + f.radius[i]) : f.z[i] + f.radius[i];
      has_floor = true;
    } else if (f.kind[i] == 0) {
      top = std::max(top, f.z[i] + f.radius[i]);
      lowest_free = std::min(lowest_free, f.z[i] - f.radius[i]);
    }
  }
  if (top < -1e299) throw std::invalid_argument("frame has no free particles");
  LineGrid g;
  g.ny = ny;
  g.nz = nz;
  g.Ly = f.Ly;
  g.z0 = has_floor ? floor : lowest_free;
  g.dz = (top + 1.0 - g.z0) / static_cast<double>(nz);
  return g;
}

LineSeries make_line_series(const ParticleFrame& f, std::size_t ny, std::size_t nz) {
  LineSeries s;
  s.grid = line_grid_for(f, ny, nz);
  s.Lx = f.Lx;
  s.floor = s.grid.z0;
  return s;
}

void add_line_snapshot(LineSeries& s, const ParticleFrame& f) {
  const LineGrid& g = s.grid;
  const std::size_t nc = kLineComponents, nl = g.lines();
  std::vector<double> row(nl * nc, 0.0);
  const double dy_line = g.Ly / static_cast<double>(g.ny);
  // Visits the lines that pass through particle i with their overlap lengths.
  auto for_lines = [&](std::size_t i, auto&& fn) {
    const double r = f.radius[i];
    const long k0 = std::max<long>(0, static_cast<long>(std::ceil((f.z[i] - r - g.z0) / g.dz - 0.5)));
    const long k1 = std::min<long>(static_cast<long>(g.nz) - 1,
                                   static_cast<long>(std::floor((f.z[i] + r - g.z0) / g.dz - 0.5)));
    const long j0 = static_cast<long>(std::ceil((f.y[i] - r) / dy_line - 0.5));
    const long j1 = static_cast<long>(std::floor((f.y[i] + r) / dy_line - 0.5));
    for (long jj = j0; jj <= j1; ++jj) {
      const long ny = static_cast<long>(g.ny);
      const long j = ((jj % ny) + ny) % ny;
      const double yl = (static_cast<double>(jj) + 0.5) * dy_line;  // unwrapped line position
      for (long k = k0; k <= k1; ++k) {
        const double len = line_overlap_length(r, f.y[i] - yl, f.z[i] - g.z(static_cast<std::size_t>(k)));
        if (len > 0.0) fn(static_cast<std::size_t>(j) * g.nz + static_cast<std::size_t>(k), len);
      }
    }
  };
  for (std::size_t i = 0; i < f.n; ++i) {
    if (f.kind[i] != 0) continue;
    const double* sig = f.contact_stress ? f.contact_stress + 9 * i : nullptr;
    const std::array<double, kSymComponents> sym = sig ? symmetric_part(sig) : std::array<double, kSymComponents>{};
    for_lines(i, [&](std::size_t l, double len) {
      double* p = &row[l * nc];
      p[kLWeight] += len;
      p[kLVx] += len * f.vx[i];
      p[kLVy] += len * f.vy[i];
      p[kLVz] += len * f.vz[i];
      if (sig) {
        p[kLSxx] += len * sym[kSymXX];
        p[kLSyy] += len * sym[kSymYY];
        p[kLSzz] += len * sym[kSymZZ];
        p[kLSxy] += len * sym[kSymXY];
        p[kLSxz] += len * sym[kSymXZ];
        p[kLSyz] += len * sym[kSymYZ];
      }
    });
  }
  for (std::size_t l = 0; l < nl; ++l) {
    double* p = &row[l * nc];
    const double w = p[kLWeight];
    p[kLPhi] = w / s.Lx;
    if (w > 0) {
      p[kLVx] /= w;
      p[kLVy] /= w;
      p[kLVz] /= w;
    }
    for (std::size_t c : {kLSxx, kLSyy, kLSzz, kLSxy, kLSxz, kLSyz}) p[c] /= s.Lx;
  }
  for (std::size_t i = 0; i < f.n; ++i) {
    if (f.kind[i] != 0) continue;
    for_lines(i, [&](std::size_t l, double len) {
      double* p = &row[l * nc];
      const double dx = f.vx[i] - p[kLVx], dy = f.vy[i] - p[kLVy], dz = f.vz[i] - p[kLVz];
      p[kLTxx] += len * dx * dx;
      p[kLTyy] += len * dy * dy;
      p[kLTzz] += len * dz * dz;
      p[kLTxy] += len * dx * dy;
      p[kLTxz] += len * dx * dz;
      p[kLTyz] += len * dy * dz;
    });
  }
  for (std::size_t l = 0; l < nl; ++l) {
    double* p = &row[l * nc];
    const double w = p[kLWeight];
    if (w > 0)
      for (std::size_t c : {kLTxx, kLTyy, kLTzz, kLTxy, kLTxz, kLTyz}) p[c] /= w;
    const double phi = p[kLPhi];
    p[kLSxx] -= phi * p[kLTxx];
    p[kLSyy] -= phi * p[kLTyy];
    p[kLSzz] -= phi * p[kLTzz];
    p[kLSxy] -= phi * p[kLTxy];
    p[kLSxz] -= phi * p[kLTxz];
    p[kLSyz] -= phi * p[kLTyz];
  }
  s.time.push_back(f.time);
  s.values.insert(s.values.end(), row.begin(), row.end());
}

}  // namespace gr::cg
