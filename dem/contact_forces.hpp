#pragma once
// The force loop, in three passes over flat arrays (docs/dem-model.md,
// determinism contract):
//   1. contact test: every pair of the list is tested for overlap; touching
//      pairs are numbered in list order (a compacted contact list per block,
//      with each contact's pair and particles);
//   2. contact forces: every contact is evaluated independently (no races),
//      its force and torque lever stored per contact. For a large list
//      passes 1 and 2 run interleaved, kBatch contacts at a time: a
//      contact's image and history go from the pair list to the force
//      lanes through a small buffer, not through per-contact copies
//      (ForcePasses);
//   3. gather: each particle sums its pairs as j, then as i, in list order
//      (mostly by scattering within a block, gather_contact_forces; the
//      contacts whose i another thread's block sums arrive as one packed
//      stream per thread, TeamSplit).
// No atomics, no reduction that depends on scheduling: the contact list and
// the sums are bitwise the same for any thread count. Pairs that do not touch
// contribute exactly +0 to the sums of the original all-pairs loop, so
// skipping them changes no bit.
#include <array>
#include <cstdint>
#include <vector>

#include "common/aligned_allocator.hpp"
#include "dem/box.hpp"
#include "dem/contact_law.hpp"
#include "dem/pair_list.hpp"
#include "dem/particle_state.hpp"
#include "dem/thread_team.hpp"

namespace gr::dem {

// Results of the last evaluation, per contact (a touching pair of the list).
// Contacts are numbered in list order within each thread's block of
// particles, from the block's first pair (a block has no more contacts than
// pairs): the blocks' contacts leave gaps between them, so walk them per
// particle (for_each_contact), never as 0..contacts().
inline constexpr int kRecord = 8, kPlanarRecord = 4;
// Per particle, what the contact test and the force pass read, as records
// that one load fetches (an 8-lane vector gather of one field costs about
// four times the loads and transposes of 8 records on this project's
// machine: bench/RESULTS.md, 2026-12-24). 3D, 12 doubles:
//   x y z r | vx vy vz 1/m | wx wy wz 0
// planar (disks in x-z), 8 doubles:
//   x z r 1/m | vx vz wy 0
inline constexpr int kParticleRecord = 12, kPlanarParticleRecord = 8;

// How a team shares one evaluation: per thread, the particles whose pairs
// it tests and evaluates (passes 1 and 2) and the particles whose sums it
// forms (pass 3). Both tile [0, N) in thread order; they may differ (the
// two are balanced apart, dem/work_split.hpp).
//
// A contact whose j lies in a later gather block than its i is a cross
// contact: the thread that evaluated it writes it, with its j, to its own
// export (PairForces::exports) in list order, and j's gather block reads the
// exports of the threads before it as one stream. That keeps j's order of
// summation (its pairs as j in list order, then as i) and moves the
// boundary's forces between cores as a few packed cache lines instead of
// scattered ones through the pair list (bench/RESULTS.md, 2026-12-24: on
// this host's two far cores a scattered line costs a ~350 ns round trip).
inline constexpr std::uint32_t kEndOfExport = 0xFFFFFFFFu;
inline constexpr std::size_t kMaxTeam = 256;  // threads of one evaluation, at most
struct TeamSplit {
  std::vector<ParticleBlock> forces, gather;
  std::size_t threads() const { return forces.size(); }
};

// How passes 1 and 2 run (the same bits either way, guarded by a test):
// one after the other, with copies of each contact's image and history in
// per-contact arrays, or interleaved, 64 contacts at a time through a small
// buffer. The copies are cheap while the list fits in a core's second-level
// cache and cost a quarter of a step's memory traffic when the step's
// arrays outgrow the third: on this project's machine (1 MB of L2 per
// core) the interleaved form is 13% slower at 3D N = 2000 (a 0.4 MB list),
// 8% faster at N = 8000 (1.6 MB) and 15-20% faster at N = 50000 (10 MB),
// and the same in 2D up to N = 8000 (bench/RESULTS.md, 2026-12-24). BySize
// interleaves a list of more than kInterleaveAboveBytes.
enum class ForcePasses { BySize, InPasses, Interleaved };
// Bytes per pair that passes 1 and 2 read: i j, three images, the history
// (planar: no y) and the touching flag.
inline constexpr std::size_t kPairBytes = 45, kPlanarPairBytes = 37;
inline constexpr std::size_t kInterleaveAboveBytes = std::size_t{1} << 20;

struct PairForces {
  ForcePasses force_passes = ForcePasses::BySize;
  std::vector<std::uint8_t> touching;        // per pair of the list: 1 if it touched
  std::vector<std::uint32_t> contact_begin;  // per particle i: its contacts as i are
  std::vector<std::uint32_t> contact_end;    //   [contact_begin[i], contact_end[i])
  std::vector<std::uint32_t> pair;           // per contact: its pair (room for every pair)
  std::vector<std::uint32_t> contact_i, contact_j;  // per contact: its pair's i and j
  // Per contact, the copies of its image and history that passes 1 and 2
  // one after the other use (ForcePasses; scratch of one evaluation).
  std::vector<std::int32_t> contact_img_x, contact_img_y, contact_img_z;
  std::vector<double> contact_xi_x, contact_xi_y, contact_xi_z;
  std::size_t ncontacts = 0;                 // touching pairs in all
  std::vector<double> fx, fy, fz;              // per contact: force on i from j
  std::vector<double> nx_ftx, nx_fty, nx_ftz;  // n x F_t: torque on i is r_i n x F_t, on j r_j n x F_t
  // Per particle, the gather's running sums as one record of kRecord doubles
  // (3D) or kPlanarRecord (planar): scratch of the gather.
  std::vector<double, AlignedAllocator<double, 64>> sums;
  // Per particle, the copy of the state the passes read (kParticleRecord
  // doubles, or kPlanarParticleRecord in 2D; copy_particle_records).
  std::vector<double, AlignedAllocator<double, 64>> records;
  // Per thread of the last evaluation: contacts numbered, largest overlap,
  // non-finite flag. Read by every thread after a barrier, each summing them
  // in thread order, so all decide alike.
  std::vector<std::uint32_t> block_contacts;
  std::vector<double> block_max_overlap;
  std::vector<int> block_bad;
  // Per thread: scratch of the vectorised contact numbering (each thread
  // sizes its own; contact_forces.cpp, number_run).
  std::vector<std::vector<std::uint64_t>> number_runs;
  // Per thread: the numbers of its cross contacts (TeamSplit), in list
  // order, and their export: one record of kRecord doubles (planar
  // kPlanarRecord) per contact, its force and lever components as the
  // gather sums them, then j's index in the last field's bits; a record
  // with j = kEndOfExport ends it. Each thread sizes its own.
  std::vector<std::vector<std::uint32_t>> cross;
  std::vector<std::vector<double, AlignedAllocator<double, 64>>> exports;

  std::size_t contacts() const { return ncontacts; }
  // Contact c's force on i from j (planar: f_y = +0).
  std::array<double, 3> force(std::size_t c, int dimension) const;
  // Sizes every array for this list and at most max_threads threads (no
  // allocation when nothing changed since the last call).
  void prepare(std::size_t npairs, std::size_t nparticles, std::size_t max_threads);
  // No contacts: the state right after a restart, before the first evaluation.
  void reset(std::size_t npairs, std::size_t nparticles);
};

// Calls fn(c, k) for every contact c (pair k) of the last evaluation, in
// list order.
template <class Fn>
void for_each_contact(const PairForces& pf, std::size_t nparticles, Fn&& fn) {
  for (std::size_t p = 0; p < nparticles; ++p)
    for (std::uint32_t c = pf.contact_begin[p]; c < pf.contact_end[p]; ++c) fn(std::size_t{c}, pf.pair[c]);
}

struct ContactSummary {
  double max_overlap = 0;    // largest overlap, d
  bool finite = true;        // false if any force was not finite
  std::size_t contacts = 0;  // touching pairs
};

// Evaluates every pair (advancing the tangential histories by dt, ending the
// history of pairs that no longer touch) and writes the summed contact force
// and torque of every particle into s.f*, s.t*.
ContactSummary compute_contact_forces(ParticleState& s, const Box& box, PairList& list,
                                      const ContactParams& law, double dt, PairForces& out);

// Copies particles [b, e) of s into out.records (out.prepare first). The
// passes read positions, radii, velocities and inverse masses from there, so
// every particle's record must be copied after the state last changed and
// before contact_forces_in_team runs on any thread.
void copy_particle_records(const ParticleState& s, int dimension, PairForces& out, std::size_t b, std::size_t e);

// The same loop for a team already running, so that a time step needs one
// parallel region (docs/dem-model.md, "Threads"). Every thread of the team
// calls, after out.prepare(...) for this list and copy_particle_records for
// every particle (and a barrier, if the team shared that copy out):
//   contact_forces_in_team     passes 1 and 2 on thread t's block (no barrier inside);
//   a barrier of the team
//   team_contact_summary       the same answer on every thread (thread 0
//                              stores its contact count in out.ncontacts);
//   gather_contact_forces      pass 3 on thread t's gather block.
// split.forces[t] is thread t's block of particles for passes 1 and 2
// (particle_block or pair_share_block), split.gather[t] its block for pass 3;
// every thread passes the same split, for the team's size.
void contact_forces_in_team(const Box& box, PairList& list, const ContactParams& law, double dt,
                            PairForces& out, std::size_t t, const TeamSplit& split);
ContactSummary team_contact_summary(const PairForces& out, std::size_t nt);
void gather_contact_forces(ParticleState& s, const Box& box, PairForces& out, std::size_t t,
                           const TeamSplit& split);
// Thread t's particles in pass 1: a block whose pairs make about 1/nt of the list.
ParticleBlock particle_block(const PairList& list, std::size_t nparticles, std::size_t t, std::size_t nt);
// The block of particles whose pairs start from the fraction `begin` of the
// list up to the fraction `end` (0 and 1 give the first and last particle).
ParticleBlock pair_share_block(const PairList& list, std::size_t nparticles, double begin, double end);

// Number of touching pairs in which particle k takes part (walls included).
std::vector<std::uint32_t> contacts_per_particle(const ParticleState& s, const PairList& list,
                                                 const PairForces& pf);

// Per-particle contact stress sigma_i = (1/V_i) sum_c f_c (x) l_c (docs/coarse-graining.md;
//  tension positive), l_c from i's centre to the contact point taken
// in the middle of the overlap. Row-major 3x3 per particle.
std::vector<double> particle_contact_stress(const ParticleState& s, const Box& box, const PairList& list,
                                            const PairForces& pf);

}  // namespace gr::dem
