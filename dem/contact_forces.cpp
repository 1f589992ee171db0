#include "dem/contact_forces.hpp"

#include <cmath>
#include <numbers>

namespace gr::dem {

void PairForces::resize(std::size_t n) {
  for (auto* v : {&fx, &fy, &fz, &nx_ftx, &nx_fty, &nx_ftz}) v->resize(n);
  touching.resize(n);
}

ContactSummary compute_contact_forces(ParticleState& s, const Box& box, PairList& list,
                                      const ContactParams& law, double dt, PairForces& out) {
  const std::size_t npairs = list.size();
  out.resize(npairs);
  const double le_v = box.le_velocity();
  const double Lx = box.Lx, Ly = box.Ly, Lz = box.Lz, shift = box.le_shift;
  double max_overlap = 0.0;
  int bad = 0;

#pragma omp parallel for schedule(static) reduction(max : max_overlap) reduction(| : bad)
  for (std::size_t k = 0; k < npairs; ++k) {
    const std::uint32_t i = list.i[k], j = list.j[k];
    const double iz_img = list.img_z[k];
    const double dx = s.x[j] + list.img_x[k] * Lx + iz_img * shift - s.x[i];
    const double dy = s.y[j] + list.img_y[k] * Ly - s.y[i];
    const double dz = s.z[j] + iz_img * Lz - s.z[i];
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double ri = s.radius[i], rj = s.radius[j];
    const double rsum = ri + rj;
    if (r2 >= rsum * rsum) {
      out.fx[k] = out.fy[k] = out.fz[k] = 0.0;
      out.nx_ftx[k] = out.nx_fty[k] = out.nx_ftz[k] = 0.0;
      out.touching[k] = 0;
      list.xi_x[k] = list.xi_y[k] = list.xi_z[k] = 0.0;  // contact lost: history ends
      continue;
    }
    const double r = std::sqrt(r2);
    const double inv_r = 1.0 / r;
    const Vec3 n{dx * inv_r, dy * inv_r, dz * inv_r};  // from i to j
    const double overlap = rsum - r;
    max_overlap = std::max(max_overlap, overlap);

    // Velocity of i relative to (the image of) j.
    const double vrx = s.vx[i] - (s.vx[j] + iz_img * le_v);
    const double vry = s.vy[i] - s.vy[j];
    const double vrz = s.vz[i] - s.vz[j];
    const double vn = vrx * n.x + vry * n.y + vrz * n.z;  // > 0 approaching
    // Slip at the contact: translational part minus normal, plus rolling part
    // (r_i w_i + r_j w_j) x n, with the full radii as lever arms (as LAMMPS).
    const double wsx = ri * s.wx[i] + rj * s.wx[j];
    const double wsy = ri * s.wy[i] + rj * s.wy[j];
    const double wsz = ri * s.wz[i] + rj * s.wz[j];
    const Vec3 vt{vrx - vn * n.x + (wsy * n.z - wsz * n.y),
                  vry - vn * n.y + (wsz * n.x - wsx * n.z),
                  vrz - vn * n.z + (wsx * n.y - wsy * n.x)};

    const double gamma = pair_damping(law, s.inv_mass[i], s.inv_mass[j]);
    const double fn = hooke_normal(law.k_n, gamma, overlap, vn);
    Vec3 xi{list.xi_x[k], list.xi_y[k], list.xi_z[k]};
    const Vec3 ft = tangential_history_force(law.k_t, law.mu_p, fn, n, vt, dt, xi);
    list.xi_x[k] = xi.x;
    list.xi_y[k] = xi.y;
    list.xi_z[k] = xi.z;

    const double fx = -fn * n.x + ft.x, fy = -fn * n.y + ft.y, fz = -fn * n.z + ft.z;
    out.fx[k] = fx;
    out.fy[k] = fy;
    out.fz[k] = fz;
    out.nx_ftx[k] = n.y * ft.z - n.z * ft.y;
    out.nx_fty[k] = n.z * ft.x - n.x * ft.z;
    out.nx_ftz[k] = n.x * ft.y - n.y * ft.x;
    out.touching[k] = 1;
    if (!std::isfinite(fx + fy + fz)) bad = 1;
  }

  // Gather: each particle sums its pairs as i, then its pairs as j, in list order.
  const std::size_t n = s.size();
#pragma omp parallel for schedule(static)
  for (std::size_t p = 0; p < n; ++p) {
    double fx = 0, fy = 0, fz = 0, cx = 0, cy = 0, cz = 0;
    for (std::uint32_t k = list.offset[p]; k < list.offset[p + 1]; ++k) {
      fx += out.fx[k];
      fy += out.fy[k];
      fz += out.fz[k];
      cx += out.nx_ftx[k];
      cy += out.nx_fty[k];
      cz += out.nx_ftz[k];
    }
    for (std::uint32_t m = list.as_j_offset[p]; m < list.as_j_offset[p + 1]; ++m) {
      const std::uint32_t k = list.as_j_pair[m];
      fx -= out.fx[k];
      fy -= out.fy[k];
      fz -= out.fz[k];
      cx += out.nx_ftx[k];
      cy += out.nx_fty[k];
      cz += out.nx_ftz[k];
    }
    const double r = s.radius[p];
    s.fx[p] = fx;
    s.fy[p] = fy;
    s.fz[p] = fz;
    s.tx[p] = r * cx;
    s.ty[p] = r * cy;
    s.tz[p] = r * cz;
  }
  return ContactSummary{max_overlap, bad == 0};
}

std::vector<std::uint32_t> contacts_per_particle(const ParticleState& s, const PairList& list,
                                                 const PairForces& pf) {
  std::vector<std::uint32_t> z(s.size(), 0);
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (!pf.touching[k]) continue;
    ++z[list.i[k]];
    ++z[list.j[k]];
  }
  return z;
}

std::vector<double> particle_contact_stress(const ParticleState& s, const Box& box, const PairList& list,
                                            const PairForces& pf) {
  const std::size_t n = s.size();
  std::vector<double> sigma(9 * n, 0.0);
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (!pf.touching[k]) continue;
    const std::uint32_t i = list.i[k], j = list.j[k];
    const double iz = list.img_z[k];
    const double dx = s.x[j] + list.img_x[k] * box.Lx + iz * box.le_shift - s.x[i];
    const double dy = s.y[j] + list.img_y[k] * box.Ly - s.y[i];
    const double dz = s.z[j] + iz * box.Lz - s.z[i];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double overlap = s.radius[i] + s.radius[j] - r;
    const double n[3] = {dx / r, dy / r, dz / r};
    const double f[3] = {pf.fx[k], pf.fy[k], pf.fz[k]};
    const double li = s.radius[i] - 0.5 * overlap;   // i's centre to contact, along +n
    const double lj = s.radius[j] - 0.5 * overlap;   // j's centre to contact, along -n
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        sigma[9 * i + 3 * a + b] += f[a] * li * n[b];
        sigma[9 * j + 3 * a + b] += (-f[a]) * (-lj * n[b]);
      }
    }
  }
  const double pi = std::numbers::pi;
  for (std::size_t p = 0; p < n; ++p) {
    const double r = s.radius[p];
    const double volume = box.dimension == 3 ? 4.0 / 3.0 * pi * r * r * r : pi * r * r;
    for (int c = 0; c < 9; ++c) sigma[9 * p + c] /= volume;
  }
  return sigma;
}

}  // namespace gr::dem
