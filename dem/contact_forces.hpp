#pragma once
// The force loop, in three passes over flat arrays (docs/dem-model.md,
// determinism contract):
//   1. contact test: every pair of the list is tested for overlap; touching
//      pairs are numbered in list order (a compacted contact list);
//   2. contact forces: every contact is evaluated independently (no races),
//      its force and torque lever stored per contact;
//   3. gather: each particle sums its contacts as i, then as j, in list order.
// No atomics, no reduction that depends on scheduling: the contact list and
// the sums are bitwise the same for any thread count. Pairs that do not touch
// contribute exactly +0 to the sums of the original all-pairs loop, so
// skipping them changes no bit.
#include <cstdint>
#include <vector>

#include "dem/box.hpp"
#include "dem/contact_law.hpp"
#include "dem/pair_list.hpp"
#include "dem/particle_state.hpp"

namespace gr::dem {

// Results of the last evaluation, per contact (a touching pair of the list).
struct PairForces {
  std::vector<std::uint8_t> touching;          // per pair of the list: 1 if it touched
  std::vector<std::uint32_t> contact_of_pair;  // per pair: its contact, or the zero slot
  std::vector<std::uint32_t> contacts_before;  // per pair (and one past the end): contacts before it
  std::vector<std::uint32_t> first_contact;    // per particle i: contacts with this i
  std::vector<std::uint32_t> pair;             // per contact: its pair (increasing)
  std::size_t ncontacts = 0;
  // Per contact, plus one zero slot at the end (index contacts()) that the
  // gather reads for a pair that does not touch.
  std::vector<double> fx, fy, fz;              // force on i from j
  std::vector<double> nx_ftx, nx_fty, nx_ftz;  // n x F_t: torque on i is r_i n x F_t, on j r_j n x F_t

  std::size_t contacts() const { return ncontacts; }
  // No contacts: the state right after a restart, before the first evaluation.
  void reset(std::size_t npairs, std::size_t nparticles);
};

struct ContactSummary {
  double max_overlap = 0;    // largest overlap, d
  bool finite = true;        // false if any force was not finite
};

// Evaluates every pair (advancing the tangential histories by dt, ending the
// history of pairs that no longer touch) and writes the summed contact force
// and torque of every particle into s.f*, s.t*.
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
