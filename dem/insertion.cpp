#include "dem/insertion.hpp"

#include <algorithm>
#include <cmath>

namespace gr::dem {

RsaPacker::RsaPacker(int dimension, double Lx, double Ly, double z_lo, double z_hi, bool periodic_z,
                     double max_radius)
    : dim_(dimension), Lx_(Lx), Ly_(Ly), z_lo_(z_lo), z_hi_(z_hi), periodic_z_(periodic_z) {
  cs_ = 2.0 * max_radius;
  nx_ = std::max<long>(1, static_cast<long>(std::floor(Lx / cs_)));
  ny_ = dimension == 3 ? std::max<long>(1, static_cast<long>(std::floor(Ly / cs_))) : 1;
  nz_ = std::max<long>(1, static_cast<long>(std::floor((z_hi - z_lo) / cs_)));
  cells_.resize(static_cast<std::size_t>(nx_ * ny_ * nz_));
}

long RsaPacker::cell_index(double x, double y, double z) const {
  const long cx = std::clamp<long>(static_cast<long>(std::floor(x / Lx_ * nx_)), 0, nx_ - 1);
  const long cy = dim_ == 3 ? std::clamp<long>(static_cast<long>(std::floor(y / Ly_ * ny_)), 0, ny_ - 1) : 0;
  const long cz = std::clamp<long>(static_cast<long>(std::floor((z - z_lo_) / (z_hi_ - z_lo_) * nz_)), 0, nz_ - 1);
  return (cz * ny_ + cy) * nx_ + cx;
}

void RsaPacker::add_obstacle(const Placed& p) {
  const double z = std::clamp(p.z, z_lo_, z_hi_);
  cells_[static_cast<std::size_t>(cell_index(p.x, p.y, z))].push_back(p);
}

bool RsaPacker::overlaps(const Placed& p) const {
  const double z = std::clamp(p.z, z_lo_, z_hi_);
  const long cx = std::clamp<long>(static_cast<long>(std::floor(p.x / Lx_ * nx_)), 0, nx_ - 1);
  const long cy = dim_ == 3 ? std::clamp<long>(static_cast<long>(std::floor(p.y / Ly_ * ny_)), 0, ny_ - 1) : 0;
  const long cz = std::clamp<long>(static_cast<long>(std::floor((z - z_lo_) / (z_hi_ - z_lo_) * nz_)), 0, nz_ - 1);
  const double Lz = z_hi_ - z_lo_;
  // Cells may be larger than 2 r_max; searching +-1 cell always suffices. With
  // fewer than three cells along an axis every cell is searched once.
  auto range = [](long c, long n, long* lo, long* hi) {
    if (n < 3) { *lo = 0; *hi = n - 1; } else { *lo = c - 1; *hi = c + 1; }
  };
  long xl, xh, yl, yh, zl, zh;
  range(cx, nx_, &xl, &xh);
  range(cy, ny_, &yl, &yh);
  range(cz, nz_, &zl, &zh);
  if (!periodic_z_ && nz_ >= 3) { zl = std::max<long>(zl, 0); zh = std::min<long>(zh, nz_ - 1); }
  for (long a = zl; a <= zh; ++a) {
    const long az = ((a % nz_) + nz_) % nz_;
    for (long b = yl; b <= yh; ++b) {
      const long by = ((b % ny_) + ny_) % ny_;
      for (long c = xl; c <= xh; ++c) {
        const long cxw = ((c % nx_) + nx_) % nx_;
        for (const Placed& q : cells_[static_cast<std::size_t>((az * ny_ + by) * nx_ + cxw)]) {
          double dx = q.x - p.x;
          dx -= Lx_ * std::nearbyint(dx / Lx_);
          double dy = 0;
          if (dim_ == 3) {
            dy = q.y - p.y;
            dy -= Ly_ * std::nearbyint(dy / Ly_);
          }
          double dz = q.z - p.z;
          if (periodic_z_) dz -= Lz * std::nearbyint(dz / Lz);
          const double rr = q.r + p.r;
          if (dx * dx + dy * dy + dz * dz < rr * rr) return true;
        }
      }
    }
  }
  return false;
}

bool RsaPacker::try_insert(Rng& rng, double r, double zc_lo, double zc_hi, int attempts, Placed* out) {
  for (int a = 0; a < attempts; ++a) {
    Placed p;
    p.x = rng.uniform() * Lx_;
    p.y = dim_ == 3 ? rng.uniform() * Ly_ : 0.0;
    p.z = zc_lo + (zc_hi - zc_lo) * rng.uniform();
    p.r = r;
    if (!overlaps(p)) {
      add_obstacle(p);
      *out = p;
      return true;
    }
  }
  return false;
}

}  // namespace gr::dem
