#pragma once
// Helpers shared by the DEM tests: configs from inline case text, hand-built
// states in a wall-free periodic box, and the few physical sums (energy,
// momentum, overlaps) that the invariant tests check. Header-only, so that the
// test binary's glob (tests/dem/*.cpp) does not see it as a test file.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include <omp.h>

#include "common/ini_file.hpp"
#include "dem/case_config.hpp"
#include "dem/contact_forces.hpp"
#include "dem/contact_law.hpp"
#include "dem/pair_list.hpp"
#include "dem/particle_state.hpp"
#include "dem/simulation.hpp"

namespace gr::dem::test {

constexpr double kPi = std::numbers::pi;

// Sets the OpenMP thread count for a scope. Small systems run on one thread:
// on a shared machine, thread synchronisation costs more than the work, and
// the results are bitwise the same for any thread count (simulation_test
// checks that).
class OmpThreads {
 public:
  explicit OmpThreads(int n) : saved_(omp_get_max_threads()) { omp_set_num_threads(n); }
  ~OmpThreads() { omp_set_num_threads(saved_); }
  OmpThreads(const OmpThreads&) = delete;
  OmpThreads& operator=(const OmpThreads&) = delete;

 private:
  int saved_;
};

// A wall-free case (Lees-Edwards geometry, shear_rate 0 unless overridden):
// the config that hand-built periodic states run with. The run length is huge
// so that a hand-built production state never reaches Phase::Done.
inline std::string periodic_case_text(int dimension) {
  std::string t =
      "[system]\n"
      "dimension = " + std::to_string(dimension) + "\n"
      "geometry = lees_edwards\n"
      "n_particles = 2\n"
      "Lx = 20\n";
  if (dimension == 3) t += "Ly = 20\n";
  t +=
      "[contact]\n"
      "kappa = 1e4\n"
      "mu_p = 0.4\n"
      "[run]\n"
      "delta_n = 1000000\n"
      "n_out = 1000000\n";
  return t;
}

inline DemConfig config_from_text(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return load_case(parse_ini_text(text, "test.ini"), overrides).config;
}

inline DemConfig periodic_config(int dimension, const std::vector<std::string>& overrides = {}) {
  return config_from_text(periodic_case_text(dimension), overrides);
}

// The contact law the Simulation builds from a config (simulation.cpp).
inline ContactParams law_of(const DemConfig& c) {
  return contact_params(c);
}

inline NeighbourSettings neighbour_of(const DemConfig& c) {
  return NeighbourSettings{c.skin, 0.5 * (1.0 + c.polydispersity)};
}

// Wall-free periodic box of side L (Lees-Edwards images, shift 0, not sliding).
inline Box periodic_box(int dimension, double L) {
  Box b;
  b.dimension = dimension;
  b.Lx = L;
  b.Ly = dimension == 3 ? L : 0.0;
  b.periodic_z = true;
  b.Lz = L;
  return b;
}

inline double sphere_mass(int dimension, double r) {
  return dimension == 3 ? 4.0 / 3.0 * kPi * r * r * r : kPi * r * r;  // rho_s = 1
}

// Appends one particle (velocities given, no spin); frozen kinds get zero
// inverse mass and inertia, as the Simulation's walls do.
inline std::size_t add_particle(ParticleState& p, int dimension, double x, double y, double z, double r,
                                double vx = 0, double vy = 0, double vz = 0, ParticleKind kind = Free) {
  const double m = sphere_mass(dimension, r);
  const double inertia = (dimension == 3 ? 0.4 : 0.5) * m * r * r;
  const std::size_t k = p.size();
  for (auto* v : {&p.wx, &p.wy, &p.wz, &p.fx, &p.fy, &p.fz, &p.tx, &p.ty, &p.tz}) v->push_back(0.0);
  p.x.push_back(x);
  p.y.push_back(dimension == 3 ? y : 0.0);
  p.z.push_back(z);
  p.vx.push_back(vx);
  p.vy.push_back(dimension == 3 ? vy : 0.0);
  p.vz.push_back(vz);
  p.radius.push_back(r);
  p.final_radius.push_back(r);
  p.mass.push_back(m);
  p.inv_mass.push_back(kind == Free ? 1.0 / m : 0.0);
  p.inv_inertia.push_back(kind == Free ? 1.0 / inertia : 0.0);
  p.id.push_back(static_cast<std::int64_t>(k));
  p.kind.push_back(kind);
  return k;
}

// Makes a hand-built state consistent for Simulation(config, state): pair list
// built (no re-sort, so indices stay the caller's) and forces evaluated.
inline void make_consistent(SimulationState& s, const DemConfig& c) {
  s.phase = Phase::Production;
  rebuild_pair_list(s.particles, s.box, s.pairs, neighbour_of(c), false);
  PairForces pf;
  compute_contact_forces(s.particles, s.box, s.pairs, law_of(c), c.dt, pf);
}

// Separation vector from i to the image of j that pair k of the list uses.
struct Sep {
  double dx, dy, dz, r;
};
inline Sep pair_separation(const ParticleState& s, const Box& box, const PairList& list, std::size_t k) {
  const std::uint32_t i = list.i[k], j = list.j[k];
  const double iz = list.img_z[k];
  Sep d;
  d.dx = s.x[j] + list.img_x[k] * box.Lx + iz * box.le_shift - s.x[i];
  d.dy = s.y[j] + list.img_y[k] * box.Ly - s.y[i];
  d.dz = s.z[j] + iz * box.Lz - s.z[i];
  d.r = std::sqrt(d.dx * d.dx + d.dy * d.dy + d.dz * d.dz);
  return d;
}

// Elastic energy of the normal springs, sum over touching pairs k_n delta^2 / 2.
inline double elastic_energy(const ParticleState& s, const Box& box, const PairList& list, double k_n) {
  double e = 0;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const double overlap = s.radius[list.i[k]] + s.radius[list.j[k]] - pair_separation(s, box, list, k).r;
    if (overlap > 0) e += 0.5 * k_n * overlap * overlap;
  }
  return e;
}

// Translational plus rotational kinetic energy of the free particles.
inline double kinetic_energy(const ParticleState& p) {
  double e = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.kind[k] != Free) continue;
    e += 0.5 * p.mass[k] * (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k] + p.vz[k] * p.vz[k]);
    e += 0.5 / p.inv_inertia[k] * (p.wx[k] * p.wx[k] + p.wy[k] * p.wy[k] + p.wz[k] * p.wz[k]);
  }
  return e;
}

}  // namespace gr::dem::test
