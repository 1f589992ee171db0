#pragma once
// The force loop: every pair of the list is evaluated independently (so the
// loop parallelises without races), its force and torque lever are stored per
// pair, and each particle then sums its pairs in list order. No atomics, no
// reduction that depends on scheduling: the sums are bitwise the same for any
// thread count (docs/dem-model.md, determinism contract).
#include <cstdint>
#include <vector>

#include "dem/box.hpp"
#include "dem/contact_law.hpp"
#include "dem/pair_list.hpp"
#include "dem/particle_state.hpp"

namespace gr::dem {

// Per-pair results of the last evaluation.
struct PairForces {
  std::vector<double> fx, fy, fz;   // force on i from j
  std::vector<double> nx_ftx, nx_fty, nx_ftz;  // n x F_t: torque on i is r_i n x F_t, on j r_j n x F_t
  std::vector<std::uint8_t> touching;
  void resize(std::size_t n);
};

struct ContactSummary {
  double max_overlap = 0;    // largest overlap, d
  bool finite = true;        // false if any force was not finite
};

// Evaluates every pair (advancing the tangential histories by dt) and writes
// the summed contact force and torque of every particle into s.f*, s.t*.
ContactSummary compute_contact_forces(ParticleState& s, const Box& box, PairList& list,
                                      const ContactParams& law, double dt, PairForces& out);

// Number of touching pairs in which particle k takes part (walls included).
std::vector<std::uint32_t> contacts_per_particle(const ParticleState& s, const PairList& list,
                                                 const PairForces& pf);

// Per-particle contact stress sigma_i = (1/V_i) sum_c f_c (x) l_c (docs/coarse-graining.md;
//  tension positive), l_c from i's centre to the contact point taken
// in the middle of the overlap. Row-major 3x3 per particle.
std::vector<double> particle_contact_stress(const ParticleState& s, const Box& box, const PairList& list,
                                            const PairForces& pf);

}  // namespace gr::dem
