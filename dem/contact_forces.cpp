#include "dem/contact_forces.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

// The vectorised contact numbering needs AVX-512 F, BW and VL, and BMI2 (a build for
// another CPU uses the scalar loops, with the same numbers).
#if defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512VL__) && defined(__BMI2__)
#define GR_CONTACT_AVX512 1
#include <immintrin.h>
#else
#define GR_CONTACT_AVX512 0
#endif


namespace gr::dem {

namespace {

// The helpers below are marked always_inline: the loops that call them are
// vectorised (or their loads scheduled) only where they are inlined, and
// GCC stops inlining once this file has grown past its unit-growth limit
// (on 2026-12-24 the two forms of passes 1 and 2, ForcePasses, left the
// record transpose out of line and the force lanes scalar; contact_law.hpp).

// The pair list's arrays, as raw pointers: the vectoriser needs plain arrays.
struct Arrays {
  const std::uint32_t *i, *j;
  const std::int32_t *img_x, *img_y, *img_z;
};

struct BoxTerms {
  double Lx, Ly, Lz, shift, le_v;
};

// Separation from i at (xi, yi, zi) to the image (img_x, img_y, img_z) of j
// at (xj, yj, zj), and that image's z index. One expression for both
// passes, so the contact test and the force agree on every pair bit for bit.
struct Separation {
  double dx, dy, dz, iz_img;
};
[[gnu::always_inline]] inline Separation separation(const BoxTerms& g, double xi, double yi, double zi, double xj, double yj, double zj,
                             std::int32_t img_x, std::int32_t img_y, std::int32_t img_z) {
  const double iz_img = img_z;
  return Separation{xj + img_x * g.Lx + iz_img * g.shift - xi, yj + img_y * g.Ly - yi, zj + iz_img * g.Lz - zi,
                    iz_img};
}

// The same in the x-z plane (dy = +0 there).
struct PlanarSeparation {
  double dx, dz, iz_img;
};
[[gnu::always_inline]] inline PlanarSeparation planar_separation(const BoxTerms& g, double xi, double zi, double xj, double zj,
                                          std::int32_t img_x, std::int32_t img_z) {
  const double iz_img = img_z;
  return PlanarSeparation{xj + img_x * g.Lx + iz_img * g.shift - xi, zj + iz_img * g.Lz - zi, iz_img};
}

// Contacts (or pairs) are evaluated kBatch at a time from columns of their
// particles' values (a loop of that length is vectorised; one of 8 is
// unrolled by GCC before its vectoriser sees it, and left scalar).
constexpr int kBatch = 64;

// Columns of kBatch lanes for four consecutive fields of the records.
using Columns = double[4][kBatch];

// G groups of four consecutive fields of n <= 8 particles' records as
// columns (cols[0 .. G)): (*cols[g])[q][at + l] = rec[stride * idx[l] + 4 g + q]. With
// AVX-512, each group of eight records is loaded whole and transposed (two
// records per register, then unpack and two-source permutes; the values are
// copied, not computed); each lane's record address is computed once for
// all groups.
// (GCC 12's _mm512_insertf64x4 starts from an undefined register, which
// -Wmaybe-uninitialized reports at every use: silenced for this function.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#if GR_CONTACT_AVX512
// Fields 4 g .. 4 g + 3 of the eight records p[0..8) as four registers, one
// per field: two records per register, then unpack and two-source permutes.
[[gnu::always_inline]] inline void transpose_records8(const double* const (&p)[8], int g, __m512d (&col)[4]) {
  const __m512i low = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13), high = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  // Register q holds the group of lanes q and q + 4.
  auto two = [&](int q) {
    return _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_load_pd(p[q] + 4 * g)), _mm256_load_pd(p[q + 4] + 4 * g), 1);
  };
  const __m512d a0 = two(0), a1 = two(1), a2 = two(2), a3 = two(3);
  // Fields 0 and 2 of lanes (0 1 | 4 5) and (2 3 | 6 7); likewise 1 and 3.
  const __m512d even01 = _mm512_unpacklo_pd(a0, a1), odd01 = _mm512_unpackhi_pd(a0, a1);
  const __m512d even23 = _mm512_unpacklo_pd(a2, a3), odd23 = _mm512_unpackhi_pd(a2, a3);
  col[0] = _mm512_permutex2var_pd(even01, low, even23);
  col[1] = _mm512_permutex2var_pd(odd01, low, odd23);
  col[2] = _mm512_permutex2var_pd(even01, high, even23);
  col[3] = _mm512_permutex2var_pd(odd01, high, odd23);
}
#endif
template <int G>
[[gnu::always_inline]] inline void load_columns8(const double* __restrict rec, std::size_t stride, const std::uint32_t* __restrict idx, int n,
                          Columns* const* cols, int at) {
#if GR_CONTACT_AVX512
  if (n == 8) {
    const double* p[8];
    for (int l = 0; l < 8; ++l) p[l] = rec + stride * idx[l];
    for (int g = 0; g < G; ++g) {
      __m512d v[4];
      transpose_records8(p, g, v);
      for (int q = 0; q < 4; ++q) _mm512_store_pd((*cols[g])[q] + at, v[q]);
    }
    return;
  }
#endif
  for (int l = 0; l < n; ++l)
    for (int g = 0; g < G; ++g)
      for (int q = 0; q < 4; ++q) (*cols[g])[q][at + l] = rec[stride * idx[l] + 4 * g + q];
}
#pragma GCC diagnostic pop

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// The inverse of load_columns8 for one group: rec[stride * (k + l) + q] = col[q][k + l]
// for q < 4, l < n (n <= 8); a null column stores +0.
void store_records8(const double* const (&col)[4], double* __restrict rec, std::size_t stride, std::size_t k, int n) {
#if GR_CONTACT_AVX512
  if (n == 8) {
    auto field = [&](int q) { return col[q] ? _mm512_loadu_pd(col[q] + k) : _mm512_setzero_pd(); };
    const __m512d f0 = field(0), f1 = field(1), f2 = field(2), f3 = field(3);
    const __m512i low = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13), high = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
    const __m512d even01 = _mm512_permutex2var_pd(f0, low, f2), even23 = _mm512_permutex2var_pd(f0, high, f2);
    const __m512d odd01 = _mm512_permutex2var_pd(f1, low, f3), odd23 = _mm512_permutex2var_pd(f1, high, f3);
    // Register q holds the records of particles k + q and k + q + 4.
    const __m512d a[4] = {_mm512_unpacklo_pd(even01, odd01), _mm512_unpackhi_pd(even01, odd01),
                          _mm512_unpacklo_pd(even23, odd23), _mm512_unpackhi_pd(even23, odd23)};
    for (int q = 0; q < 4; ++q) {
      _mm256_store_pd(rec + stride * (k + q), _mm512_castpd512_pd256(a[q]));
      _mm256_store_pd(rec + stride * (k + q + 4), _mm512_extractf64x4_pd(a[q], 1));
    }
    return;
  }
#endif
  for (int l = 0; l < n; ++l)
    for (int q = 0; q < 4; ++q) rec[stride * (k + l) + q] = col[q] ? col[q][k + l] : 0.0;
}
#pragma GCC diagnostic pop

// The same for n <= kBatch particles.
template <int G>
[[gnu::always_inline]] inline void load_columns(const double* __restrict rec, std::size_t stride, const std::uint32_t* __restrict idx, int n,
                         Columns* const* cols) {
  for (int at = 0; at < n; at += 8) load_columns8<G>(rec, stride, idx + at, std::min(8, n - at), cols, at);
}

// Up to kBatch contacts' (or pairs') particle values, a column per field:
// 3D pos x y z r, vel vx vy vz 1/m, spin wx wy wz 0; planar pos x z r 1/m,
// vel vx vz wy 0 (the records' fields, kParticleRecord).
struct Lanes {
  alignas(64) double pos[4][kBatch];
  alignas(64) double vel[4][kBatch];
  alignas(64) double spin[4][kBatch];
};

// Up to kBatch contacts being evaluated: their particles (from the contact
// arrays, at the batch's first contact) and their image and tangential
// history (the per-contact copies, or the thread's pending contacts when
// the passes are interleaved: ForcePasses), indexed by the lane 0 .. kBatch.
struct ContactIndex {
  const std::uint32_t *i, *j;
  const std::int32_t *img_x, *img_y, *img_z;
  double *xi_x, *xi_y, *xi_z;
};

// A thread's contacts numbered but not yet evaluated: the force pass runs
// kBatch contacts at a time while the numbering walks the pairs, so that a
// contact's image and history go from the pair list to the force lanes
// through this buffer, in the first-level cache, instead of through
// per-contact arrays the size of the list (at N = 50000 in 3D those copies
// were a quarter of the bytes a step moved: bench/RESULTS.md, 2026-12-24).
// The numbering adds at most 16 at a time, and the force pass takes kBatch
// as soon as there are that many.
struct PendingContacts {
  static constexpr int kRoom = kBatch + 16;
  alignas(64) double xi_x[kRoom], xi_y[kRoom], xi_z[kRoom];
  alignas(64) std::int32_t img_x[kRoom], img_y[kRoom], img_z[kRoom];
  int n = 0;                  // pending contacts, numbered from c_first
  std::uint32_t c_first = 0;
};

// Pass 1 on the n pairs from k (n = kBatch, or fewer at the end of a block):
// touching[k + l] set. Planar (a 2D run, every y at +0) leaves the y terms
// out: dx^2 + (+0) is dx^2, the same bits.
template <bool Planar, bool Full>
[[gnu::always_inline]] inline void contact_test_lanes(const Arrays a, const BoxTerms g, const Lanes& P, const Lanes& Q,
                               std::uint8_t* __restrict touching, std::size_t k, int n) {
  const int m = Full ? kBatch : n;
#pragma omp simd
  for (int l = 0; l < m; ++l) {
    double r2, rsum;
    if constexpr (Planar) {
      const PlanarSeparation d =
          planar_separation(g, P.pos[0][l], P.pos[1][l], Q.pos[0][l], Q.pos[1][l], a.img_x[k + l], a.img_z[k + l]);
      r2 = d.dx * d.dx + d.dz * d.dz;
      rsum = P.pos[2][l] + Q.pos[2][l];
    } else {
      const Separation d = separation(g, P.pos[0][l], P.pos[1][l], P.pos[2][l], Q.pos[0][l], Q.pos[1][l],
                                      Q.pos[2][l], a.img_x[k + l], a.img_y[k + l], a.img_z[k + l]);
      r2 = d.dx * d.dx + d.dy * d.dy + d.dz * d.dz;
      rsum = P.pos[3][l] + Q.pos[3][l];
    }
    const bool touch = !(r2 >= rsum * rsum);   // NaN counts as touching: pass 2 flags it
    touching[k + l] = touch;  // a pair that does not touch has its history ended by the numbering (number_run)
  }
}

#if GR_CONTACT_AVX512
// The positions (record group 0) of the eight particles idx[0..8) as four
// registers, one per field (the transpose of load_columns8, kept in registers).
// (-Wmaybe-uninitialized silenced as for load_columns8, down to contact_test_pass,
// where these inline.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
[[gnu::always_inline]] inline void position_columns8(const double* __restrict rec, std::size_t stride, const std::uint32_t* __restrict idx,
                              __m512d (&col)[4]) {
  const double* p[8];
  for (int l = 0; l < 8; ++l) p[l] = rec + stride * idx[l];
  transpose_records8(p, 0, col);
}

// Pass 1 on the eight pairs from k, written out: the vectorised batch loop
// below runs 64 lanes wide (its narrowest type is the touching byte) through
// columns on the stack. The same operations in the same order as
// separation()/planar_separation() and contact_test_lanes (products, then
// sums left to right; !(r2 >= rsum^2), true for a NaN), so the same flags.
template <bool Planar>
[[gnu::always_inline]] inline void contact_test8_avx512(const Arrays a, const BoxTerms g, const double* __restrict rec,
                                 std::uint8_t* __restrict touching, std::size_t k) {
  constexpr std::size_t S = Planar ? kPlanarParticleRecord : kParticleRecord;
  __m512d P[4], Q[4];
  position_columns8(rec, S, a.i + k, P);
  position_columns8(rec, S, a.j + k, Q);
  auto as_double = [&](const std::int32_t* img) {
    return _mm512_cvtepi32_pd(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(img + k)));
  };
  const __m512d ix = as_double(a.img_x), iz = as_double(a.img_z);
  __m512d r2, rsum;
  if constexpr (Planar) {  // x z r 1/m
    const __m512d dx = _mm512_sub_pd(
        _mm512_add_pd(_mm512_add_pd(Q[0], _mm512_mul_pd(ix, _mm512_set1_pd(g.Lx))), _mm512_mul_pd(iz, _mm512_set1_pd(g.shift))),
        P[0]);
    const __m512d dz = _mm512_sub_pd(_mm512_add_pd(Q[1], _mm512_mul_pd(iz, _mm512_set1_pd(g.Lz))), P[1]);
    r2 = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dz, dz));
    rsum = _mm512_add_pd(P[2], Q[2]);
  } else {  // x y z r
    const __m512d iy = as_double(a.img_y);
    const __m512d dx = _mm512_sub_pd(
        _mm512_add_pd(_mm512_add_pd(Q[0], _mm512_mul_pd(ix, _mm512_set1_pd(g.Lx))), _mm512_mul_pd(iz, _mm512_set1_pd(g.shift))),
        P[0]);
    const __m512d dy = _mm512_sub_pd(_mm512_add_pd(Q[1], _mm512_mul_pd(iy, _mm512_set1_pd(g.Ly))), P[1]);
    const __m512d dz = _mm512_sub_pd(_mm512_add_pd(Q[2], _mm512_mul_pd(iz, _mm512_set1_pd(g.Lz))), P[2]);
    r2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
    rsum = _mm512_add_pd(P[3], Q[3]);
  }
  const __mmask8 touch = _mm512_cmp_pd_mask(r2, _mm512_mul_pd(rsum, rsum), _CMP_NGE_UQ);
  _mm_storel_epi64(reinterpret_cast<__m128i*>(touching + k), _mm_maskz_set1_epi8(touch, 1));
}
#endif

// Pass 1 over pairs [k0, k1), kBatch at a time (eight at a time with AVX-512).
template <bool Planar>
void contact_test_pass(const Arrays a, const BoxTerms g, const double* __restrict rec,
                       std::uint8_t* __restrict touching, std::size_t k0, std::size_t k1) {
  constexpr std::size_t S = Planar ? kPlanarParticleRecord : kParticleRecord;
#if GR_CONTACT_AVX512
  for (; k0 + 8 <= k1; k0 += 8) contact_test8_avx512<Planar>(a, g, rec, touching, k0);
#endif
  for (std::size_t k = k0; k < k1; k += kBatch) {
    const int n = static_cast<int>(std::min<std::size_t>(kBatch, k1 - k));
    Lanes P, Q;
    Columns* const p[1] = {&P.pos}, *const q[1] = {&Q.pos};
    load_columns<1>(rec, S, a.i + k, n, p);
    load_columns<1>(rec, S, a.j + k, n, q);
    if (n == kBatch)
      contact_test_lanes<Planar, true>(a, g, P, Q, touching, k, n);
    else
      contact_test_lanes<Planar, false>(a, g, P, Q, touching, k, n);
  }
}
#if GR_CONTACT_AVX512
#pragma GCC diagnostic pop
#endif

// Where pass 2 writes, per contact.
struct ContactOut {
  double *fx, *fy, *fz, *tx, *ty, *tz;  // force on i, lever n x F_t (planar: fx, fz, ty only)
};

// Pass 2 on the n contacts from c: force and torque lever of each, history
// advanced.
template <DampingModel M, bool Full>
[[gnu::always_inline]] inline void contact_lanes(const BoxTerms g, const ContactParams law, double dt, const ContactIndex ci,
                          const Lanes& P, const Lanes& Q, const ContactOut o, int n,
                          double& max_overlap, int& bad) {
  const int m = Full ? kBatch : n;
  double mo = max_overlap;
  int b = bad;
#pragma omp simd reduction(max : mo) reduction(| : b)
  for (int l = 0; l < m; ++l) {
    const int c = l;
    const Separation d = separation(g, P.pos[0][l], P.pos[1][l], P.pos[2][l], Q.pos[0][l], Q.pos[1][l],
                                    Q.pos[2][l], ci.img_x[c], ci.img_y[c], ci.img_z[c]);
    const double dx = d.dx, dy = d.dy, dz = d.dz, iz_img = d.iz_img;
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double ri = P.pos[3][l], rj = Q.pos[3][l];
    const double rsum = ri + rj;
    const double r = std::sqrt(r2);
    const double inv_r = 1.0 / r;
    const Vec3 n_ij{dx * inv_r, dy * inv_r, dz * inv_r};  // from i to j
    const double overlap = rsum - r;
    mo = std::max(mo, overlap);

    // Velocity of i relative to (the image of) j.
    const double vrx = P.vel[0][l] - (Q.vel[0][l] + iz_img * g.le_v);
    const double vry = P.vel[1][l] - Q.vel[1][l];
    const double vrz = P.vel[2][l] - Q.vel[2][l];
    const double vn = vrx * n_ij.x + vry * n_ij.y + vrz * n_ij.z;  // > 0 approaching
    // Slip at the contact: translational part minus normal, plus rolling part
    // (r_i w_i + r_j w_j) x n, with the full radii as lever arms (as LAMMPS).
    const double wsx = ri * P.spin[0][l] + rj * Q.spin[0][l];
    const double wsy = ri * P.spin[1][l] + rj * Q.spin[1][l];
    const double wsz = ri * P.spin[2][l] + rj * Q.spin[2][l];
    const Vec3 vt{vrx - vn * n_ij.x + (wsy * n_ij.z - wsz * n_ij.y),
                  vry - vn * n_ij.y + (wsz * n_ij.x - wsx * n_ij.z),
                  vrz - vn * n_ij.z + (wsx * n_ij.y - wsy * n_ij.x)};

    const double gamma = pair_damping_as<M>(law, P.vel[3][l], Q.vel[3][l]);
    const double fn = hooke_normal(law.k_n, gamma, overlap, vn);
    Vec3 xi{ci.xi_x[c], ci.xi_y[c], ci.xi_z[c]};
    const Vec3 ft = tangential_history_force(law.k_t, law.mu_p, fn, n_ij, vt, dt, xi);
    ci.xi_x[c] = xi.x;
    ci.xi_y[c] = xi.y;
    ci.xi_z[c] = xi.z;

    const double fx = -fn * n_ij.x + ft.x, fy = -fn * n_ij.y + ft.y, fz = -fn * n_ij.z + ft.z;
    o.fx[c] = fx;
    o.fy[c] = fy;
    o.fz[c] = fz;
    o.tx[c] = n_ij.y * ft.z - n_ij.z * ft.y;
    o.ty[c] = n_ij.z * ft.x - n_ij.x * ft.z;
    o.tz[c] = n_ij.x * ft.y - n_ij.y * ft.x;
    b |= std::isfinite(fx + fy + fz) ? 0 : 1;
  }
  max_overlap = std::max(max_overlap, mo);
  bad |= b;
}

// Pass 2 for a 2D run (disks in the x-z plane: y = v_y = w_x = w_z = +0 and
// xi_y = +-0 throughout, dem/planar_state.hpp). contact_lanes with every y
// term written out as the value it has there, so each result is the 3D
// pass's (bitwise; tangential_history_force_planar says where a zero may
// differ in sign): n_y = v_ry = w_x = w_z = +0, a term that adds such a
// product to a sum is kept as "+ 0.0" (it turns -0 into +0, as the 3D sum
// does), one subtracted from a value is dropped (a - (+0) is a). The y force
// and the x, z torque levers would be +-0 and sum to +0, which the arrays
// already hold: they are not written, nor read by the planar gather.
template <DampingModel M, bool Full>
[[gnu::always_inline]] inline void contact_lanes_planar(const BoxTerms g, const ContactParams law, double dt, const ContactIndex ci,
                                 const Lanes& P, const Lanes& Q, const ContactOut o, int n,
                                 double& max_overlap, int& bad) {
  const int m = Full ? kBatch : n;
  double mo = max_overlap;
  int b = bad;
#pragma omp simd reduction(max : mo) reduction(| : b)
  for (int l = 0; l < m; ++l) {
    const int c = l;
    const PlanarSeparation d =
        planar_separation(g, P.pos[0][l], P.pos[1][l], Q.pos[0][l], Q.pos[1][l], ci.img_x[c], ci.img_z[c]);
    const double dx = d.dx, dz = d.dz, iz_img = d.iz_img;
    const double r2 = dx * dx + dz * dz;
    const double ri = P.pos[2][l], rj = Q.pos[2][l];
    const double rsum = ri + rj;
    const double r = std::sqrt(r2);
    const double inv_r = 1.0 / r;
    const double nx = dx * inv_r, nz = dz * inv_r;  // from i to j
    const double overlap = rsum - r;
    mo = std::max(mo, overlap);

    const double vrx = P.vel[0][l] - (Q.vel[0][l] + iz_img * g.le_v);
    const double vrz = P.vel[1][l] - Q.vel[1][l];
    const double vn = (vrx * nx + 0.0) + vrz * nz;  // + v_ry n_y = +0
    const double wsy = ri * P.vel[2][l] + rj * Q.vel[2][l];
    // The 3D slip's x: (w_sy n_z - w_sz n_y), its z: (w_sx n_y - w_sy n_x)
    // with w_sx n_y = +0; its y is +0.
    const double vtx = (vrx - vn * nx) + wsy * nz, vtz = (vrz - vn * nz) + (0.0 - wsy * nx);

    const double gamma = pair_damping_as<M>(law, P.pos[3][l], Q.pos[3][l]);
    const double fn = hooke_normal(law.k_n, gamma, overlap, vn);
    double xix = ci.xi_x[c], xiz = ci.xi_z[c], ftx, ftz;
    tangential_history_force_planar(law.k_t, law.mu_p, fn, nx, nz, vtx, vtz, dt, xix, xiz, ftx, ftz);
    ci.xi_x[c] = xix;
    ci.xi_z[c] = xiz;

    const double fx = -fn * nx + ftx, fz = -fn * nz + ftz;
    o.fx[c] = fx;
    o.fz[c] = fz;
    o.ty[c] = nz * ftx - nx * ftz;
    b |= std::isfinite(fx + fz) ? 0 : 1;
  }
  max_overlap = std::max(max_overlap, mo);
  bad |= b;
}

// Pass 2 on n (<= kBatch) contacts: ci and o point at the first of them
// (ci's i and j index the records). Forces and levers into o, histories
// advanced in place.
template <DampingModel M, bool Planar, bool Full>
inline void evaluate_contacts(const BoxTerms g, const ContactParams& law, double dt, const double* __restrict rec,
                              const ContactIndex ci, const ContactOut o, int n, double& max_overlap, int& bad) {
  constexpr std::size_t S = Planar ? kPlanarParticleRecord : kParticleRecord;
  constexpr int G = Planar ? 2 : 3;  // planar records have two groups (no spin), 3D ones three
  Lanes P, Q;
  Columns* const p[3] = {&P.pos, &P.vel, &P.spin}, *const q[3] = {&Q.pos, &Q.vel, &Q.spin};
  load_columns<G>(rec, S, ci.i, n, p);
  load_columns<G>(rec, S, ci.j, n, q);
  if constexpr (Planar)
    contact_lanes_planar<M, Full>(g, law, dt, ci, P, Q, o, n, max_overlap, bad);
  else
    contact_lanes<M, Full>(g, law, dt, ci, P, Q, o, n, max_overlap, bad);
}

// The first n (<= kBatch) pending contacts, numbered from pend.c_first:
// evaluated, each advanced history written back to its pair, and the
// contacts after them moved to the front.
template <DampingModel M, bool Planar, bool Full>
void evaluate_pending(const BoxTerms g, const ContactParams& law, double dt, const double* __restrict rec,
                      PendingContacts& pend, int n, const ContactOut o, const std::uint32_t* __restrict contact_i,
                      const std::uint32_t* __restrict contact_j, const std::uint32_t* __restrict pair,
                      PairList& list, double& max_overlap, int& bad) {
  const std::uint32_t c0 = pend.c_first;
  const ContactIndex ci{contact_i + c0, contact_j + c0, pend.img_x, pend.img_y, pend.img_z,
                        pend.xi_x,      pend.xi_y,      pend.xi_z};
  const ContactOut at{o.fx + c0, o.fy + c0, o.fz + c0, o.tx + c0, o.ty + c0, o.tz + c0};
  evaluate_contacts<M, Planar, Full>(g, law, dt, rec, ci, at, n, max_overlap, bad);
  double* __restrict hx = list.xi_x.data();
  double* __restrict hy = list.xi_y.data();
  double* __restrict hz = list.xi_z.data();
  for (int l = 0; l < n; ++l) {
    const std::uint32_t k = pair[c0 + static_cast<std::uint32_t>(l)];
    hx[k] = pend.xi_x[l];
    if constexpr (!Planar) hy[k] = pend.xi_y[l];
    hz[k] = pend.xi_z[l];
  }
  const int rest = pend.n - n;
  for (int l = 0; l < rest; ++l) {
    pend.img_x[l] = pend.img_x[n + l];
    pend.img_y[l] = pend.img_y[n + l];
    pend.img_z[l] = pend.img_z[n + l];
    pend.xi_x[l] = pend.xi_x[n + l];
    if constexpr (!Planar) pend.xi_y[l] = pend.xi_y[n + l];
    pend.xi_z[l] = pend.xi_z[n + l];
  }
  pend.n = rest;
  pend.c_first = c0 + static_cast<std::uint32_t>(n);
}

// Where the numbering copies each contact's image and history: the
// pending contacts (interleaved passes) or the per-contact arrays (passes
// one after the other), at the run's first contact.
struct CopyDest {
  std::int32_t *img_x, *img_y, *img_z;
  double *xi_x, *xi_y, *xi_z;
};

// Where the numbering of one run of pairs writes: per contact its pair and
// particles (the contact arrays, at the contact's number), its image and
// history (CopyDest, given per run); per run its first number and touching
// mask; and the cross contacts' numbers (TeamSplit), in list order: a
// contact is one if some interior gather edge E (edges[0 .. nedges)) has
// i < E <= j.
struct RunSlots {
  std::uint32_t *pair, *i, *j;
  std::uint64_t* run;
  std::uint32_t* cross;
  const std::uint32_t* edges;
  std::size_t nedges;
  bool planar;  // xi_y is neither copied nor returned (+-0 throughout, not used)
};

inline bool crosses_an_edge(const RunSlots& out, std::uint32_t i, std::uint32_t j) {
  bool any = false;
  for (std::size_t e = 0; e < out.nedges; ++e) any |= i < out.edges[e] && out.edges[e] <= j;
  return any;
}

// Numbers the touching pairs among the n <= 16 pairs from k (run r of the
// block) from c, in list order; the history of each pair that does not
// touch ends (+0). Returns the contacts found; nx counts the cross contacts.
[[maybe_unused]] inline __attribute__((always_inline)) unsigned number_run_scalar(
    PairList& list, const std::uint8_t* __restrict touching, std::uint32_t k, int n, std::size_t r, std::uint32_t c,
    const RunSlots out, const CopyDest dst, std::size_t& nx) {
  unsigned found = 0, mask = 0;
  for (int l = 0; l < n; ++l) {
    const std::uint32_t kk = k + static_cast<std::uint32_t>(l);
    if (touching[kk] == 0) {
      list.xi_x[kk] = 0.0;
      if (!out.planar) list.xi_y[kk] = 0.0;
      list.xi_z[kk] = 0.0;
      continue;
    }
    const std::uint32_t cc = c + found;
    if (crosses_an_edge(out, list.i[kk], list.j[kk])) out.cross[nx++] = cc;
    out.pair[cc] = kk;
    out.i[cc] = list.i[kk];
    out.j[cc] = list.j[kk];
    dst.img_x[found] = list.img_x[kk];
    dst.img_y[found] = list.img_y[kk];
    dst.img_z[found] = list.img_z[kk];
    dst.xi_x[found] = list.xi_x[kk];
    if (!out.planar) dst.xi_y[found] = list.xi_y[kk];
    dst.xi_z[found] = list.xi_z[kk];
    mask |= 1u << l;
    ++found;
  }
  out.run[r] = (std::uint64_t{c} << 16) | mask;
  return found;
}

#if GR_CONTACT_AVX512
// The same, 16 pairs at once: each field's touching lanes compressed into
// place (the numbers are the scalar version's, bit for bit). The stores are
// masked to the contacts found, so nothing is written past them.
template <bool ZeroEnded = true>
inline __attribute__((always_inline)) unsigned number_run_avx512(
    PairList& list, const std::uint8_t* __restrict touching, std::uint32_t k, int n, std::size_t r, std::uint32_t c,
    const RunSlots out, const CopyDest dst, std::size_t& nx) {
  const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __mmask16 in_block = n >= 16 ? __mmask16(0xFFFF) : __mmask16((1u << n) - 1u);
  const __m128i t = _mm_maskz_loadu_epi8(in_block, touching + k);
  const __mmask16 m = _mm_test_epi8_mask(t, t);
  const unsigned found = static_cast<unsigned>(__builtin_popcount(m));
  const __mmask16 first = __mmask16((1u << found) - 1u);
  // Compresses 16 values of src under mask m into dst.
  auto pack = [&](const void* src, void* dst) {
    const __m512i v = _mm512_maskz_loadu_epi32(in_block, src);
    _mm512_mask_storeu_epi32(dst, first, _mm512_maskz_compress_epi32(m, v));
  };
  if (out.nedges > 0) {
    // The cross contacts among the touching ones, as contact numbers: the
    // touching lanes' crossing flags packed down (pext), then c + rank.
    const __m512i vi = _mm512_maskz_loadu_epi32(in_block, list.i.data() + k);
    const __m512i vj = _mm512_maskz_loadu_epi32(in_block, list.j.data() + k);
    __mmask16 x = 0;
    for (std::size_t e = 0; e < out.nedges; ++e) {
      const __m512i edge = _mm512_set1_epi32(static_cast<int>(out.edges[e]));
      x |= _mm512_mask_cmplt_epu32_mask(_mm512_cmpge_epu32_mask(vj, edge), vi, edge);
    }
    const auto packed = static_cast<__mmask16>(_pext_u32(static_cast<unsigned>(x & m), static_cast<unsigned>(m)));
    const __m512i numbers = _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(c)), lane);
    _mm512_mask_compressstoreu_epi32(out.cross + nx, packed, numbers);
    nx += static_cast<std::size_t>(__builtin_popcount(packed));
  }
  const __m512i idx = _mm512_maskz_compress_epi32(m, _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(k)), lane));
  _mm512_mask_storeu_epi32(out.pair + c, first, idx);
  pack(list.i.data() + k, out.i + c);
  pack(list.j.data() + k, out.j + c);
  pack(list.img_x.data() + k, dst.img_x);
  pack(list.img_y.data() + k, dst.img_y);
  pack(list.img_z.data() + k, dst.img_z);
  // The histories, eight doubles at a time: the touching ones to dst, and
  // (ZeroEnded) +0 to the others, whose contact ended.
  const __mmask8 in_lo = __mmask8(in_block & 0xFF), in_hi = __mmask8(in_block >> 8);
  const __mmask8 m_lo = __mmask8(m & 0xFF), m_hi = __mmask8(m >> 8);
  const unsigned found_lo = static_cast<unsigned>(__builtin_popcount(m_lo));
  const __mmask8 first_lo = __mmask8((1u << found_lo) - 1u), first_hi = __mmask8((1u << (found - found_lo)) - 1u);
  auto pack_pd = [&](double* src, double* dst) {
    _mm512_mask_storeu_pd(dst, first_lo, _mm512_maskz_compress_pd(m_lo, _mm512_maskz_loadu_pd(in_lo, src)));
    _mm512_mask_storeu_pd(dst + found_lo, first_hi,
                          _mm512_maskz_compress_pd(m_hi, _mm512_maskz_loadu_pd(in_hi, src + 8)));
    if constexpr (ZeroEnded) {  // (otherwise the return pass writes the +0)
      _mm512_mask_storeu_pd(src, __mmask8(in_lo & ~m_lo), _mm512_setzero_pd());
      _mm512_mask_storeu_pd(src + 8, __mmask8(in_hi & ~m_hi), _mm512_setzero_pd());
    }
  };
  pack_pd(list.xi_x.data() + k, dst.xi_x);
  if (!out.planar) pack_pd(list.xi_y.data() + k, dst.xi_y);
  pack_pd(list.xi_z.data() + k, dst.xi_z);
  out.run[r] = (std::uint64_t{c} << 16) | m;
  return found;
}
#endif

template <bool ZeroEnded = true>
inline __attribute__((always_inline)) unsigned number_run(PairList& list, const std::uint8_t* __restrict touching,
                                                          std::uint32_t k, int n, std::size_t r, std::uint32_t c,
                                                          const RunSlots out, const CopyDest dst, std::size_t& nx) {
#if GR_CONTACT_AVX512
  return number_run_avx512<ZeroEnded>(list, touching, k, n, r, c, out, dst, nx);
#else
  return number_run_scalar(list, touching, k, n, r, c, out, dst, nx);
#endif
}

// Particle p's contacts as i from the runs' first numbers and masks: the
// run's first number plus the touching pairs of the run before p's first
// pair; a particle's contacts end where the next one's begin.
void contact_ranges(const PairList& list, ParticleBlock pb, const std::uint64_t* __restrict run, std::size_t nruns,
                    std::uint32_t c_end, std::uint32_t* __restrict contact_begin,
                    std::uint32_t* __restrict contact_end) {
  const std::uint32_t* __restrict offset = list.offset.data();
  const std::uint32_t k0 = offset[pb.begin];
  for (std::size_t p = pb.begin; p < pb.end; ++p) {
    const std::uint32_t at = offset[p] - k0;
    const std::uint64_t rv = at / 16 < nruns ? run[at / 16] : (std::uint64_t{c_end} << 16);
    const unsigned before = static_cast<unsigned>(rv & 0xFFFFu) & ((1u << (at % 16)) - 1u);
    contact_begin[p] = static_cast<std::uint32_t>(rv >> 16) + static_cast<std::uint32_t>(__builtin_popcount(before));
    if (p > pb.begin) contact_end[p - 1] = contact_begin[p];
  }
  if (pb.end > pb.begin) contact_end[pb.end - 1] = c_end;
}

Arrays arrays_of(const PairList& list) {
  return Arrays{list.i.data(), list.j.data(), list.img_x.data(), list.img_y.data(), list.img_z.data()};
}

}  // namespace

void PairForces::prepare(std::size_t npairs, std::size_t nparticles, std::size_t max_threads) {
  touching.resize(npairs);
  contact_begin.resize(nparticles);
  contact_end.resize(nparticles);
  pair.resize(npairs);
  for (auto* v : {&contact_i, &contact_j}) v->resize(npairs);
  sums.resize(nparticles * kRecord);
  records.resize(nparticles * kParticleRecord);
  for (auto* v : {&contact_img_x, &contact_img_y, &contact_img_z}) v->resize(npairs);
  for (auto* v : {&fx, &fy, &fz, &nx_ftx, &nx_fty, &nx_ftz, &contact_xi_x, &contact_xi_y, &contact_xi_z})
    v->resize(npairs);
  if (max_threads > kMaxTeam) throw std::logic_error("PairForces: more threads than kMaxTeam");
  block_contacts.resize(max_threads);
  if (cross.size() < max_threads) cross.resize(max_threads);
  if (exports.size() < max_threads) exports.resize(max_threads);
  block_max_overlap.resize(max_threads);
  block_bad.resize(max_threads);
  if (number_runs.size() < max_threads) number_runs.resize(max_threads);
}

void PairForces::reset(std::size_t npairs, std::size_t nparticles) {
  prepare(npairs, nparticles, 1);
  std::fill(touching.begin(), touching.end(), std::uint8_t{0});
  std::fill(contact_begin.begin(), contact_begin.end(), 0u);
  std::fill(contact_end.begin(), contact_end.end(), 0u);
  std::fill(block_contacts.begin(), block_contacts.end(), 0u);
  ncontacts = 0;
}

ParticleBlock particle_block(const PairList& list, std::size_t nparticles, std::size_t t, std::size_t nt) {
  // Even shares of the list (t + 1 == nt gives exactly 1: the last particle).
  const auto share = [nt](std::size_t u) { return static_cast<double>(u) / static_cast<double>(nt); };
  return pair_share_block(list, nparticles, share(t), share(t + 1));
}

ParticleBlock pair_share_block(const PairList& list, std::size_t nparticles, double begin, double end) {
  auto start = [&](double fraction) -> std::size_t {
    if (fraction <= 0.0) return 0;
    if (fraction >= 1.0) return nparticles;
    const auto target = static_cast<std::size_t>(std::llround(fraction * static_cast<double>(list.size())));
    const auto it = std::lower_bound(list.offset.begin(), list.offset.begin() + nparticles, target);
    return static_cast<std::size_t>(it - list.offset.begin());
  };
  return ParticleBlock{start(begin), start(end)};
}

void copy_particle_records(const ParticleState& s, int dimension, PairForces& out, std::size_t b, std::size_t e) {
  double* rec = out.records.data();
  const double* z0 = nullptr;  // the last group's fourth field is +0
  const std::size_t planar = dimension == 2;
  const double* const groups3[3][4] = {{s.x.data(), s.y.data(), s.z.data(), s.radius.data()},
                                       {s.vx.data(), s.vy.data(), s.vz.data(), s.inv_mass.data()},
                                       {s.wx.data(), s.wy.data(), s.wz.data(), z0}};
  const double* const groups2[2][4] = {{s.x.data(), s.z.data(), s.radius.data(), s.inv_mass.data()},
                                       {s.vx.data(), s.vz.data(), s.wy.data(), z0}};
  const std::size_t stride = planar ? kPlanarParticleRecord : kParticleRecord;
  const int ngroups = planar ? 2 : 3;
  for (std::size_t k = b; k < e; k += 8) {
    const int n = static_cast<int>(std::min<std::size_t>(8, e - k));
    for (int q = 0; q < ngroups; ++q)
      store_records8(planar ? groups2[q] : groups3[q], rec + 4 * q, stride, k, n);
  }
}

namespace {

// Thread t's export (PairForces::exports): the cross contacts' components
// f[0..NC) and j, S doubles each, then the end record.
template <int S, int NC>
void write_export(const PairForces& out, const double* const (&f)[NC], const std::uint32_t* cross, std::size_t ncross,
                  std::vector<double, AlignedAllocator<double, 64>>& exp) {
  static_assert(NC < S);
  if (exp.size() < (ncross + 1) * S) exp.resize(2 * (ncross + 1) * S);
  double* __restrict e = exp.data();
  const std::uint32_t* cj = out.contact_j.data();
  for (std::size_t x = 0; x < ncross; ++x, e += S) {
    const std::uint32_t c = cross[x];
    for (int q = 0; q < NC; ++q) e[q] = f[q][c];
    for (int q = NC; q < S - 1; ++q) e[q] = 0.0;
    const std::uint64_t j = cj[c];
    std::memcpy(e + S - 1, &j, sizeof j);
  }
  const std::uint64_t end = kEndOfExport;
  std::memcpy(e + S - 1, &end, sizeof end);
}

}  // namespace

namespace {

// After pass 2 of the passes one after the other: each contact's advanced
// history back to its pair, and +0 to the pairs apart (the scalar numbering already wrote it), from
// the runs the numbering noted; expanded 16 pairs at a time with AVX-512.
void return_histories(PairList& list, const PairForces& pf, ParticleBlock pb, bool planar,
                      const std::vector<std::uint64_t>& runs) {
  const std::uint32_t k0 = list.offset[pb.begin], k1 = list.offset[pb.end];
  const std::size_t nruns = (k1 - k0 + 15) / 16;
  const double* const from[3] = {pf.contact_xi_x.data(), pf.contact_xi_y.data(), pf.contact_xi_z.data()};
  double* const to[3] = {list.xi_x.data(), list.xi_y.data(), list.xi_z.data()};
  for (std::size_t r = 0; r < nruns; ++r) {
    const auto k = static_cast<std::uint32_t>(k0 + 16 * r);
    const auto c = static_cast<std::uint32_t>(runs[r] >> 16);
    const auto m = static_cast<unsigned>(runs[r] & 0xFFFFu);
    for (int q = 0; q < 3; ++q) {
      if (q == 1 && planar) continue;
#if GR_CONTACT_AVX512
      // Every pair of the run in the block: the touching ones their
      // contact's history, the others +0 (the AVX-512 numbering left them).
      const __mmask16 in_block = k1 - k >= 16 ? __mmask16(0xFFFF) : __mmask16((1u << (k1 - k)) - 1u);
      const auto in_lo = static_cast<__mmask8>(in_block & 0xFFu), in_hi = static_cast<__mmask8>(in_block >> 8);
      const auto m_lo = static_cast<__mmask8>(m & 0xFFu), m_hi = static_cast<__mmask8>(m >> 8);
      const auto found_lo = static_cast<unsigned>(__builtin_popcount(m_lo));
      _mm512_mask_storeu_pd(to[q] + k, in_lo, _mm512_maskz_expandloadu_pd(m_lo, from[q] + c));
      _mm512_mask_storeu_pd(to[q] + k + 8, in_hi, _mm512_maskz_expandloadu_pd(m_hi, from[q] + c + found_lo));
#else
      unsigned at = 0;
      for (unsigned l = 0; l < 16; ++l)
        if (m >> l & 1u) to[q][k + l] = from[q][c + at++];
#endif
    }
  }
}

// What passes 1 and 2 share, per thread's block of particles.
struct BlockSetup {
  ParticleBlock pb;
  BoxTerms g;
  Arrays a;
  const double* rec;
  std::uint8_t* touching;
  std::uint32_t k0, k1, c_begin;
  std::size_t nruns;
  RunSlots slots;
  ContactOut o;
  std::uint32_t edges[kMaxTeam];
};

// Thread t's block (split.forces[t]): its pairs [k0, k1); contacts are
// numbered from the block's first pair (a block has no more contacts than
// pairs, so each block's contacts fit in the room of its own pairs and no
// thread needs another's count); the interior gather edges its pairs can
// cross (i < E <= j; PairForces::prepare refused a team larger than
// kMaxTeam); the scratch of its cross contacts and runs, sized.
void set_up_block(BlockSetup& b, const Box& box, const PairList& list, PairForces& out, std::size_t t,
                  const TeamSplit& split, bool planar) {
  b.pb = split.forces[t];
  b.g = BoxTerms{box.Lx, box.Ly, box.Lz, box.le_shift, box.le_velocity()};
  b.a = arrays_of(list);
  b.rec = out.records.data();
  b.touching = out.touching.data();
  b.k0 = list.offset[b.pb.begin];
  b.k1 = list.offset[b.pb.end];
  b.c_begin = b.k0;
  std::size_t nedges = 0;
  for (std::size_t u = 1; u < split.threads(); ++u)
    if (split.gather[u].begin > b.pb.begin) b.edges[nedges++] = static_cast<std::uint32_t>(split.gather[u].begin);
  std::vector<std::uint32_t>& cross = out.cross[t];
  if (cross.size() < b.k1 - b.k0 + 16) cross.resize(2 * (b.k1 - b.k0) + 16);
  std::vector<std::uint64_t>& runs = out.number_runs[t];
  b.nruns = (b.k1 - b.k0 + 15) / 16;
  if (runs.size() < b.nruns) runs.resize(b.nruns);
  b.slots = RunSlots{out.pair.data(), out.contact_i.data(), out.contact_j.data(), runs.data(),
                     cross.data(),    b.edges,              nedges,               planar};
  b.o = ContactOut{out.fx.data(), out.fy.data(), out.fz.data(), out.nx_ftx.data(), out.nx_fty.data(), out.nx_ftz.data()};
}

// The end of passes 1 and 2 on a block whose contacts are [c_begin, c_end):
// the particles' contact ranges, the thread's summary and its export.
template <bool Planar>
void finish_block(const BlockSetup& b, const PairList& list, PairForces& out, std::size_t t, std::uint32_t c_end,
                  std::size_t ncross, double max_overlap, int bad) {
  contact_ranges(list, b.pb, out.number_runs[t].data(), b.nruns, c_end, out.contact_begin.data(),
                 out.contact_end.data());
  out.block_contacts[t] = c_end - b.c_begin;
  if constexpr (Planar) {
    const double* const f[3] = {out.fx.data(), out.fz.data(), out.nx_fty.data()};
    write_export<kPlanarRecord, 3>(out, f, out.cross[t].data(), ncross, out.exports[t]);
  } else {
    const double* const f[6] = {out.fx.data(), out.fy.data(), out.fz.data(),
                                out.nx_ftx.data(), out.nx_fty.data(), out.nx_ftz.data()};
    write_export<kRecord, 6>(out, f, out.cross[t].data(), ncross, out.exports[t]);
  }
  out.block_max_overlap[t] = max_overlap;
  out.block_bad[t] = bad;
}

// (The inlined AVX-512 contact test: -Wmaybe-uninitialized and -Wuninitialized
// silenced as for load_columns8.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
// Passes 1 and 2 interleaved (large lists): kBatch pairs at a time are
// tested and their touching ones numbered, 16 pairs at a time, into the
// pending contacts, which are evaluated kBatch at a time.
template <DampingModel M, bool Planar>
void forces_interleaved(const Box& box, PairList& list, const ContactParams& law, double dt, PairForces& out,
                        std::size_t t, const TeamSplit& split) {
  BlockSetup b;
  set_up_block(b, box, list, out, t, split, Planar);
  PendingContacts pend;
  pend.c_first = b.c_begin;
  std::uint32_t c = b.c_begin;
  std::size_t ncross = 0;
  double max_overlap = 0.0;
  int bad = 0;
  for (std::uint32_t k = b.k0; k < b.k1; k += kBatch) {
    const std::uint32_t kn = std::min<std::uint32_t>(kBatch, b.k1 - k);
    std::uint32_t kt = k;
#if GR_CONTACT_AVX512
    for (; kt + 8 <= k + kn; kt += 8) contact_test8_avx512<Planar>(b.a, b.g, b.rec, b.touching, kt);
#endif
    if (kt < k + kn) contact_test_pass<Planar>(b.a, b.g, b.rec, b.touching, kt, k + kn);
    for (std::uint32_t kr = k; kr < k + kn; kr += 16) {
      const int n = static_cast<int>(std::min<std::uint32_t>(16, k + kn - kr));
      const CopyDest dst{pend.img_x + pend.n, pend.img_y + pend.n, pend.img_z + pend.n,
                         pend.xi_x + pend.n,  pend.xi_y + pend.n,  pend.xi_z + pend.n};
      const unsigned found = number_run(list, b.touching, kr, n, (kr - b.k0) / 16, c, b.slots, dst, ncross);
      c += found;
      pend.n += static_cast<int>(found);
      if (pend.n >= kBatch)
        evaluate_pending<M, Planar, true>(b.g, law, dt, b.rec, pend, kBatch, b.o, out.contact_i.data(),
                                          out.contact_j.data(), out.pair.data(), list, max_overlap, bad);
    }
  }
  if (pend.n > 0)
    evaluate_pending<M, Planar, false>(b.g, law, dt, b.rec, pend, pend.n, b.o, out.contact_i.data(),
                                       out.contact_j.data(), out.pair.data(), list, max_overlap, bad);
  finish_block<Planar>(b, list, out, t, c, ncross, max_overlap, bad);
}

#pragma GCC diagnostic pop

// Passes 1 and 2 one after the other (lists that fit in the caches): every
// pair tested, every touching one numbered with copies of its image and
// history in the per-contact arrays, every contact evaluated from those,
// and the histories returned.
template <DampingModel M, bool Planar>
void forces_in_passes(const Box& box, PairList& list, const ContactParams& law, double dt, PairForces& out,
                      std::size_t t, const TeamSplit& split) {
  BlockSetup b;
  set_up_block(b, box, list, out, t, split, Planar);
  contact_test_pass<Planar>(b.a, b.g, b.rec, b.touching, b.k0, b.k1);
  std::uint32_t c = b.c_begin;
  std::size_t ncross = 0;
  for (std::uint32_t kr = b.k0; kr < b.k1; kr += 16) {
    const int n = static_cast<int>(std::min<std::uint32_t>(16, b.k1 - kr));
    const CopyDest dst{out.contact_img_x.data() + c, out.contact_img_y.data() + c, out.contact_img_z.data() + c,
                       out.contact_xi_x.data() + c,  out.contact_xi_y.data() + c,  out.contact_xi_z.data() + c};
    c += number_run<false>(list, b.touching, kr, n, (kr - b.k0) / 16, c, b.slots, dst, ncross);
  }
  double max_overlap = 0.0;
  int bad = 0;
  for (std::uint32_t c0 = b.c_begin; c0 < c; c0 += kBatch) {
    const int n = static_cast<int>(std::min<std::uint32_t>(kBatch, c - c0));
    const ContactIndex ci{out.contact_i.data() + c0,  out.contact_j.data() + c0,  out.contact_img_x.data() + c0,
                          out.contact_img_y.data() + c0, out.contact_img_z.data() + c0, out.contact_xi_x.data() + c0,
                          out.contact_xi_y.data() + c0,  out.contact_xi_z.data() + c0};
    const ContactOut at{b.o.fx + c0, b.o.fy + c0, b.o.fz + c0, b.o.tx + c0, b.o.ty + c0, b.o.tz + c0};
    if (n == kBatch)
      evaluate_contacts<M, Planar, true>(b.g, law, dt, b.rec, ci, at, n, max_overlap, bad);
    else
      evaluate_contacts<M, Planar, false>(b.g, law, dt, b.rec, ci, at, n, max_overlap, bad);
  }
  return_histories(list, out, b.pb, Planar, out.number_runs[t]);
  finish_block<Planar>(b, list, out, t, c, ncross, max_overlap, bad);
}

}  // namespace

void contact_forces_in_team(const Box& box, PairList& list, const ContactParams& law, double dt,
                            PairForces& out, std::size_t t, const TeamSplit& split) {
  const bool planar = box.dimension == 2;
  const bool interleave = out.force_passes == ForcePasses::Interleaved ||
                          (out.force_passes == ForcePasses::BySize &&
                           list.size() * (planar ? kPlanarPairBytes : kPairBytes) > kInterleaveAboveBytes);
  auto pass = [&]<DampingModel M>() {
    if (planar && interleave)
      forces_interleaved<M, true>(box, list, law, dt, out, t, split);
    else if (planar)
      forces_in_passes<M, true>(box, list, law, dt, out, t, split);
    else if (interleave)
      forces_interleaved<M, false>(box, list, law, dt, out, t, split);
    else
      forces_in_passes<M, false>(box, list, law, dt, out, t, split);
  };
  switch (law.damping) {
    case DampingModel::Characteristic: pass.template operator()<DampingModel::Characteristic>(); break;
    case DampingModel::ConstantRestitution: pass.template operator()<DampingModel::ConstantRestitution>(); break;
    case DampingModel::Lammps: pass.template operator()<DampingModel::Lammps>(); break;
  }
}

ContactSummary team_contact_summary(const PairForces& out, std::size_t nt) {
  ContactSummary cs;
  for (std::size_t u = 0; u < nt; ++u) {
    cs.max_overlap = std::max(cs.max_overlap, out.block_max_overlap[u]);
    if (out.block_bad[u] != 0) cs.finite = false;
    cs.contacts += out.block_contacts[u];
  }
  return cs;
}

namespace {

// Pass 3 (docs/dem-model.md, "Determinism contract"). Each particle's sums run in one
// fixed order for any split of the particles: first its pairs as j in list
// order (contact j-side: -f, +lever), then its contacts as i in list order.
// That order lets a block be summed mostly by scattering: walking the block's
// particles in order, each contact adds its force to i's running sum and
// subtracts it from j's stored one, and j's stored sum is complete (every
// pair with j as j and i < j already seen) when the walk reaches j. Pairs
// whose i lies before the block are summed by another block: their part of
// j's sum comes first, from the exports of the threads whose force blocks
// start before this block (TeamSplit), read in thread order and each in
// list order, which is j's order of its pairs as j. Only touching pairs are
// summed: the sums of the original all-pairs loop, whose other pairs added
// +0, are the same bits (x - (+0) = x, and no sum here is ever -0).
// While the walk runs, s.t* hold the raw lever sums; each particle's torque
// is r times its sum, formed when the walk reaches it.

// The walk for the components f[0..NF) (forces: + on i, - on j) and
// f[NF..NC) (levers: + on both), each contact's as one vector of S doubles
// (the rest +0): sums[p * S ..] is particle p's running sum while the walk
// runs (PairForces::sums, aligned so that a sum is one cache line or half
// of one), and a contact's part of i's and j's sums is one vector addition
// each instead of NC scalar ones. The additions are the same, component by
// component, as separate scalar sums make (j's part is x + (-v), which is
// x - v bit for bit). Lever sums are multiplied by the radius at the end.
// (Storing the contacts themselves as such records, written by the force
// pass or transposed after it, was slower: bench/RESULTS.md, 2026-12-23.)
template <int S>
struct RecordVector {
  typedef double type __attribute__((vector_size(S * sizeof(double))));
};

template <int S, int NF, int NC>
void scatter_gather(const ParticleState& s, const PairForces& pf, const double* const (&f)[NC],
                    double* __restrict sums, double* const (&out)[NC], std::size_t t, const TeamSplit& split) {
  static_assert(NC < S);
  using V = typename RecordVector<S>::type;
  const std::size_t p0 = split.gather[t].begin, p1 = split.gather[t].end;
  const std::uint32_t* cj = pf.contact_j.data();
  const std::uint32_t* c_first = pf.contact_begin.data();
  const std::uint32_t* c_last = pf.contact_end.data();
  V sign;
  for (int q = 0; q < S; ++q) sign[q] = q < NF ? -1.0 : 1.0;
  std::memset(sums + p0 * S, 0, (p1 - p0) * S * sizeof(double));
  // The contacts with i before the block (0 - v is +0 + (-v), bit for bit).
  for (std::size_t u = 0; u < split.threads() && split.forces[u].begin < p0; ++u) {
    for (const double* e = pf.exports[u].data();; e += S) {
      std::uint64_t j;
      std::memcpy(&j, e + S - 1, sizeof j);
      if (j == kEndOfExport) break;
      if (j < p0 || j >= p1) continue;
      V v = {};
      for (int q = 0; q < NC; ++q) v[q] = e[q];
      double* sj = sums + j * S;
      V sum_j;
      std::memcpy(&sum_j, sj, sizeof sum_j);
      sum_j += sign * v;
      std::memcpy(sj, &sum_j, sizeof sum_j);
    }
  }
  // The walk over the block's contacts in order, as runs of consecutive
  // contact numbers (a run ends only where the numbering's blocks leave a
  // gap): one loop per run instead of one per particle, whose exit a branch
  // predictor cannot guess. Each contact adds to i's stored sum, which then
  // holds exactly what a running sum of i would (its pairs as j come from
  // earlier i's, all walked already), in the same order.
  const std::uint32_t* ci = pf.contact_i.data();
  for (std::size_t p = p0; p < p1;) {
    std::size_t last = p;
    while (last + 1 < p1 && c_first[last + 1] == c_last[last]) ++last;
    const std::uint32_t c0 = c_first[p], c1 = c_last[last];
    for (std::uint32_t c = c0; c < c1; ++c) {
      const std::uint32_t i = ci[c], j = cj[c];
      V v = {};
      for (int q = 0; q < NC; ++q) v[q] = f[q][c];
      double* si = sums + std::size_t{i} * S;
      V sum_i;
      std::memcpy(&sum_i, si, sizeof sum_i);
      sum_i += v;
      std::memcpy(si, &sum_i, sizeof sum_i);
      if (j < p1) {  // j's owner is this block; otherwise j's own block gathers it (from the export)
        double* sj = sums + std::size_t{j} * S;
        V sum_j;
        std::memcpy(&sum_j, sj, sizeof sum_j);
        sum_j += sign * v;
        std::memcpy(sj, &sum_j, sizeof sum_j);
      }
    }
    p = last + 1;
  }
  for (std::size_t p = p0; p < p1; ++p) {
    const double r = s.radius[p];
    for (int q = 0; q < NF; ++q) out[q][p] = sums[p * S + q];
    for (int q = NF; q < NC; ++q) out[q][p] = r * sums[p * S + q];
  }
}

}  // namespace

void gather_contact_forces(ParticleState& s, const Box& box, PairForces& out, std::size_t t,
                           const TeamSplit& split) {
  if (split.gather[t].begin >= split.gather[t].end) return;
  if (box.dimension == 2) {
    // Only f_x, f_z and the y torque (the planar pass writes no other
    // component; s.fy, s.tx, s.tz keep the +0 that the 3D sums of +-0 give).
    const double* const f[3] = {out.fx.data(), out.fz.data(), out.nx_fty.data()};
    double* const o[3] = {s.fx.data(), s.fz.data(), s.ty.data()};
    scatter_gather<kPlanarRecord, 2, 3>(s, out, f, out.sums.data(), o, t, split);
    return;
  }
  const double* const f[6] = {out.fx.data(), out.fy.data(), out.fz.data(),
                              out.nx_ftx.data(), out.nx_fty.data(), out.nx_ftz.data()};
  double* const o[6] = {s.fx.data(), s.fy.data(), s.fz.data(), s.tx.data(), s.ty.data(), s.tz.data()};
  scatter_gather<kRecord, 3, 6>(s, out, f, out.sums.data(), o, t, split);
}

std::array<double, 3> PairForces::force(std::size_t c, int dimension) const {
  return {fx[c], dimension == 2 ? 0.0 : fy[c], fz[c]};  // planar: fy not written
}

ContactSummary compute_contact_forces(ParticleState& s, const Box& box, PairList& list,
                                      const ContactParams& law, double dt, PairForces& out) {
  out.prepare(list.size(), s.size(), static_cast<std::size_t>(max_team_size()));
  ContactSummary cs;
  SpinBarrier barrier;
  const std::size_t nt = max_team_size();
  TeamSplit split;
  for (std::size_t t = 0; t < nt; ++t) {
    split.forces.push_back(particle_block(list, s.size(), t, nt));
    split.gather.push_back(even_block(s.size(), t, nt));
  }
  run_in_team([&](const TeamMember& me) {
    if (me.nt != split.threads()) {  // a region inside a region runs alone
      split = TeamSplit{{ParticleBlock{0, s.size()}}, {ParticleBlock{0, s.size()}}};
    }
    const ParticleBlock own = split.gather[me.t];
    copy_particle_records(s, box.dimension, out, own.begin, own.end);
    barrier.wait(me.nt);
    contact_forces_in_team(box, list, law, dt, out, me.t, split);
    barrier.wait(me.nt);
    gather_contact_forces(s, box, out, me.t, split);
    if (me.t == 0) {
      cs = team_contact_summary(out, me.nt);
      out.ncontacts = cs.contacts;
    }
  });
  return cs;
}

std::vector<std::uint32_t> contacts_per_particle(const ParticleState& s, const PairList& list,
                                                 const PairForces& pf) {
  std::vector<std::uint32_t> z(s.size(), 0);
  for_each_contact(pf, s.size(), [&](std::size_t, std::uint32_t k) {
    ++z[list.i[k]];
    ++z[list.j[k]];
  });
  return z;
}

std::vector<double> particle_contact_stress(const ParticleState& s, const Box& box, const PairList& list,
                                            const PairForces& pf) {
  const std::size_t n = s.size();
  std::vector<double> sigma(9 * n, 0.0);
  for_each_contact(pf, s.size(), [&](std::size_t c, std::uint32_t k) {
    const std::uint32_t i = list.i[k], j = list.j[k];
    const double iz = list.img_z[k];
    const double dx = s.x[j] + list.img_x[k] * box.Lx + iz * box.le_shift - s.x[i];
    const double dy = s.y[j] + list.img_y[k] * box.Ly - s.y[i];
    const double dz = s.z[j] + iz * box.Lz - s.z[i];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double overlap = s.radius[i] + s.radius[j] - r;
    const double n[3] = {dx / r, dy / r, dz / r};
    const std::array<double, 3> f = pf.force(c, box.dimension);
    const double li = s.radius[i] - 0.5 * overlap;   // i's centre to contact, along +n
    const double lj = s.radius[j] - 0.5 * overlap;   // j's centre to contact, along -n
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        sigma[9 * i + 3 * a + b] += f[a] * li * n[b];
        sigma[9 * j + 3 * a + b] += (-f[a]) * (-lj * n[b]);
      }
    }
  });
  const double pi = std::numbers::pi;
  for (std::size_t p = 0; p < n; ++p) {
    const double r = s.radius[p];
    const double volume = box.dimension == 3 ? 4.0 / 3.0 * pi * r * r * r : pi * r * r;
    for (int c = 0; c < 9; ++c) sigma[9 * p + c] /= volume;
  }
  return sigma;
}

}  // namespace gr::dem
