#include "coarsegrain/line_series.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coarsegrain/snapshot_accumulator.hpp"
#include "coarsegrain/weights.hpp"

namespace gr::coarsegrain {
namespace {

// The lines as bins of the snapshot accumulator: the lines that pass through
// free particle i (y periodic), with their overlap lengths; the lines have no
// Lees-Edwards images, so the particle shows its own x velocity.
struct LineBins {
  const LineGrid& g;
  double Lx;
  std::size_t bins() const { return g.lines(); }
  double measure() const { return Lx; }
  template <class Fn>
  void for_bins(const ParticleFrame& f, std::size_t i, Fn&& fn) const {
    const double r = f.radius[i];
    const double dy_line = g.Ly / static_cast<double>(g.ny);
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
        if (len > 0.0) fn(static_cast<std::size_t>(j) * g.nz + static_cast<std::size_t>(k), len, f.vx[i]);
      }
    }
  }
};

constexpr SnapshotLayout kLineLayout{kLineComponents, kLWeight, kLPhi, kLVx, kLTxx, kLSxx};
static_assert(kLVz == kLVx + 2 && kLTyz == kLTxx + 5 && kLSyz == kLSxx + 5, "the accumulator's contiguous blocks");

}  // namespace

const char* line_component_name(std::size_t c) {
  static const char* const names[kLineComponents] = {"weight", "phi", "vx", "vy", "vz", "Txx", "Tyy", "Tzz", "Txy",
                                                     "Txz", "Tyz", "Sxx", "Syy", "Szz", "Sxy", "Sxz", "Syz"};
  return c < kLineComponents ? names[c] : "?";
}

const BinRule& line_bin_rule() {
  static const BinRule rule = [] {
    BinRule r;
    r.components = kLineComponents;
    r.phi = kLPhi;
    for (std::size_t c = kLVx; c <= kLVz; ++c) r.weighted |= std::uint64_t{1} << c;
    for (std::size_t c = kLTxx; c <= kLTyz; ++c) r.weighted |= std::uint64_t{1} << c;
    return r;
  }();
  return rule;
}

const char* line_indicator_name(std::size_t i) {
  static const char* const names[kLineIndicators] = {"mean speed", "mean packing fraction"};
  return i < kLineIndicators ? names[i] : "?";
}

std::vector<double> line_indicators(const LineGrid& g, const double* row) {
  std::vector<double> out(kLineIndicators, 0.0);
  for (std::size_t l = 0; l < g.lines(); ++l) {
    out[kSpeedIndicator] += std::fabs(row[l * kLineComponents + kLVx]);
    out[kLinePackingIndicator] += row[l * kLineComponents + kLPhi];
  }
  return out;
}

LineGrid line_grid_for(const ParticleFrame& f, std::size_t ny, std::size_t nz) {
  if (f.dimension != 3) throw std::invalid_argument("line coarse-graining needs a 3D frame");
  if (ny < 2 || nz < 2) throw std::invalid_argument("line grid needs at least 2 x 2 lines");
  double floor = 1e300, top = -1e300, lowest_free = 1e300;
  bool has_floor = false;
  for (std::size_t i = 0; i < f.n; ++i) {
    if (f.kind[i] == kBottomWallParticle) {
      floor = has_floor ? std::max(floor, f.z[i] + f.radius[i]) : f.z[i] + f.radius[i];
      has_floor = true;
    } else if (f.kind[i] == kFreeParticle) {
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

LineSeries make_line_series(const ParticleFrame& f, std::size_t ny, std::size_t nz, std::size_t bin_length) {
  if (bin_length == 0) throw std::invalid_argument("bin length must be at least one snapshot");
  LineSeries s;
  s.grid = line_grid_for(f, ny, nz);
  s.bins.row_size = s.grid.lines() * kLineComponents;
  s.bins.bin_length = bin_length;
  s.Lx = f.Lx;
  s.floor = s.grid.z0;
  return s;
}

void add_line_snapshot(LineSeries& s, const ParticleFrame& f) {
  const std::vector<double> row = accumulate_snapshot(LineBins{s.grid, s.Lx}, f, kLineLayout);
  const std::vector<double> ind = line_indicators(s.grid, row.data());
  add_snapshot_row(s.bins, line_bin_rule(), row);
  s.time.push_back(f.time);
  s.indicators.insert(s.indicators.end(), ind.begin(), ind.end());
}

}  // namespace gr::coarsegrain
