#include "dem/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "common/errors.hpp"
#include "common/rng.hpp"
#include "dem/insertion.hpp"
#include "dem/planar_state.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
#define GR_KICK_AVX512 1
#else
#define GR_KICK_AVX512 0
#endif

namespace gr::dem {
namespace {

// Thickness of the slab in which a rough wall's particle centres are placed (d).
constexpr double kRoughWallSlab = 1.0;

constexpr double kPi = std::numbers::pi;

double particle_mass(int dimension, double r) {
  return dimension == 3 ? 4.0 / 3.0 * kPi * r * r * r : kPi * r * r;  // rho_s = 1
}

double particle_inertia(int dimension, double m, double r) {
  return dimension == 3 ? 0.4 * m * r * r : 0.5 * m * r * r;
}

// Diameters uniform in [(1-w)d, (1+w)d] (paper: w = 0.2), returned as radii.
double draw_radius(Rng& rng, double w) { return 0.5 * (1.0 - w + 2.0 * w * rng.uniform()); }

// A rough wall: RSA of particles of the same size distribution, centres in a
// slab kRoughWallSlab (one diameter) thick. Candidates are tried a fixed number of times, so the
// layer is near the RSA jamming density, densely covering the plane.
std::vector<Placed> rough_wall_layer(const DemConfig& c, Rng& rng, double z_centre_lo) {
  const double max_r = 0.5 * (1.0 + c.polydispersity);
  RsaPacker packer(c.dimension, c.Lx, c.Ly, z_centre_lo - max_r, z_centre_lo + kRoughWallSlab + max_r, false, max_r);
  const double area = c.dimension == 3 ? c.Lx * c.Ly : c.Lx;
  const long candidates = static_cast<long>(std::ceil(3.0 * area));
  std::vector<Placed> out;
  for (long k = 0; k < candidates; ++k) {
    const double r = draw_radius(rng, c.polydispersity);
    Placed p;
    if (packer.try_insert(rng, r, z_centre_lo, z_centre_lo + kRoughWallSlab, 20, &p)) out.push_back(p);
  }
  return out;
}

}  // namespace

Simulation::Simulation(const DemConfig& config, std::uint64_t seed) : config_(config) {
  const DemConfig& c = config_;
  law_ = contact_params(c);
  neighbour_ = NeighbourSettings{c.skin, max_radius()};
  s_.box.dimension = c.dimension;
  s_.box.Lx = c.Lx;
  s_.box.Ly = c.dimension == 3 ? c.Ly : 0.0;
  // Free-particle sizes first, so they do not depend on the wall construction.
  const FreeSizes sizes = draw_free_sizes(seed);
  InsertedLayers layers;
  if (c.has_bottom_wall()) {
    Rng wall_rng(seed, RngStream::BottomWall);
    layers.bottom = rough_wall_layer(c, wall_rng, 0.0);
    for (const auto& p : layers.bottom) s_.bottom_surface = std::max(s_.bottom_surface, p.z + p.r);
  }
  Rng insertion_rng(seed, RngStream::Insertion);
  if (c.geometry == Geometry::LeesEdwards) {
    insert_periodic(sizes, insertion_rng, layers);
  } else {
    insert_between_walls(sizes, seed, insertion_rng, layers);
  }
  store_particles(layers);
  s_.compaction_steps = std::llround(compaction_time(sizes.volume) / c.dt);
  s_.phase = Phase::Compaction;
  if (s_.compaction_steps == 0) advance_phase();
  initialise_forces();
  require_planar_invariant();
}

double Simulation::max_radius() const { return 0.5 * (1.0 + config_.polydispersity); }

// The top wall's centres were placed in [z + max_r, z + max_r + kRoughWallSlab]
// (insert_between_walls); the plate lies at the top of that slab.
double Simulation::top_plate_z() const { return s_.top_wall.z + max_radius() + kRoughWallSlab; }

Simulation::FreeSizes Simulation::draw_free_sizes(std::uint64_t seed) const {
  const DemConfig& c = config_;
  Rng size_rng(seed, RngStream::ParticleDiameters);
  FreeSizes sizes;
  sizes.radius.resize(static_cast<std::size_t>(c.n_particles));
  for (auto& r : sizes.radius) {
    r = draw_radius(size_rng, c.polydispersity);
    sizes.volume += particle_mass(c.dimension, r);
  }
  return sizes;
}

InputError Simulation::insertion_failure(std::size_t placed) const {
  std::ostringstream m;
  m << "random insertion placed only " << placed << " of " << config_.n_particles
    << " particles: more particles than the box can hold at this insertion packing; lower it";
  return config_.input_error("prepare.insertion_packing", m.str());
}

void Simulation::insert_periodic(const FreeSizes& sizes, Rng& rng, InsertedLayers& layers) {
  const DemConfig& c = config_;
  Box& box = s_.box;
  const double max_r = max_radius();
  box.periodic_z = true;
  box.Lz = sizes.volume / (box.area() * c.packing_fraction);
  if (box.Lz < 3.0 * (2.0 * max_r + c.skin)) {
    throw c.input_error("system.n_particles", "box too small: Lz shorter than three neighbour cells");
  }
  // Insert shrunken particles, grown to full size during compaction.
  s_.growth_start_scale = std::min(1.0, std::pow(c.insertion_packing / c.packing_fraction, 1.0 / c.dimension));
  RsaPacker packer(c.dimension, box.Lx, box.Ly, 0.0, box.Lz, true, max_r);
  for (std::size_t k = 0; k < sizes.radius.size(); ++k) {
    Placed p;
    if (!packer.try_insert(rng, sizes.radius[k] * s_.growth_start_scale, 0.0, box.Lz, 20000, &p))
      throw insertion_failure(k);
    p.r = sizes.radius[k];
    layers.free.push_back(p);
  }
}

void Simulation::insert_between_walls(const FreeSizes& sizes, std::uint64_t seed, Rng& rng,
                                      InsertedLayers& layers) {
  const DemConfig& c = config_;
  const Box& box = s_.box;
  const double max_r = max_radius();
  const double height = sizes.volume / (box.area() * c.insertion_packing);
  const double z_lo = s_.bottom_surface, z_hi = s_.bottom_surface + height;
  RsaPacker packer(c.dimension, box.Lx, box.Ly, z_lo, z_hi, false, max_r);
  for (std::size_t k = 0; k < sizes.radius.size(); ++k) {
    Placed p;
    const double r = sizes.radius[k];
    if (!packer.try_insert(rng, r, z_lo + r, z_hi - r, 20000, &p)) throw insertion_failure(k);
    layers.free.push_back(p);
  }
  if (!c.has_top_wall()) return;
  Rng wall_rng(seed, RngStream::TopWall);
  layers.top = rough_wall_layer(c, wall_rng, z_hi + max_r);
  s_.top_wall.z = z_hi;
  double lowest = 1e300, wall_mass = 0;
  for (const auto& p : layers.top) {
    lowest = std::min(lowest, p.z - p.r);
    wall_mass += particle_mass(c.dimension, p.r);
  }
  s_.top_wall.surface_offset = lowest - z_hi;
  s_.top_wall.mass = c.top_wall_mass_factor * wall_mass;
}

void Simulation::store_particles(const InsertedLayers& layers) {
  // Arrays: bottom wall, free particles, top wall; ids in that order.
  const int dim = config_.dimension;
  ParticleState& ps = s_.particles;
  ps.resize(layers.bottom.size() + layers.free.size() + layers.top.size());
  std::size_t k = 0;
  auto put = [&](const Placed& p, ParticleKind kind, double contact_radius) {
    ps.x[k] = p.x;
    ps.y[k] = p.y;
    ps.z[k] = p.z;
    ps.final_radius[k] = p.r;
    ps.radius[k] = contact_radius;
    const double m = particle_mass(dim, p.r);
    ps.mass[k] = m;
    ps.inv_mass[k] = kind == Free ? 1.0 / m : 0.0;
    ps.inv_inertia[k] = kind == Free ? 1.0 / particle_inertia(dim, m, p.r) : 0.0;
    ps.kind[k] = kind;
    ps.id[k] = static_cast<std::int64_t>(k);
    ++k;
  };
  for (const auto& p : layers.bottom) put(p, BottomWall, p.r);
  for (const auto& p : layers.free) put(p, Free, p.r * s_.growth_start_scale);
  for (const auto& p : layers.top) put(p, TopWall, p.r);
}

double Simulation::compaction_time(double free_volume) const {
  // Given, or estimated from the gap the packing has to close (insertion
  // height minus the height at a dense packing).
  const DemConfig& c = config_;
  if (c.compaction_time != 0) return c.compaction_time;
  if (c.geometry == Geometry::LeesEdwards) return 40.0;
  const double dense = c.dimension == 3 ? 0.6 : 0.8;
  const double height = free_volume / (s_.box.area() * c.insertion_packing);
  const double gap = height * (1.0 - c.insertion_packing / dense);
  return gap / c.compaction_speed + c.compaction_settle_time;
}

Simulation::Simulation(const DemConfig& config, SimulationState state)
    : config_(config), s_(std::move(state)) {
  const DemConfig& c = config_;
  law_ = contact_params(c);
  neighbour_ = NeighbourSettings{c.skin, 0.5 * (1.0 + c.polydispersity)};
  // Forces and torques of the last step are part of the stored state, so the
  // next half kick is exactly the one the uninterrupted run would make. The
  // per-pair results are not stored (they are rebuilt by the next step);
  // until then they read as "no pair touching".
  pair_forces_.reset(s_.pairs.size(), s_.particles.size());
  find_sliding_wall(s_.particles, s_.pairs);  // derived at the build, not stored
  require_planar_invariant();
}

void Simulation::require_planar_invariant() const {
  // The 2D force loop and integrator leave the y components out, which is
  // exact only while they are +0 (dem/planar_state.hpp). A checkpoint is
  // checked when read; this catches a state built any other way.
  if (s_.box.dimension != 2) return;
  const std::string bad = planar_state_violation(s_.particles, s_.pairs);
  if (!bad.empty()) throw std::invalid_argument("2D state with a nonzero y component: " + bad);
}

void Simulation::initialise_forces() {
  rebuild_pair_list(s_.particles, s_.box, s_.pairs, neighbour_, config_.sort_every > 0);
  // The first evaluation must not advance the tangential histories (there are
  // none yet, and the insertion leaves no overlaps), so dt does not matter.
  evaluate_forces();
}

double Simulation::radius_scale() const {
  if (config_.geometry != Geometry::LeesEdwards || s_.phase != Phase::Compaction) return 1.0;
  const double grow_steps = 0.5 * static_cast<double>(s_.compaction_steps);
  const double f = grow_steps > 0 ? std::min(1.0, static_cast<double>(s_.phase_step) / grow_steps) : 1.0;
  return s_.growth_start_scale + (1.0 - s_.growth_start_scale) * f;
}

namespace {

#if GR_KICK_AVX512
// (GCC 12's _mm512_cvtepu8_epi64 starts from an undefined register, which
// -Wmaybe-uninitialized reports at every use: silenced for the two kick loops.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// The half kick, eight particles per instruction, written out: GCC
// vectorises the plain loop below 64 lanes wide (its narrowest type is the
// one-byte kind), which spills most of it to the stack. The same operations
// per lane (a product, then a sum, no fused multiply-add; the kind selects
// the old or the new value), so the same values. Returns the first particle
// it left to the plain loop.
std::size_t half_kick_avx512(const std::uint8_t* __restrict kind, const double* __restrict inv_m,
                             const double* __restrict inv_i, const double* const (&f)[6], double* const (&v)[6],
                             double h, bool planar, std::size_t b, std::size_t e) {
  const __m512d hv = _mm512_set1_pd(h);
  const __m512i free_kind = _mm512_set1_epi64(Free);
  std::size_t k = b;
  for (; k + 8 <= e; k += 8) {
    const __m512i kinds = _mm512_cvtepu8_epi64(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(kind + k)));
    const __mmask8 free = _mm512_cmpeq_epi64_mask(kinds, free_kind);
    const __m512d a = _mm512_mul_pd(hv, _mm512_loadu_pd(inv_m + k));
    const __m512d bb = _mm512_mul_pd(hv, _mm512_loadu_pd(inv_i + k));
    for (int q = 0; q < 6; ++q) {
      if (planar && q != 0 && q != 2 && q != 4) continue;  // disks: v_x, v_z, w_y only
      const __m512d scale = q < 3 ? a : bb;
      const __m512d old = _mm512_loadu_pd(v[q] + k);
      const __m512d kicked = _mm512_add_pd(old, _mm512_mul_pd(scale, _mm512_loadu_pd(f[q] + k)));
      _mm512_storeu_pd(v[q] + k, _mm512_mask_mov_pd(old, free, kicked));
    }
  }
  return k;
}
#pragma GCC diagnostic pop
#endif

}  // namespace

void Simulation::half_kick_block(std::size_t b, std::size_t e) {
  ParticleState& p = s_.particles;
  const double h = 0.5 * config_.dt;
  // Written with selects on the kind (walls keep their velocities), not
  // branches, so that the loop is vectorised; the values are the same.
  const std::uint8_t* __restrict kind = p.kind.data();
  const double *__restrict inv_m = p.inv_mass.data(), *__restrict inv_i = p.inv_inertia.data();
  const double *__restrict fx = p.fx.data(), *__restrict fy = p.fy.data(), *__restrict fz = p.fz.data();
  const double *__restrict tx = p.tx.data(), *__restrict ty = p.ty.data(), *__restrict tz = p.tz.data();
  double *__restrict vx = p.vx.data(), *__restrict vy = p.vy.data(), *__restrict vz = p.vz.data();
  double *__restrict wx = p.wx.data(), *__restrict wy = p.wy.data(), *__restrict wz = p.wz.data();
  std::size_t kb = b;  // the plain loops' first particle
#if GR_KICK_AVX512
  {
    // The order of the arrays: (v_x, v_y, v_z, w_x, w_y, w_z) and their forces and torques.
    const double* const f6[6] = {fx, fy, fz, tx, ty, tz};
    double* const v6[6] = {vx, vy, vz, wx, wy, wz};
    const bool planar = s_.box.dimension == 2;
    // v_x, v_z, w_y for disks: indices 0, 2, 4.
    kb = half_kick_avx512(kind, inv_m, inv_i, f6, v6, h, planar, b, e);
  }
#endif
  if (s_.box.dimension == 2) {
    // Disks: v_y, w_x, w_z are +0 and their kicks add +0 * (+0 force): left out.
#pragma omp simd
    for (std::size_t k = kb; k < e; ++k) {
      const bool free = kind[k] == Free;
      const double a = h * inv_m[k], bb = h * inv_i[k];
      vx[k] = free ? vx[k] + a * fx[k] : vx[k];
      vz[k] = free ? vz[k] + a * fz[k] : vz[k];
      wy[k] = free ? wy[k] + bb * ty[k] : wy[k];
    }
  } else {
#pragma omp simd
    for (std::size_t k = kb; k < e; ++k) {
      const bool free = kind[k] == Free;
      const double a = h * inv_m[k], bb = h * inv_i[k];
      vx[k] = free ? vx[k] + a * fx[k] : vx[k];
      vy[k] = free ? vy[k] + a * fy[k] : vy[k];
      vz[k] = free ? vz[k] + a * fz[k] : vz[k];
      wx[k] = free ? wx[k] + bb * tx[k] : wx[k];
      wy[k] = free ? wy[k] + bb * ty[k] : wy[k];
      wz[k] = free ? wz[k] + bb * tz[k] : wz[k];
    }
  }
  // While compacting, speeds are capped: particles settle and get pushed
  // without ever striking hard enough to overlap much (a deterministic
  // rescaling, unlike a thermostat it only acts on the fastest particles).
  if (s_.phase != Phase::Compaction) return;
  const double vmax2 = config_.compaction_speed * config_.compaction_speed;
  for (std::size_t k = b; k < e; ++k) {
    if (kind[k] != Free) continue;
    const double v2 = vx[k] * vx[k] + vy[k] * vy[k] + vz[k] * vz[k];
    if (v2 > vmax2) {
      const double sc = std::sqrt(vmax2 / v2);
      vx[k] *= sc;
      vy[k] *= sc;
      vz[k] *= sc;
    }
  }
}

void Simulation::top_wall_feedback_kick() {
  if (!config_.has_top_wall()) return;
  TopWallBody& w = s_.top_wall;
  const double target = config_.P_wall * s_.box.area();
  const double accel = (w.force_z - target) / w.mass - config_.top_wall_damping * w.vz;
  w.vz += 0.5 * config_.dt * accel;
  if (s_.phase == Phase::Compaction) {
    w.vz = std::clamp(w.vz, -config_.compaction_speed, config_.compaction_speed);
  }
}

Simulation::DriftTerms Simulation::advance_walls_and_box() {
  if (config_.has_top_wall() && s_.phase == Phase::Production) {
    // V_wall ramps up over V_wall_ramp_time; the ramp uses the step count, so
    // it is the same after a restart.
    const double t = static_cast<double>(s_.phase_step + 1) * config_.dt;
    const double ramp = config_.V_wall_ramp_time > 0 ? std::min(1.0, t / config_.V_wall_ramp_time) : 1.0;
    s_.top_wall.vx = ramp * config_.V_wall;
  }
  const double dt = config_.dt;
  const TopWallBody& w = s_.top_wall;
  const DriftTerms d{dt * w.vx, dt * w.vz, w.vx, w.vz, radius_scale()};
  if (config_.has_top_wall()) s_.top_wall.z += d.wall_dz;
  if (s_.box.periodic_z) s_.box.le_shift += dt * s_.box.le_velocity();
  return d;
}

namespace {

struct DriftArrays {
  const std::uint8_t* kind;
  double *x, *y, *z, *vx, *vy, *vz;
  const double *x0, *y0, *z0;
};

// What the first half kick needs when it is done in the drift's loop.
struct KickArrays {
  const double *inv_m, *inv_i, *fx, *fy, *fz, *tx, *ty, *tz;
  double *wx, *wy, *wz;
  double h;  // dt / 2
};

// Selects on the kind instead of branches (vectorised; the same values):
// free particles move with their velocity, top-wall particles with the
// wall, bottom-wall particles not at all. Planar (disks, y = v_y = +0 and
// y0 = +0) leaves y out: y + dt (+0) is y, and dx^2 + (+0) is dx^2.
// With Kick, the loop first applies the half kick of half_kick_block to
// each particle (the same expressions, so the same values as the two loops
// one after the other; one pass over the velocities instead of two).
#if GR_KICK_AVX512
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// drift_loop<Planar, true> (the first half kick and the drift) eight
// particles per instruction, for the reason of half_kick_avx512: the same
// operations per lane in the same order (products, then sums; selects by
// kind), so the same values. The largest displacement is kept as
// std::max(max, d2) keeps it (a NaN d2 leaves it). Returns the first
// particle it left to the plain loop; *max_d2 is the largest over the rest.
template <bool Planar>
std::size_t kick_drift_avx512(const DriftArrays& a, const KickArrays& q, double dt, double wall_dx, double wall_dz,
                              double wall_vx, double wall_vz, bool measure, double affine, double affine_centre,
                              std::size_t b, std::size_t e, double* max_d2) {
  const __m512d h = _mm512_set1_pd(q.h), dtv = _mm512_set1_pd(dt);
  const __m512d wdx = _mm512_set1_pd(wall_dx), wdz = _mm512_set1_pd(wall_dz);
  const __m512d wvx = _mm512_set1_pd(wall_vx), wvz = _mm512_set1_pd(wall_vz);
  const __m512d aff = _mm512_set1_pd(affine), centre = _mm512_set1_pd(affine_centre);
  const __m512i free_kind = _mm512_set1_epi64(Free), top_kind = _mm512_set1_epi64(TopWall);
  __m512d mx = _mm512_setzero_pd();
  std::size_t k = b;
  auto kicked = [](__m512d old, __m512d scale, const double* f, std::size_t k, __mmask8 free) {
    return _mm512_mask_mov_pd(old, free, _mm512_add_pd(old, _mm512_mul_pd(scale, _mm512_loadu_pd(f + k))));
  };
  for (; k + 8 <= e; k += 8) {
    const __m512i kinds = _mm512_cvtepu8_epi64(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(a.kind + k)));
    const __mmask8 free = _mm512_cmpeq_epi64_mask(kinds, free_kind), top = _mm512_cmpeq_epi64_mask(kinds, top_kind);
    const __m512d am = _mm512_mul_pd(h, _mm512_loadu_pd(q.inv_m + k));
    const __m512d bi = _mm512_mul_pd(h, _mm512_loadu_pd(q.inv_i + k));
    const __m512d vxk = kicked(_mm512_loadu_pd(a.vx + k), am, q.fx, k, free);
    const __m512d vzk = kicked(_mm512_loadu_pd(a.vz + k), am, q.fz, k, free);
    _mm512_storeu_pd(q.wy + k, kicked(_mm512_loadu_pd(q.wy + k), bi, q.ty, k, free));
    __m512d vyk = _mm512_setzero_pd();
    if constexpr (!Planar) {
      vyk = kicked(_mm512_loadu_pd(a.vy + k), am, q.fy, k, free);
      _mm512_storeu_pd(a.vy + k, vyk);
      _mm512_storeu_pd(q.wx + k, kicked(_mm512_loadu_pd(q.wx + k), bi, q.tx, k, free));
      _mm512_storeu_pd(q.wz + k, kicked(_mm512_loadu_pd(q.wz + k), bi, q.tz, k, free));
    }
    // free: x + dt v; top wall: x + the wall's step; bottom wall: x.
    auto moved = [&](const double* x, __m512d v, __m512d wall_step) {
      const __m512d x0 = _mm512_loadu_pd(x + k);
      const __m512d walled = _mm512_mask_mov_pd(x0, top, _mm512_add_pd(x0, wall_step));
      return _mm512_mask_mov_pd(walled, free, _mm512_add_pd(x0, _mm512_mul_pd(dtv, v)));
    };
    const __m512d xk = moved(a.x, vxk, wdx), zk = moved(a.z, vzk, wdz);
    _mm512_storeu_pd(a.x + k, xk);
    _mm512_storeu_pd(a.z + k, zk);
    _mm512_storeu_pd(a.vx + k, _mm512_mask_mov_pd(vxk, top, wvx));
    _mm512_storeu_pd(a.vz + k, _mm512_mask_mov_pd(vzk, top, wvz));
    __m512d yk = _mm512_setzero_pd();
    if constexpr (!Planar) {
      const __m512d y0 = _mm512_loadu_pd(a.y + k);
      yk = _mm512_mask_mov_pd(y0, free, _mm512_add_pd(y0, _mm512_mul_pd(dtv, vyk)));
      _mm512_storeu_pd(a.y + k, yk);
    }
    if (measure) {
      const __m512d z0 = _mm512_loadu_pd(a.z0 + k);
      const __m512d dx = _mm512_sub_pd(_mm512_sub_pd(xk, _mm512_loadu_pd(a.x0 + k)),
                                       _mm512_mul_pd(aff, _mm512_sub_pd(z0, centre)));
      const __m512d dz = _mm512_sub_pd(zk, z0);
      __m512d d2;
      if constexpr (Planar) {
        d2 = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dz, dz));
      } else {
        const __m512d dy = _mm512_sub_pd(yk, _mm512_loadu_pd(a.y0 + k));
        d2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
      }
      mx = _mm512_max_pd(d2, mx);  // (d2 > mx) ? d2 : mx, as std::max(mx, d2)
    }
  }
  alignas(64) double lanes[8];
  _mm512_store_pd(lanes, mx);
  double m = 0.0;
  for (double l : lanes) m = std::max(m, l);
  *max_d2 = m;
  return k;
}
#pragma GCC diagnostic pop
#endif

template <bool Planar, bool Kick>
double drift_loop(const DriftArrays& a, const KickArrays& q, double dt, double wall_dx, double wall_dz,
                  double wall_vx, double wall_vz, bool measure, double affine, double affine_centre, std::size_t b,
                  std::size_t e) {
  double max_d2 = 0.0;
#if GR_KICK_AVX512
  if constexpr (Kick)
    b = kick_drift_avx512<Planar>(a, q, dt, wall_dx, wall_dz, wall_vx, wall_vz, measure, affine, affine_centre, b, e,
                                  &max_d2);
#endif
  const std::uint8_t* __restrict kind = a.kind;
  double *__restrict x = a.x, *__restrict y = a.y, *__restrict z = a.z;
  double *__restrict vx = a.vx, *__restrict vy = a.vy, *__restrict vz = a.vz;
  const double *__restrict x0 = a.x0, *__restrict y0 = a.y0, *__restrict z0 = a.z0;
  const double *__restrict inv_m = q.inv_m, *__restrict inv_i = q.inv_i;
  const double *__restrict fx = q.fx, *__restrict fy = q.fy, *__restrict fz = q.fz;
  const double *__restrict tx = q.tx, *__restrict ty = q.ty, *__restrict tz = q.tz;
  double *__restrict wx = q.wx, *__restrict wy = q.wy, *__restrict wz = q.wz;
  const double h = q.h;
#pragma omp simd reduction(max : max_d2)
  for (std::size_t k = b; k < e; ++k) {
    const bool free = kind[k] == Free, top = kind[k] == TopWall;
    double vxk = vx[k], vyk = 0.0, vzk = vz[k];
    if constexpr (!Planar) vyk = vy[k];
    if constexpr (Kick) {
      const double am = h * inv_m[k], bi = h * inv_i[k];
      vxk = free ? vxk + am * fx[k] : vxk;
      vzk = free ? vzk + am * fz[k] : vzk;
      wy[k] = free ? wy[k] + bi * ty[k] : wy[k];
      if constexpr (!Planar) {
        vyk = free ? vyk + am * fy[k] : vyk;
        vy[k] = vyk;
        wx[k] = free ? wx[k] + bi * tx[k] : wx[k];
        wz[k] = free ? wz[k] + bi * tz[k] : wz[k];
      }
    }
    const double xk = free ? x[k] + dt * vxk : (top ? x[k] + wall_dx : x[k]);
    const double zk = free ? z[k] + dt * vzk : (top ? z[k] + wall_dz : z[k]);
    x[k] = xk;
    z[k] = zk;
    vx[k] = top ? wall_vx : vxk;
    vz[k] = top ? wall_vz : vzk;
    double yk = 0.0;
    if constexpr (!Planar) {
      yk = free ? y[k] + dt * vyk : y[k];
      y[k] = yk;
    }
    if (measure) {
      // From the affine shear (pair_list.hpp, the rebuild criterion); affine
      // = 0 outside Lees-Edwards leaves dx^2 the plain displacement's.
      const double dx = (xk - x0[k]) - affine * (z0[k] - affine_centre), dz = zk - z0[k];
      double d2;
      if constexpr (Planar) {
        d2 = dx * dx + dz * dz;
      } else {
        const double dy = yk - y0[k];
        d2 = dx * dx + dy * dy + dz * dz;
      }
      max_d2 = std::max(max_d2, d2);
    }
  }
  return max_d2;
}

}  // namespace

double Simulation::kick_and_drift_block(const DriftTerms& d, const AffineShear& shear, std::size_t b,
                                        std::size_t e) {
  // While compacting, the speed cap acts between the kick and the drift.
  const bool fused = s_.phase != Phase::Compaction;
  if (!fused) half_kick_block(b, e);
  ParticleState& p = s_.particles;
  const PairList& list = s_.pairs;
  const bool measure = list.x0.size() == p.size();  // else the list is rebuilt anyway
  const DriftArrays a{p.kind.data(), p.x.data(),  p.y.data(),  p.z.data(),  p.vx.data(),
                      p.vy.data(),   p.vz.data(), list.x0.data(), list.y0.data(), list.z0.data()};
  const KickArrays q{p.inv_mass.data(), p.inv_inertia.data(), p.fx.data(), p.fy.data(), p.fz.data(), p.tx.data(),
                     p.ty.data(),       p.tz.data(),          p.wx.data(), p.wy.data(), p.wz.data(), 0.5 * config_.dt};
  const double affine = shear.slope, centre = shear.centre;
  auto loop = [&]<bool Planar, bool Kick>(std::size_t cb, std::size_t ce) {
    return drift_loop<Planar, Kick>(a, q, config_.dt, d.wall_dx, d.wall_dz, d.wall_vx, d.wall_vz, measure, affine,
                                    centre, cb, ce);
  };
  const bool planar = s_.box.dimension == 2;
  const bool growing = config_.geometry == Geometry::LeesEdwards && s_.phase == Phase::Compaction;
  // The force passes' records (copy_particle_records) of each chunk are
  // copied right after its drift, while the chunk is in the L1 cache; a
  // growing packing copies them after the radii below. The largest
  // displacement is the same over chunks as over the block (max is exact).
  constexpr std::size_t kChunk = 256;
  double max_d2 = 0.0;
  for (std::size_t cb = b; cb < e; cb += kChunk) {
    const std::size_t ce = std::min(e, cb + kChunk);
    const double m = planar ? (fused ? loop.template operator()<true, true>(cb, ce)
                                     : loop.template operator()<true, false>(cb, ce))
                            : (fused ? loop.template operator()<false, true>(cb, ce)
                                     : loop.template operator()<false, false>(cb, ce));
    max_d2 = std::max(max_d2, m);
    if (!growing) copy_particle_records(p, s_.box.dimension, pair_forces_, cb, ce);
  }
  // Lees-Edwards compaction grows the particles to full size.
  if (growing) {
    for (std::size_t k = b; k < e; ++k) p.radius[k] = p.final_radius[k] * d.radius_scale;
    copy_particle_records(p, s_.box.dimension, pair_forces_, b, e);
  }
  return max_d2;
}

void Simulation::rebuild_neighbours() {
  const bool resort = config_.sort_every > 0 && (s_.pairs.builds % config_.sort_every == 0);
  rebuild_pair_list(s_.particles, s_.box, s_.pairs, neighbour_, resort);
}

void Simulation::evaluate_forces() {
  const ContactSummary cs = compute_contact_forces(s_.particles, s_.box, s_.pairs, law_, config_.dt, pair_forces_);
  check_stability(cs);
  wall_pass();
  const BodyForceTerms terms = body_force_terms();
  if (!terms.any) return;
  run_in_team([&](const TeamMember& me) {
    const ParticleBlock pb = even_block(s_.particles.size(), me.t, me.nt);
    body_forces_block(terms, pb.begin, pb.end);
  });
}

void Simulation::check_stability(const ContactSummary& cs) {
  last_max_overlap_ = cs.max_overlap;
  if (!cs.finite || !(cs.max_overlap <= config_.overlap_limit)) {
    std::ostringstream m;
    m << "unstable at step " << s_.step + 1 << " ("
      << (s_.phase == Phase::Compaction ? "compaction" : "production") << " step " << s_.phase_step + 1
      << "): " << (cs.finite ? "" : "non-finite force; ") << "largest overlap " << cs.max_overlap
      << " d exceeds contact.overlap_limit = " << config_.overlap_limit
      << " d with dt/tau_c = " << config_.dt_over_tc << "; lower contact.dt_over_tc or raise contact.kappa";
    throw InstabilityError(m.str());
  }
}

bool Simulation::has_wall_pass() const { return config_.has_bottom_wall() || config_.has_top_wall(); }

void Simulation::wall_pass() {
  if (!has_wall_pass()) return;  // the pass would find nothing to do
  ParticleState& p = s_.particles;
  const std::size_t n = p.size();
  // A flat plate under the rough floor, level with the lowest wall-particle
  // centres (z = 0): a free particle that slips through a gap of the RSA layer
  // rests on it instead of falling for ever (measured: 3 of 9635 spheres fell
  // through the floor of a 20 d deep inclined chute, and their free fall made
  // every step a pair-list rebuild). Frictionless Hookean contact with the
  // pair law's k_n and damping; its reaction counts as floor force. Serial:
  // one pass, a fixed summation order of the wall forces.
  //
  // Likewise a plate over the top rough wall, level with the highest
  // wall-particle centres (the top of the slab its centres were placed in,
  // max_r + 1 above the wall's reference height: fixed by the case, so a
  // restart puts it exactly where the uninterrupted run has it), moving with
  // the wall. Measured without it: in the reduced S4-09 (mu_p = 0.1, V_wall
  // = 3.2 V0, a dilute fast flow) seed 2 lost 8 of 3370 disks through the top
  // wall within 11% of production; they flew off, one to z = 2155 d, and the
  // pair-list rebuilds over the grown box took 79% of the run's time. Its
  // reaction counts as top-wall force (the pressure feedback feels it). A
  // particle above it by more than r + 1 stops the run as unstable.
  const bool plate = config_.has_bottom_wall();
  const bool ceiling = config_.has_top_wall();
  const double ceiling_z = top_plate_z();
  double wall_fx = 0, wall_fz = 0, bottom_fx = 0, bottom_fz = 0, plate_fz = 0, ceiling_fz = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (p.kind[k] == TopWall) {
      wall_fx += p.fx[k];
      wall_fz += p.fz[k];
    } else if (p.kind[k] == BottomWall) {
      bottom_fx += p.fx[k];
      bottom_fz += p.fz[k];
    } else if (plate && p.z[k] < p.radius[k]) {
      if (p.z[k] < -p.radius[k] - 1.0) {
        std::ostringstream m;
        m << "particle " << p.id[k] << " is below the floor plate (z = " << p.z[k] << " d) at step " << s_.step;
        throw InstabilityError(m.str());
      }
      const double f = floor_plate_force(law_, p.radius[k], p.z[k], p.vz[k], p.inv_mass[k]);
      p.fz[k] += f;
      plate_fz -= f;
    } else if (ceiling && p.z[k] > ceiling_z - p.radius[k]) {
      if (p.z[k] > ceiling_z + p.radius[k] + 1.0) {
        std::ostringstream m;
        m << "particle " << p.id[k] << " is above the top wall's plate (z = " << p.z[k] << " d, plate at "
          << ceiling_z << " d) at step " << s_.step;
        throw InstabilityError(m.str());
      }
      const double f = ceiling_plate_force(law_, p.radius[k], p.z[k], p.vz[k], ceiling_z, s_.top_wall.vz,
                                           p.inv_mass[k]);
      p.fz[k] -= f;
      ceiling_fz += f;
    }
  }
  bottom_fz += plate_fz;
  if (ceiling_fz != 0) wall_fz += ceiling_fz;  // (adding +0 would turn a -0 sum into +0)
  s_.top_wall.force_x = wall_fx;
  s_.top_wall.force_z = wall_fz;
  s_.bottom_force_x = bottom_fx;
  s_.bottom_force_z = bottom_fz;
}

Simulation::BodyForceTerms Simulation::body_force_terms() const {
  const DemConfig& c = config_;
  const bool compaction = s_.phase == Phase::Compaction;
  BodyForceTerms b;
  switch (c.geometry) {
    case Geometry::ShearGravity:
      b.gz = -c.G;
      break;
    case Geometry::Chute: {
      const double th = c.theta_deg * kPi / 180.0;
      b.gx = c.G * std::sin(th);
      b.gz = -c.G * std::cos(th);
      break;
    }
    case Geometry::InclinedChute: {
      if (compaction) {
        b.gz = -c.G;  // settle straight down, then tilt
      } else {
        const double cos_t = 1.0 / std::sqrt(1.0 + c.tan_theta * c.tan_theta);
        b.gx = c.G * c.tan_theta * cos_t;
        b.gz = -c.G * cos_t;
      }
      break;
    }
    default:
      break;
  }
  // The outward concave force waits for production: on the dilute insertion
  // layer it outweighs the wall. Its stress at a wall, rho_s phi G (H/2)^2 / 2
  // (2D), grows with the layer's height H squared: for the paper's S3-25 (H =
  // 123 d dense) it is 13 P0 against P_wall = 16 P0 when dense, 43 P0 at the
  // insertion packing, so the wall was pushed out at the compaction speed cap
  // for the whole compaction and the layer then flew apart (docs/dem-model.md).
  b.concave = c.geometry == Geometry::Concave && !compaction;
  b.concave_z0 = 0.5 * (s_.bottom_surface + s_.top_wall.z + s_.top_wall.surface_offset);
  b.split = c.geometry == Geometry::InclinedChute && !compaction;
  b.Ly = s_.box.Ly;
  // Without body forces (Lees-Edwards, simple shear) the pass would add +-0
  // to every force, which changes no bit: skipped.
  b.any = b.gx != 0 || b.gz != 0 || b.concave;
  return b;
}

void Simulation::body_forces_block(const BodyForceTerms& b, std::size_t k0, std::size_t k1) {
  ParticleState& p = s_.particles;
  const double G = config_.G;
  for (std::size_t k = k0; k < k1; ++k) {
    if (p.kind[k] != Free) continue;
    const double m = p.mass[k];
    double sx = b.gx;
    if (b.split) {
      // Two halves driven in opposite x directions (paper SM, video): the
      // middle half of y goes +x, the outer quarters -x.
      const double y = wrap(p.y[k], b.Ly);
      if (y < 0.25 * b.Ly || y >= 0.75 * b.Ly) sx = -b.gx;
    }
    p.fx[k] += m * sx;
    p.fz[k] += m * b.gz;
    if (b.concave) p.fz[k] += m * G * (p.z[k] - b.concave_z0);
  }
}

void Simulation::advance_phase() {
  if (s_.phase == Phase::Compaction && s_.phase_step >= s_.compaction_steps) {
    s_.phase = Phase::Production;
    s_.phase_step = 0;
    ParticleState& p = s_.particles;
    // The top wall's x velocity is ramped up from here on (drift()).
    if (config_.geometry == Geometry::LeesEdwards) {
      // Switch the shear on with the matching linear profile, which shortens
      // the start-up transient; the images then slide at shear_rate * Lz.
      s_.box.shear_rate = config_.shear_rate;
      for (std::size_t k = 0; k < p.size(); ++k) {
        p.radius[k] = p.final_radius[k];
        p.vx[k] += config_.shear_rate * (p.z[k] - 0.5 * s_.box.Lz);
      }
    }
  }
  if (s_.phase == Phase::Production && s_.phase_step >= production_steps()) s_.phase = Phase::Done;
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

void Simulation::fix_thread_shares(const std::vector<double>& particle_shares,
                                   const std::vector<double>& pair_shares) {
  particle_split_.fix(particle_shares);
  pair_split_.fix(pair_shares);
}

void Simulation::prepare_team_split(std::size_t team) {
  const std::size_t n = s_.particles.size();
  team_split_.forces.resize(team);
  team_split_.gather.resize(team);
  for (std::size_t t = 0; t < team; ++t) {
    team_split_.forces[t] = pair_share_block(s_.pairs, n, pair_split_.edge(t), pair_split_.edge(t + 1));
    team_split_.gather[t] = particle_split_.block(n, t);
  }
}

void Simulation::forces_and_second_kick(const TeamMember& me, StepOutcome& out) {
  ParticleState& p = s_.particles;
  const Clock::time_point forces_start = Clock::now();
  contact_forces_in_team(s_.box, s_.pairs, law_, config_.dt, pair_forces_, me.t, team_split_);
  pair_split_.add_busy(me.t, seconds_since(forces_start));
  barrier_.wait(me.nt);
  const ContactSummary cs = team_contact_summary(pair_forces_, me.nt);
  if (me.t == 0) {
    out.contacts = cs;
    pair_forces_.ncontacts = cs.contacts;
  }
  if (!cs.finite || !(cs.max_overlap <= config_.overlap_limit)) return;  // every thread alike
  const ParticleBlock pb = team_split_.gather[me.t];
  Clock::time_point busy_start = Clock::now();
  double busy = 0;
  gather_contact_forces(p, s_.box, pair_forces_, me.t, team_split_);
  if (has_wall_pass()) {
    busy += seconds_since(busy_start);
    // The wall sums read every wall particle's force, and the floor plate
    // adds to free particles' forces before their body force (as the serial
    // order always was): one thread, between two barriers.
    barrier_.wait(me.nt);
    if (me.t == 0) {
      try {
        wall_pass();
        top_wall_feedback_kick();
      } catch (const InstabilityError& e) {
        out.wall_error = e.what();
      }
    }
    barrier_.wait(me.nt);
    if (!out.wall_error.empty()) return;
    busy_start = Clock::now();
  } else if (me.t == 0) {
    top_wall_feedback_kick();
  }
  const BodyForceTerms terms = body_force_terms();
  if (terms.any) body_forces_block(terms, pb.begin, pb.end);
  half_kick_block(pb.begin, pb.end);
  particle_split_.add_busy(me.t, busy + seconds_since(busy_start));
}

void Simulation::step() {
  if (s_.phase == Phase::Done) throw std::logic_error("Simulation::step after the run is done");
  // One team region per step unless the pair list is rebuilt (then two,
  // with the serial rebuild between): each thread kicks, drifts and measures
  // its own block of particles, the team agrees on the rebuild from the
  // per-thread largest displacements, then the force loop runs
  // (docs/dem-model.md, "Threads"). Every value is the one the
  // phase-by-phase loops computed.
  top_wall_feedback_kick();
  const DriftTerms drift = advance_walls_and_box();
  // The mean flow the rebuild criterion measures from, as it will be after
  // this drift (computed here: the drift moves the wall's particles).
  const AffineShear shear = affine_shear(s_.particles, s_.box, s_.pairs, drift.wall_dx);
  ParticleState& p = s_.particles;
  const std::size_t n = p.size();
  const bool list_stale = s_.pairs.x0.size() != n;
  const std::size_t team = max_team_size();
  pair_forces_.prepare(s_.pairs.size(), n, team);
  max_displacement2_.resize(team);
  particle_split_.prepare(team);
  pair_split_.prepare(team);
  prepare_team_split(team);
  StepOutcome out;
  bool rebuild = false;
  run_in_team([&](const TeamMember& me) {
    const Clock::time_point start = Clock::now();
    const ParticleBlock pb = particle_split_.block(n, me.t);
    // (It also copies the block's records for the force passes, before the
    // barrier; a rebuild recopies them all.)
    max_displacement2_[me.t] = kick_and_drift_block(drift, shear, pb.begin, pb.end);
    particle_split_.add_busy(me.t, seconds_since(start));
    barrier_.wait(me.nt);
    double max_d2 = 0.0;
    for (std::size_t u = 0; u < me.nt; ++u) max_d2 = std::max(max_d2, max_displacement2_[u]);
    const bool stale = list_stale || displacement_needs_rebuild(max_d2, shear.slope, neighbour_);
    if (me.t == 0) rebuild = stale;
    if (!stale) forces_and_second_kick(me, out);
  });
  if (rebuild) {
    rebuild_neighbours();
    pair_forces_.prepare(s_.pairs.size(), n, max_team_size());
    copy_particle_records(p, s_.box.dimension, pair_forces_, 0, n);  // the rebuild wraps and may reorder
    prepare_team_split(team);  // the force blocks follow the new list
    run_in_team([&](const TeamMember& me) { forces_and_second_kick(me, out); });
  }
  if (!out.wall_error.empty()) throw InstabilityError(out.wall_error);
  check_stability(out.contacts);
  if (++steps_since_rebalance_ == kStepsPerRebalance) {
    particle_split_.rebalance();
    pair_split_.rebalance();
    steps_since_rebalance_ = 0;
  }
  ++s_.step;
  ++s_.phase_step;
  advance_phase();
}

}  // namespace gr::dem
