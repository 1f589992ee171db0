#include "coarsegrain/planar_series.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coarsegrain/snapshot_accumulator.hpp"
#include "coarsegrain/weights.hpp"

namespace gr::coarsegrain {
namespace {

// The snapshot's mean x velocity at height z, linear between the centres of
// the two planes that bracket z (row: this snapshot's [plane][component],
// plane velocities already divided by their weights). An empty plane has no
// velocity, so the other one is used alone; beyond the grid's ends the end
// plane's. In a Lees-Edwards box the plane above the last is plane 0's image,
// moving faster by the image velocity. Returns false when neither bracketing
// plane holds material (the particle then has no fluctuation to charge).
bool mean_vx_at(const PlanarSeries& s, const std::vector<double>& row, double Lz, double le_velocity, double z,
                double* v) {
  const std::size_t nk = s.grid.count, nc = kPlanarComponents;
  // In a periodic box, a position m periods above the box sees the flow of
  // the box shifted by m image velocities.
  double image_shift = 0;
  if (s.periodic_z) {
    const double m = std::floor(z / Lz);
    z -= m * Lz;
    image_shift = m * le_velocity;
  }
  const double u = (z - s.grid.z0) / s.grid.spacing;
  const double below = std::floor(u);
  double w = u - below;  // weight of the upper plane
  long k0 = static_cast<long>(below), k1 = k0 + 1;
  double upper_shift = 0;  // plane 0 seen from above the last plane is its image
  if (s.periodic_z) {
    const long n = static_cast<long>(nk);
    k0 = std::clamp(k0, 0L, n - 1);  // round-off at z = Lz
    k1 = k0 + 1;
    if (k1 == n) {
      k1 = 0;
      upper_shift = le_velocity;
    }
  } else if (k0 < 0) {
    k0 = k1 = 0;
  } else if (k1 >= static_cast<long>(nk)) {
    k0 = k1 = static_cast<long>(nk) - 1;
  }
  const double* p0 = &row[static_cast<std::size_t>(k0) * nc];
  const double* p1 = &row[static_cast<std::size_t>(k1) * nc];
  const bool has0 = p0[kWeight] > 0, has1 = p1[kWeight] > 0;
  if (!has0 && !has1) return false;
  if (!has0) w = 1;
  if (!has1) w = 0;
  *v = (1 - w) * p0[kVx] + w * (p1[kVx] + upper_shift) + image_shift;
  return true;
}

// The planes as bins of the snapshot accumulator: every plane that free
// particle i (or, in a periodic box, its image above or below) cuts, with the
// weight A_ki and the particle's x velocity as seen on that side. Each
// particle touches the planes within its radius only.
struct PlaneBins {
  const PlanarSeries& s;
  std::size_t bins() const { return s.grid.count; }
  double measure() const { return s.area; }
  template <class Fn>
  void for_bins(const ParticleFrame& f, std::size_t i, Fn&& fn) const {
    const std::size_t nk = s.grid.count;
    const double h = s.grid.spacing, r = f.radius[i];
    // A particle near z = 0 or Lz also cuts the planes of its neighbouring
    // image (moving with the Lees-Edwards image velocity).
    const int images = s.periodic_z ? 1 : 0;
    for (int image = -images; image <= images; ++image) {
      const double zi = f.z[i] + image * f.Lz;
      const double vxi = f.vx[i] + image * f.le_velocity;
      const double a = std::ceil((zi - r - s.grid.z0) / h), b = std::floor((zi + r - s.grid.z0) / h);
      if (!(a <= b && b >= 0 && a <= static_cast<double>(nk) - 1.0)) continue;
      const auto k0 = static_cast<std::size_t>(std::max(0.0, a));
      const auto k1 = static_cast<std::size_t>(std::min(static_cast<double>(nk) - 1.0, b));
      for (std::size_t k = k0; k <= k1; ++k) {
        const double w = plane_weight(f.dimension, r, zi - s.grid.z(k));
        if (w != 0.0) fn(k, w, vxi);
      }
    }
  }
};

constexpr SnapshotLayout kPlanarLayout{kPlanarComponents, kWeight, kPhi, kVx, kTxx, kSxx};
static_assert(kVz == kVx + 2 && kTyz == kTxx + 5 && kSyz == kSxx + 5, "the accumulator's contiguous blocks");

}  // namespace

const char* planar_component_name(std::size_t c) {
  static const char* const names[kPlanarComponents] = {
      "weight", "phi", "vx", "vy", "vz", "Txx", "Tyy", "Tzz", "Txy", "Txz", "Tyz", "Txx_centre",
      "Sxx", "Syy", "Szz", "Sxy", "Sxz", "Syz", "wall_bottom", "wall_top", "vx_bin_variance"};
  return c < kPlanarComponents ? names[c] : "?";
}

const BinRule& planar_bin_rule() {
  static const BinRule rule = [] {
    BinRule r;
    r.components = kPlanarComponents;
    r.phi = kPhi;
    for (std::size_t c = kVx; c <= kVz; ++c) r.weighted |= std::uint64_t{1} << c;
    for (std::size_t c = kTxx; c <= kTxxCentre; ++c) r.weighted |= std::uint64_t{1} << c;
    r.variance_of = kVx;
    r.variance_into = kVxBinVariance;
    return r;
  }();
  return rule;
}

const char* planar_indicator_name(std::size_t i) {
  static const char* const names[kPlanarIndicators] = {"velocity profile slope", "mean shear stress",
                                                       "mean temperature", "mean packing fraction"};
  return i < kPlanarIndicators ? names[i] : "?";
}

std::vector<double> planar_indicators(const PlanarGrid& g, const double* row) {
  const std::size_t nk = g.count, nc = kPlanarComponents;
  double zbar = 0;
  for (std::size_t k = 0; k < nk; ++k) zbar += g.z(k);
  zbar /= static_cast<double>(nk);
  double zz = 0;
  for (std::size_t k = 0; k < nk; ++k) zz += (g.z(k) - zbar) * (g.z(k) - zbar);
  double slope = 0, sxz = 0, txx = 0, phi = 0;
  for (std::size_t k = 0; k < nk; ++k) {
    const double* p = &row[k * nc];
    slope += p[kVx] * (g.z(k) - zbar);
    sxz += p[kSxz];
    txx += p[kTxx];
    phi += p[kPhi];
  }
  std::vector<double> out(kPlanarIndicators);
  out[kSlopeIndicator] = zz > 0 ? slope / zz : 0.0;
  out[kShearStressIndicator] = sxz / static_cast<double>(nk);
  out[kTemperatureIndicator] = txx / static_cast<double>(nk);
  out[kPackingIndicator] = phi / static_cast<double>(nk);
  return out;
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
    if (f.kind[i] != kFreeParticle) continue;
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

PlanarSeries make_planar_series(const ParticleFrame& f, double spacing, std::size_t bin_length) {
  if (bin_length == 0) throw std::invalid_argument("bin length must be at least one snapshot");
  PlanarSeries s;
  s.grid = planar_grid_for(f, spacing);
  s.bins.row_size = s.grid.count * kPlanarComponents;
  s.bins.bin_length = bin_length;
  s.dimension = f.dimension;
  s.area = f.dimension == 3 ? f.Lx * f.Ly : f.Lx;
  s.periodic_z = f.periodic_z;
  return s;
}

void add_planar_snapshot(PlanarSeries& s, const ParticleFrame& f) {
  const std::size_t nk = s.grid.count;
  const std::size_t nc = kPlanarComponents;
  std::vector<double> row = accumulate_snapshot(PlaneBins{s}, f, kPlanarLayout);
  // T_xx_centre: one fluctuation per particle, about the mean flow at its own
  // centre, charged to every plane the particle cuts (the generic kernel, the
  // one the Lees-Edwards check uses with the imposed profile).
  std::vector<double> v_centre(f.n, 0.0);
  for (std::size_t i = 0; i < f.n; ++i) {
    if (f.kind[i] != kFreeParticle) continue;
    v_centre[i] = f.vx[i];  // no material around: no fluctuation to charge
    mean_vx_at(s, row, f.Lz, f.le_velocity, f.z[i], &v_centre[i]);
  }
  const std::vector<double> t_centre = planar_txx_about(s, f, v_centre);
  // Frozen wall particles locate the walls only.
  double wall_bottom = s.grid.z(0), wall_top = s.grid.z(nk - 1);
  bool has_bottom = false, has_top = false;
  for (std::size_t i = 0; i < f.n; ++i) {
    const double r = f.radius[i];
    if (f.kind[i] == kBottomWallParticle) {
      wall_bottom = has_bottom ? std::max(wall_bottom, f.z[i] + r) : f.z[i] + r;
      has_bottom = true;
    } else if (f.kind[i] == kTopWallParticle) {
      wall_top = has_top ? std::min(wall_top, f.z[i] - r) : f.z[i] - r;
      has_top = true;
    }
  }
  for (std::size_t k = 0; k < nk; ++k) {
    double* p = &row[k * nc];
    p[kTxxCentre] = t_centre[k];
    p[kWallBottom] = wall_bottom;
    p[kWallTop] = wall_top;
    p[kVxBinVariance] = 0;
  }
  add_planar_row(s, f.time, row);
}

void add_planar_row(PlanarSeries& s, double time, const std::vector<double>& row) {
  const std::vector<double> ind = planar_indicators(s.grid, row.data());
  add_snapshot_row(s.bins, planar_bin_rule(), row);
  s.time.push_back(time);
  s.indicators.insert(s.indicators.end(), ind.begin(), ind.end());
}

std::vector<double> planar_txx_about(const PlanarSeries& s, const ParticleFrame& f,
                                     const std::vector<double>& reference_vx) {
  return txx_about(PlaneBins{s}, f, reference_vx);
}

}  // namespace gr::coarsegrain
