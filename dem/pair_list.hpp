#pragma once
// Verlet pair list built from linked cells, in flat arrays. Each unordered pair
// (i, j) within r_i + r_j + skin appears once, with i < j, grouped by i (CSR).
// Periodic images are resolved at build time and stored per pair, so the
// force loop needs no minimum-image arithmetic. The tangential history of each
// pair lives here and is carried across rebuilds: by particle index, or by
// particle id when the rebuild re-sorts the particles.
//
// Determinism: the candidate order is a fixed function of the positions (cell
// by cell, then particle index); the parallel build counts then fills into
// precomputed offsets, so the list is identical for any thread count.
#include <cstdint>
#include <vector>

#include "dem/box.hpp"
#include "dem/particle_state.hpp"

namespace gr::dem {

struct PairList {
  std::vector<std::uint32_t> offset;   // pairs of i: [offset[i], offset[i+1])
  std::vector<std::uint32_t> i, j;     // the pair's particles (i < j)
  // Image of j used by the pair, in {-1, 0, 1}; 32-bit so that the force
  // loop can load them with vector gathers (there are no byte gathers).
  std::vector<std::int32_t> img_x, img_y, img_z;
  std::vector<double> xi_x, xi_y, xi_z;          // tangential history
  // Transpose: pairs in which k is the j, in list order. The gather read it
  // until 2026-12-24 (it now takes those pairs from the threads' exports,
  // contact_forces.hpp); it stays in the list and its checkpoints, where
  // the checkpoint reader validates it against the pairs.
  std::vector<std::uint32_t> as_j_offset, as_j_pair;
  // Scratch of the rebuild: the pairs of the build before this one, which a
  // rebuild without a re-sort swaps in and reads the histories from
  // (rebuild_pair_list), so that it reuses their arrays instead of
  // allocating. Not part of the list's state (nor of its checkpoints).
  struct PreviousPairs {
    std::vector<std::uint32_t> offset, j;
    std::vector<double> xi_x, xi_y, xi_z;
  } previous;

  // Reference state at the last build, for the rebuild criterion.
  std::vector<double> x0, y0, z0;
  double le_shift0 = 0;
  std::int64_t builds = 0;
  // A top wall that slides in x (simple shear, shear with gravity): one of
  // its particles, whose x displacement since the build is the wall's, and
  // the mean heights z0 of the top- and bottom-wall particles at the build;
  // wall_probe = -1 without a top wall. Derived from the state (kind, z0) by
  // find_sliding_wall at every build and on a restart; not stored.
  std::int64_t wall_probe = -1;
  double wall_z_bottom = 0, wall_height = 0;

  std::size_t size() const { return j.size(); }
};

struct NeighbourSettings {
  double skin = 0.2;
  double max_radius = 0.6;  // largest final radius in the system
};

// Wraps positions into the periodic box (and applies the Lees-Edwards image
// rule in z), optionally re-sorts the arrays along cells, rebuilds the list
// and transfers the contact history. Must be called with forces consistent
// with the state (the arrays are permuted together).
void rebuild_pair_list(ParticleState& s, Box& box, PairList& list, const NeighbourSettings& ns,
                       bool resort);

// The rebuild criterion. Displacements since the build are measured from an
// affine shear, D = x - x0 - a (z0 - z_c) e_x, because the pair separations
// follow the mean flow: for any pair and image, the change of separation is
// D_j - D_i + a (z0_j + i_z Lz - z0_i) e_x, for any a and z_c. A pair that
// was farther apart than r_i + r_j + skin at the build and touches now had
// |z0_j + i_z Lz - z0_i| <= 2 r_max + 2 max|D|, so no such pair exists while
//   2 max|D| + |a| (2 r_max + 2 max|D|) <= skin.
// Without the shear (a = 0) this is the usual 2 max|D| <= skin. The bound
// holds for any a; the one chosen is the box's mean flow, so that the skin
// is not spent on it and a sheared box rebuilds when its particles have
// moved relative to the flow, not when the flow has carried them:
//  - Lees-Edwards: a = (change of the image shift since the build) / Lz,
//    z_c = Lz/2 (dem-run starts the flow with v_x = 0 there; a common offset
//    of all D changes no separation). The image shift alone moves by Lz per
//    unit strain.
//  - A top wall sliding in x: a = (the wall's x displacement since the
//    build) / (mean top-wall height - mean bottom-wall height), z_c the
//    bottom wall's mean height: both walls' particles then have D ~ 0 (the
//    wall at V_wall used to set max|D| by itself and forced a rebuild every
//    ~16 steps of a 2D simple-shear row).
//  - Otherwise a = 0.
struct AffineShear {
  double slope = 0, centre = 0;  // a and z_c
};
// pending_wall_dx: the top wall's x displacement of a drift not yet applied
// to the positions (the step measures after its drift; 0 otherwise).
AffineShear affine_shear(const ParticleState& s, const Box& box, const PairList& list, double pending_wall_dx);
// Sets list.wall_probe, wall_z_bottom and wall_height from the state.
void find_sliding_wall(const ParticleState& s, PairList& list);
bool pair_list_needs_rebuild(const ParticleState& s, const Box& box, const PairList& list,
                             const NeighbourSettings& ns);
// The same criterion from the largest squared displacement max|D|^2 since the
// build, measured from the affine shear of slope a (for callers that measure
// it in a loop of their own).
bool displacement_needs_rebuild(double max_d2, double slope, const NeighbourSettings& ns);

}  // namespace gr::dem
