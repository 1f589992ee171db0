#pragma once
// The one instantaneous-field accumulator of the coarse-graining
// (docs/coarse-graining.md, "Instantaneous fields"), shared by planes and
// lines so that both compute phi, v, T and sigma by the same definitions:
//
//   phi_b = sum_i w_bi / M,   v_b = sum_i w_bi v_i / sum_i w_bi,
//   T_b   = sum_i w_bi dv_i (x) dv_i / sum_i w_bi,  dv_i = v_i - v_b  (the paper's: about the bin's own velocity),
//   sigma_b = -rho_s phi_b T_b + sum_i w_bi sym(sigma_i) / M         (contact_stress.hpp)
//
// with w_bi the exact overlap of particle i with bin b (weights.hpp) and M the
// bin's measure (A for planes, Lx for lines). What differs between planes and
// lines is only which bins a particle overlaps, with which weight, and which x
// velocity it shows there (a Lees-Edwards image moves faster): that is the
// geometry's for_bins. Two passes, so that T is not <v v> - <v><v>.
// Pure functions, no I/O.
#include <array>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "coarsegrain/contact_stress.hpp"
#include "coarsegrain/particle_frame.hpp"

namespace gr::coarsegrain {

// Where the accumulated components sit in a bin's slice of a row: weight,
// phi, three velocity components, the six of T and the six of sigma (in the
// order of SymmetricComponent: xx yy zz xy xz yz) from `velocity`,
// `temperature` and `stress` on; `stride` components per bin.
struct SnapshotLayout {
  std::size_t stride = 0;
  std::size_t weight = 0, phi = 0, velocity = 0, temperature = 0, stress = 0;
};

// A Geometry provides
//   std::size_t bins() const;
//   double measure() const;                              // M
//   template <class Fn> void for_bins(const ParticleFrame&, std::size_t i, Fn&& fn) const;
// where for_bins calls fn(bin, w_bi > 0, x velocity of i as seen in that bin)
// for every bin free particle i overlaps, in a fixed order.

// One snapshot's row ([bin][component], layout.stride per bin; components
// the layout does not name are left 0). Only free particles contribute.
template <class Geometry>
std::vector<double> accumulate_snapshot(const Geometry& g, const ParticleFrame& f, const SnapshotLayout& L) {
  const std::size_t nb = g.bins(), nc = L.stride;
  const double measure = g.measure();
  std::vector<double> row(nb * nc, 0.0);
  // Pass 1: weights, velocity, contact stress.
  for (std::size_t i = 0; i < f.n; ++i) {
    if (f.kind[i] != kFreeParticle) continue;
    const double* sig = f.contact_stress ? f.contact_stress + 9 * i : nullptr;
    const std::array<double, kSymComponents> sym = sig ? symmetric_part(sig) : std::array<double, kSymComponents>{};
    g.for_bins(f, i, [&](std::size_t b, double w, double vxi) {
      double* p = &row[b * nc];
      p[L.weight] += w;
      p[L.velocity + 0] += w * vxi;
      p[L.velocity + 1] += w * f.vy[i];
      p[L.velocity + 2] += w * f.vz[i];
      if (sig)
        for (std::size_t c = 0; c < kSymComponents; ++c) p[L.stress + c] += w * sym[c];
    });
  }
  for (std::size_t b = 0; b < nb; ++b) {
    double* p = &row[b * nc];
    const double w = p[L.weight];
    p[L.phi] = w / measure;
    if (w > 0)
      for (std::size_t c = 0; c < 3; ++c) p[L.velocity + c] /= w;
    for (std::size_t c = 0; c < kSymComponents; ++c) p[L.stress + c] /= measure;
  }
  // Pass 2: T about each bin's own velocity, for every bin the particle overlaps.
  for (std::size_t i = 0; i < f.n; ++i) {
    if (f.kind[i] != kFreeParticle) continue;
    g.for_bins(f, i, [&](std::size_t b, double w, double vxi) {
      double* p = &row[b * nc];
      const double dv[3] = {vxi - p[L.velocity + 0], f.vy[i] - p[L.velocity + 1], f.vz[i] - p[L.velocity + 2]};
      double* t = p + L.temperature;
      t[kSymXX] += w * dv[0] * dv[0];
      t[kSymYY] += w * dv[1] * dv[1];
      t[kSymZZ] += w * dv[2] * dv[2];
      t[kSymXY] += w * dv[0] * dv[1];
      t[kSymXZ] += w * dv[0] * dv[2];
      t[kSymYZ] += w * dv[1] * dv[2];
    });
  }
  for (std::size_t b = 0; b < nb; ++b) {
    double* p = &row[b * nc];
    const double w = p[L.weight];
    if (w > 0)
      for (std::size_t c = 0; c < kSymComponents; ++c) p[L.temperature + c] /= w;
    // Kinetic stress -rho_s phi T (rho_s = 1).
    for (std::size_t c = 0; c < kSymComponents; ++c) p[L.stress + c] -= p[L.phi] * p[L.temperature + c];
  }
  return row;
}

// T_xx per bin about a reference x velocity given per particle (at its centre,
// in the frame's own image): sum_i w_bi (v_x,i - reference_i)^2 / sum_i w_bi,
// 0 on an empty bin. An image's velocity and the flow there carry the same
// shift, so the difference is the particle's own.
template <class Geometry>
std::vector<double> txx_about(const Geometry& g, const ParticleFrame& f, const std::vector<double>& reference_vx) {
  if (reference_vx.size() != f.n) throw std::invalid_argument("txx_about: one reference velocity per particle");
  const std::size_t nb = g.bins();
  std::vector<double> sum(nb, 0.0), weight(nb, 0.0);
  for (std::size_t i = 0; i < f.n; ++i) {
    if (f.kind[i] != kFreeParticle) continue;
    const double d = f.vx[i] - reference_vx[i];
    g.for_bins(f, i, [&](std::size_t b, double w, double) {
      sum[b] += w * d * d;
      weight[b] += w;
    });
  }
  for (std::size_t b = 0; b < nb; ++b) sum[b] = weight[b] > 0 ? sum[b] / weight[b] : 0.0;
  return sum;
}

}  // namespace gr::coarsegrain
