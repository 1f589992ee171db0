#pragma once
// The contact law of Kim & Kamrin (SM section S1), as pure functions on
// explicit arguments so that the force loop and the tests call the same code.
//
//   normal:      F_n = k_n delta + gamma dDelta/dt   (repulsive magnitude; it
//                may turn slightly attractive while separating, as in LAMMPS)
//   tangential:  F_t = -k_t xi, |F_t| <= mu_p |F_n|, no tangential damping;
//                xi is the tangential displacement history of the contact.
#include <cmath>

namespace gr::dem {

// How the normal dashpot coefficient of a pair is chosen (docs/dem-model.md).
// All three agree for a pair of two particles of the characteristic mass
// m_char, which has the restitution e of the case file; they differ for
// unequal pairs:
//   Characteristic        gamma = gamma_n_char for every pair (Kim & Kamrin
//                         SM S1): e depends on the pair's effective mass.
//   ConstantRestitution   gamma = gamma_n_char sqrt(2 m_eff / m_char): the
//                         damping ratio, hence e, is the same for every pair.
//   Lammps                gamma = m_eff gamma_n with one gamma_n (a rate,
//                         1/t0) for all pairs, as LAMMPS's pair
//                         gran/hooke/history: gamma_n = 2 gamma_n_char /
//                         m_char, and e depends on the pair's sizes.
enum class DampingModel { Characteristic, ConstantRestitution, Lammps };

struct ContactParams {
  double k_n = 0;
  double k_t = 0;
  double mu_p = 0;
  double gamma_n_char = 0;   // dashpot coefficient of the characteristic pair
  DampingModel damping = DampingModel::Characteristic;
  double m_char = 0;         // characteristic mass
};

// The force loop calls the functions below inside `omp simd` loops, which
// vectorise only where they are inlined. GCC stops inlining once a
// translation unit has grown past a limit, so they are always inlined:
// on 2026-12-24 one more inlined function elsewhere in contact_forces.cpp
// left the force lanes scalar, three times slower.
//
// Damping coefficient of a pair (the force is gamma times the approach speed),
// the model fixed at compile time (the force loop is compiled once per model,
// so that it has no switch in it).
template <DampingModel M>
[[gnu::always_inline]] inline double pair_damping_as(const ContactParams& p, double inv_mass_i, double inv_mass_j) {
  if constexpr (M == DampingModel::Characteristic) {
    return p.gamma_n_char;
  } else if constexpr (M == DampingModel::ConstantRestitution) {
    const double m_eff = 1.0 / (inv_mass_i + inv_mass_j);
    return p.gamma_n_char * std::sqrt(2.0 * m_eff / p.m_char);
  } else {
    const double m_eff = 1.0 / (inv_mass_i + inv_mass_j);
    return m_eff * (2.0 * p.gamma_n_char / p.m_char);
  }
}

inline double pair_damping(const ContactParams& p, double inv_mass_i, double inv_mass_j) {
  switch (p.damping) {
    case DampingModel::Characteristic: return pair_damping_as<DampingModel::Characteristic>(p, inv_mass_i, inv_mass_j);
    case DampingModel::ConstantRestitution:
      return pair_damping_as<DampingModel::ConstantRestitution>(p, inv_mass_i, inv_mass_j);
    case DampingModel::Lammps: return pair_damping_as<DampingModel::Lammps>(p, inv_mass_i, inv_mass_j);
  }
  return p.gamma_n_char;
}

// Normal force magnitude on the pair (positive = repulsive).
// overlap = r_i + r_j - |x_j - x_i| > 0; approach_speed = (v_i - v_j).n, n
// pointing from i to j (positive while the particles close in).
[[gnu::always_inline]] inline double hooke_normal(double k_n, double gamma, double overlap, double approach_speed) {
  return k_n * overlap + gamma * approach_speed;
}

// Updates the tangential history and returns the tangential force on i.
//   n:   unit normal from i to j;  vt: tangential slip velocity of i relative
//   to j at the contact;  fn: normal force magnitude.
// The history is first rotated into the current tangent plane keeping its
// length (the contact turns as the pair rolls), then advanced by vt*dt, and
// truncated to the Coulomb cone when sliding (so that it stores exactly the
// spring stretch that the capped force implies).
struct Vec3 {
  double x, y, z;
};

// Written with selects instead of branches (the values are the same as with
// the branches: every unused lane is discarded), so that the force loop can
// evaluate several contacts per vector instruction.
[[gnu::always_inline]] inline Vec3 tangential_history_force(double k_t, double mu_p, double fn, const Vec3& n, const Vec3& vt,
                                     double dt, Vec3& xi) {
  const double old_len2 = xi.x * xi.x + xi.y * xi.y + xi.z * xi.z;
  const double xn = xi.x * n.x + xi.y * n.y + xi.z * n.z;
  const Vec3 p{xi.x - xn * n.x, xi.y - xn * n.y, xi.z - xn * n.z};
  const double new_len2 = p.x * p.x + p.y * p.y + p.z * p.z;
  const double s = std::sqrt(old_len2 / new_len2);
  // A history of zero length stays as it is; one normal to the new tangent
  // plane (new length zero) ends.
  const bool rotate = old_len2 > 0.0, keep = new_len2 > 0.0;
  xi.x = rotate ? (keep ? p.x * s : 0.0) : xi.x;
  xi.y = rotate ? (keep ? p.y * s : 0.0) : xi.y;
  xi.z = rotate ? (keep ? p.z * s : 0.0) : xi.z;
  xi.x += vt.x * dt;
  xi.y += vt.y * dt;
  xi.z += vt.z * dt;
  const Vec3 spring{-k_t * xi.x, -k_t * xi.y, -k_t * xi.z};
  const double ft2 = spring.x * spring.x + spring.y * spring.y + spring.z * spring.z;
  const double cap = mu_p * std::fabs(fn);
  const bool slide = ft2 > cap * cap;
  const double c = cap / std::sqrt(ft2);
  const Vec3 capped{spring.x * c, spring.y * c, spring.z * c};
  const Vec3 ft{slide ? capped.x : spring.x, slide ? capped.y : spring.y, slide ? capped.z : spring.z};
  xi.x = slide ? -capped.x / k_t : xi.x;
  xi.y = slide ? -capped.y / k_t : xi.y;
  xi.z = slide ? -capped.z / k_t : xi.z;
  return ft;
}

// The same law in the x-z plane, for disks: the 3D function above with every
// y component zero (the state of a 2D run: y = v_y = w_x = w_z = +0, xi_y =
// +-0), written without them. Each value is bitwise the one the 3D function
// gives there with xi_y = +0: a y term enters a sum either as +0 (kept as
// "+ 0.0", which turns a -0 into +0 exactly as the 3D sum does) or as a
// difference "a - (+0)", which is a for every a. With xi_y = -0 (a history
// reversed with its pair) the 3D function may return a zero of the other
// sign where the result is exactly zero, never another value: the law
// neither divides by nor branches on a signed zero
// (tests/dem/contact_law_test.cpp compares the two on random contacts).
//
// Scalars in and out rather than two-component structs: GCC keeps a
// 16-byte struct in memory inside an `omp simd` loop (a per-lane array it
// cannot scatter), which stops the force loop's vectorisation.
[[gnu::always_inline]] inline void tangential_history_force_planar(double k_t, double mu_p, double fn, double nx, double nz, double vtx,
                                            double vtz, double dt, double& xix, double& xiz, double& ftx,
                                            double& ftz) {
  const double old_len2 = xix * xix + xiz * xiz;
  const double xn = (xix * nx + 0.0) + xiz * nz;
  const double px = xix - xn * nx, pz = xiz - xn * nz;
  const double new_len2 = px * px + pz * pz;
  const double s = std::sqrt(old_len2 / new_len2);
  const bool rotate = old_len2 > 0.0, keep = new_len2 > 0.0;
  xix = rotate ? (keep ? px * s : 0.0) : xix;
  xiz = rotate ? (keep ? pz * s : 0.0) : xiz;
  xix += vtx * dt;
  xiz += vtz * dt;
  const double spring_x = -k_t * xix, spring_z = -k_t * xiz;
  const double ft2 = spring_x * spring_x + spring_z * spring_z;
  const double cap = mu_p * std::fabs(fn);
  const bool slide = ft2 > cap * cap;
  const double c = cap / std::sqrt(ft2);
  const double capped_x = spring_x * c, capped_z = spring_z * c;
  ftx = slide ? capped_x : spring_x;
  ftz = slide ? capped_z : spring_z;
  xix = slide ? -capped_x / k_t : xix;
  xiz = slide ? -capped_z / k_t : xiz;
}

// The flat plate under a rough floor (the plane z = 0): the normal force on a
// free particle of radius r at height z moving with vz, 0 without contact.
// Frictionless, with the pair law's stiffness and damping (the plate counts
// as infinitely heavy).
inline double floor_plate_force(const ContactParams& p, double radius, double z, double vz, double inv_mass) {
  const double overlap = radius - z;
  if (overlap <= 0) return 0.0;
  return hooke_normal(p.k_n, pair_damping(p, inv_mass, 0.0), overlap, -vz);
}

// The flat plate over a top rough wall (the plane z = plate_z, moving with
// the wall at plate_vz): the downward normal force on a free particle of
// radius r at height z moving with vz, 0 without contact. The floor plate's
// law mirrored: frictionless, the pair law's stiffness and damping, the
// plate infinitely heavy (its reaction goes to the wall's force).
inline double ceiling_plate_force(const ContactParams& p, double radius, double z, double vz, double plate_z,
                                  double plate_vz, double inv_mass) {
  const double overlap = z + radius - plate_z;
  if (overlap <= 0) return 0.0;
  return hooke_normal(p.k_n, pair_damping(p, inv_mass, 0.0), overlap, vz - plate_vz);
}

}  // namespace gr::dem
