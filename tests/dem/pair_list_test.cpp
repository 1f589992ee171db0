// The Verlet pair list (dem/pair_list.cpp) against a brute-force O(N^2)
// minimum-image oracle (periodic 3D and 2D, Lees-Edwards with a nonzero
// shift, walled boxes with frozen particles), the wrap and Lees-Edwards image
// rules, the rebuild criterion, and the transfer of contact history by
// particle id across rebuilds that re-sort the arrays.
#include "dem/pair_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include "common/rng.hpp"
#include "dem/contact_forces.hpp"
#include "dem_test_support.hpp"

namespace gr::dem {
namespace {

using test::add_particle;
using Entry = std::tuple<std::uint32_t, std::uint32_t, int, int, int>;  // i, j, image x, y, z

NeighbourSettings settings() { return NeighbourSettings{0.2, 0.6}; }

// Uniform random positions (overlaps allowed: the list is pure geometry),
// radii in [0.4, 0.6]. z in [z_lo, z_hi); particles below z_wall_lo or above
// z_wall_hi are frozen wall particles.
ParticleState random_state(int dim, const Box& box, std::size_t n, std::uint64_t seed, double z_lo, double z_hi,
                           double z_wall_lo = -1e300, double z_wall_hi = 1e300) {
  Rng rng(seed, RngStream::TestData);
  ParticleState p;
  for (std::size_t k = 0; k < n; ++k) {
    const double x = rng.uniform(0, box.Lx);
    const double y = dim == 3 ? rng.uniform(0, box.Ly) : 0.0;
    const double z = rng.uniform(z_lo, z_hi);
    const double r = rng.uniform(0.4, 0.6);
    const ParticleKind kind = z < z_wall_lo ? BottomWall : (z > z_wall_hi ? TopWall : Free);
    add_particle(p, dim, x, y, z, r, rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), kind);
  }
  return p;
}

// Every pair (i < j, not both frozen) and image with distance < r_i + r_j +
// skin, by brute force over all pairs and all images that can matter.
std::vector<Entry> brute_force(const ParticleState& s, const Box& box, double skin) {
  std::vector<Entry> out;
  const bool three_d = box.dimension == 3;
  const int zr = box.periodic_z ? 1 : 0, yr = three_d ? 1 : 0;
  for (std::uint32_t i = 0; i < s.size(); ++i) {
    for (std::uint32_t j = i + 1; j < s.size(); ++j) {
      if (s.kind[i] != Free && s.kind[j] != Free) continue;
      const double cut = s.final_radius[i] + s.final_radius[j] + skin;
      int found = 0;
      for (int iz = -zr; iz <= zr; ++iz)
        for (int iy = -yr; iy <= yr; ++iy)
          for (int ix = -2; ix <= 2; ++ix) {
            // Lees-Edwards (box.hpp): the image above (z + Lz) is shifted by +le_shift in x.
            const double dx = s.x[j] + ix * box.Lx + iz * box.le_shift - s.x[i];
            const double dy = three_d ? s.y[j] + iy * box.Ly - s.y[i] : 0.0;
            const double dz = s.z[j] + iz * box.Lz - s.z[i];
            if (dx * dx + dy * dy + dz * dz < cut * cut) {
              out.emplace_back(i, j, ix, iy, iz);
              ++found;
            }
          }
      EXPECT_LE(found, 1) << "box too small for a unique image: test set-up error";
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Entry> entries(const PairList& list) {
  std::vector<Entry> out;
  for (std::size_t k = 0; k < list.size(); ++k)
    out.emplace_back(list.i[k], list.j[k], list.img_x[k], list.img_y[k], list.img_z[k]);
  std::sort(out.begin(), out.end());
  return out;
}

// CSR structure and its transpose are consistent with the pair arrays.
void check_structure(const ParticleState& s, const PairList& list) {
  ASSERT_EQ(list.offset.size(), s.size() + 1);
  ASSERT_EQ(list.offset.back(), list.size());
  for (std::size_t p = 0; p < s.size(); ++p)
    for (std::uint32_t k = list.offset[p]; k < list.offset[p + 1]; ++k) {
      EXPECT_EQ(list.i[k], p);
      EXPECT_LT(list.i[k], list.j[k]);
    }
  ASSERT_EQ(list.as_j_offset.size(), s.size() + 1);
  std::size_t seen = 0;
  for (std::size_t p = 0; p < s.size(); ++p)
    for (std::uint32_t m = list.as_j_offset[p]; m < list.as_j_offset[p + 1]; ++m, ++seen)
      EXPECT_EQ(list.j[list.as_j_pair[m]], p);
  EXPECT_EQ(seen, list.size());
}

void expect_matches_oracle(ParticleState& s, Box& box, bool resort) {
  PairList list;
  rebuild_pair_list(s, box, list, settings(), resort);
  check_structure(s, list);
  // Positions are wrapped into the box by the rebuild.
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_GE(s.x[k], 0.0);
    EXPECT_LT(s.x[k], box.Lx);
    if (box.dimension == 3) {
      EXPECT_GE(s.y[k], 0.0);
      EXPECT_LT(s.y[k], box.Ly);
    }
    if (box.periodic_z) {
      EXPECT_GE(s.z[k], 0.0);
      EXPECT_LT(s.z[k], box.Lz);
    }
  }
  const std::vector<Entry> want = brute_force(s, box, settings().skin);
  const std::vector<Entry> got = entries(list);
  EXPECT_GT(want.size(), s.size());  // a dense state: several neighbours each
  EXPECT_EQ(got.size(), want.size());
  std::vector<Entry> missing, extra;
  std::set_difference(want.begin(), want.end(), got.begin(), got.end(), std::back_inserter(missing));
  std::set_difference(got.begin(), got.end(), want.begin(), want.end(), std::back_inserter(extra));
  EXPECT_TRUE(missing.empty()) << missing.size() << " pairs missing, first (" << std::get<0>(missing[0]) << ","
                               << std::get<1>(missing[0]) << ")";
  EXPECT_TRUE(extra.empty()) << extra.size() << " spurious pairs";
}

TEST(PairListOracle, Periodic3D) {
  Box box = test::periodic_box(3, 6.0);
  ParticleState s = random_state(3, box, 400, 1, 0, box.Lz);
  expect_matches_oracle(s, box, false);
}

TEST(PairListOracle, Periodic3DResorted) {
  Box box = test::periodic_box(3, 6.0);
  ParticleState s = random_state(3, box, 400, 2, 0, box.Lz);
  expect_matches_oracle(s, box, true);
}

TEST(PairListOracle, Periodic2D) {
  Box box = test::periodic_box(2, 14.0);
  ParticleState s = random_state(2, box, 300, 3, 0, box.Lz);
  expect_matches_oracle(s, box, true);
}

TEST(PairListOracle, ThreeCellsPerSide) {
  // L = 4.5: floor(4.5 / 1.4) = 3 cells, the smallest allowed grid, where
  // the +-1 cell stencil wraps onto every cell.
  Box box = test::periodic_box(3, 4.5);
  ParticleState s = random_state(3, box, 120, 4, 0, box.Lz);
  expect_matches_oracle(s, box, false);
}

TEST(PairListOracle, LeesEdwards3DWithShift) {
  for (double shift : {2.7, 0.05, 5.93}) {
    Box box = test::periodic_box(3, 6.0);
    box.Lz = 7.3;
    box.le_shift = shift;
    ParticleState s = random_state(3, box, 450, 5, 0, box.Lz);
    expect_matches_oracle(s, box, true);
  }
}

TEST(PairListOracle, LeesEdwards2DWithShift) {
  Box box = test::periodic_box(2, 12.0);
  box.Lz = 9.1;
  box.le_shift = 4.37;
  ParticleState s = random_state(2, box, 200, 6, 0, box.Lz);
  expect_matches_oracle(s, box, false);
}

TEST(PairListOracle, WalledBoxSkipsFrozenPairs) {
  for (int dim : {3, 2}) {
    Box box = test::periodic_box(dim, 6.0);
    box.periodic_z = false;
    box.Lz = 0;
    ParticleState s = random_state(dim, box, dim == 3 ? 400 : 150, 7, 0.0, 9.0, 1.0, 8.0);
    ASSERT_GT(std::count(s.kind.begin(), s.kind.end(), BottomWall), 10);
    ASSERT_GT(std::count(s.kind.begin(), s.kind.end(), TopWall), 10);
    expect_matches_oracle(s, box, true);
  }
}

TEST(PairListWrap, LeesEdwardsImageRule) {
  // A particle that left through the top re-enters through the bottom from
  // the image below, which sits at -le_shift in x and moves at -shear_rate Lz.
  Box box = test::periodic_box(3, 6.0);
  box.Lz = 8.0;
  box.shear_rate = 0.1;
  box.le_shift = 6.0 + 1.5;  // also checks that the shift is wrapped into [0, Lx)
  ParticleState s;
  add_particle(s, 3, 3.0, 2.0, 8.25, 0.5, 0.2, 0.0, 0.0);   // above the top
  add_particle(s, 3, 1.0, 2.0, -0.5, 0.5, 0.3, 0.0, 0.0);   // below the bottom
  add_particle(s, 3, -0.5, 6.5, 4.0, 0.5, 0.0, 0.0, 0.0);   // out in x and y only
  PairList list;
  rebuild_pair_list(s, box, list, settings(), false);
  EXPECT_NEAR(box.le_shift, 1.5, 1e-15);
  EXPECT_NEAR(s.z[0], 0.25, 1e-15);
  EXPECT_NEAR(s.x[0], 3.0 - 1.5, 1e-15);
  EXPECT_NEAR(s.vx[0], 0.2 - 0.1 * 8.0, 1e-15);
  EXPECT_NEAR(s.z[1], 7.5, 1e-15);
  EXPECT_NEAR(s.x[1], 1.0 + 1.5, 1e-15);
  EXPECT_NEAR(s.vx[1], 0.3 + 0.1 * 8.0, 1e-15);
  EXPECT_NEAR(s.x[2], 5.5, 1e-15);
  EXPECT_NEAR(s.y[2], 0.5, 1e-15);
  EXPECT_EQ(s.vx[2], 0.0);
}

TEST(PairListRebuild, Criterion) {
  // Rebuild when 2 max|D| + |a| (2 r_max + 2 max|D|) > skin, D the displacement
  // from the affine shear a z0 e_x, a the change of the image shift over Lz.
  Box box = test::periodic_box(3, 6.0);
  box.le_shift = 1.0;
  ParticleState s = random_state(3, box, 50, 8, 0, box.Lz);
  PairList list;
  const NeighbourSettings ns = settings();  // skin 0.2, r_max 0.6
  EXPECT_TRUE(pair_list_needs_rebuild(s, box, list, ns));  // never built
  rebuild_pair_list(s, box, list, ns, false);
  EXPECT_FALSE(pair_list_needs_rebuild(s, box, list, ns));
  s.x[7] += 0.09;
  EXPECT_FALSE(pair_list_needs_rebuild(s, box, list, ns));
  s.x[7] += 0.02;
  EXPECT_TRUE(pair_list_needs_rebuild(s, box, list, ns));
  s.x[7] -= 0.11;
  // The shear flow itself, every particle carried by a (z0 - Lz/2) and the
  // image shift by a Lz, spends only a (2 r_max) of the skin: at a = 0.16 the
  // particles have moved up to 0.48 d and the shift 0.96 d, and the list
  // still holds every pair that can touch.
  const std::vector<double> x_built = s.x;
  auto shear = [&](double a) {
    for (std::size_t k = 0; k < s.size(); ++k) s.x[k] = x_built[k] + a * (list.z0[k] - 0.5 * box.Lz);
    box.le_shift = list.le_shift0 + a * box.Lz;
  };
  shear(0.16);
  EXPECT_FALSE(pair_list_needs_rebuild(s, box, list, ns));
  shear(-0.16);
  EXPECT_FALSE(pair_list_needs_rebuild(s, box, list, ns));
  shear(0.17);
  EXPECT_TRUE(pair_list_needs_rebuild(s, box, list, ns));
  // A shift the particles do not follow is a displacement like any other:
  // D = -a (z0 - Lz/2), here up to 0.15 d.
  shear(0.0);
  box.le_shift += 0.3;
  EXPECT_TRUE(pair_list_needs_rebuild(s, box, list, ns));
}

// Touching pairs and images (brute force) that the list does not hold.
std::size_t touching_pairs_missing(const ParticleState& s, const Box& box, const PairList& list) {
  const std::vector<Entry> touching = brute_force(s, box, 0.0), listed = entries(list);
  std::vector<Entry> missing;
  std::set_difference(touching.begin(), touching.end(), listed.begin(), listed.end(), std::back_inserter(missing));
  return missing.size();
}

// The criterion is safe: in random sheared and jiggled states of a
// Lees-Edwards box, whenever it says the list still serves, every pair and
// image that touches (brute force) is in the list. Fails (checked) for the
// criterion without the a (2 r_max + 2 max|D|) term.
TEST(PairListRebuild, WhileTheCriterionHoldsNoTouchingPairIsMissing) {
  Rng rng(77, RngStream::TestData);
  int kept = 0, trials = 0;
  for (int dim : {3, 2}) {
    for (int trial = 0; trial < 60; ++trial, ++trials) {
      Box box = test::periodic_box(dim, 6.0);
      box.le_shift = rng.uniform(0, box.Lx);
      ParticleState s = random_state(dim, box, dim == 3 ? 160 : 40, 100 + trial, 0, box.Lz);
      PairList list;
      const NeighbourSettings ns = settings();
      rebuild_pair_list(s, box, list, ns, false);
      const double a = rng.uniform(-0.4, 0.4), m = rng.uniform(0.0, 0.02);
      for (std::size_t k = 0; k < s.size(); ++k) {
        s.x[k] = list.x0[k] + a * (list.z0[k] - 0.5 * box.Lz) + m * rng.uniform(-1, 1);
        if (dim == 3) s.y[k] = list.y0[k] + m * rng.uniform(-1, 1);
        s.z[k] = list.z0[k] + m * rng.uniform(-1, 1);
      }
      box.le_shift = list.le_shift0 + a * box.Lz;
      if (pair_list_needs_rebuild(s, box, list, ns)) continue;
      ++kept;
      EXPECT_EQ(touching_pairs_missing(s, box, list), 0u)
          << "dim " << dim << " trial " << trial << ": a = " << a << ", m = " << m;
    }
  }
  EXPECT_GT(kept, trials / 5) << "too few states kept the list: the test would test nothing";
}

// The same for a layer between two rough walls whose top wall slides in x
// (simple shear): the top wall's particles move by W, the bottom wall's stay,
// the free particles follow the linear profile between them and jiggle.
// Measured from that shear, states whose plain displacements (up to |W|)
// exceed the skin many times keep the list, and no touching pair is missing.
// Fails (checked) for the criterion without the a (2 r_max + 2 max|D|) term.
TEST(PairListRebuild, ASlidingTopWallIsMeasuredFromTheShearBetweenTheWalls) {
  Rng rng(78, RngStream::TestData);
  int kept = 0, trials = 0, kept_beyond_plain = 0;
  for (int dim : {3, 2}) {
    for (int trial = 0; trial < 60; ++trial, ++trials) {
      Box box = test::periodic_box(dim, 6.0);
      box.periodic_z = false;
      box.Lz = 0;
      ParticleState s = random_state(dim, box, dim == 3 ? 240 : 60, 300 + trial, 0, 7.0, 1.0, 6.0);
      // Flat walls, so that the shear alone, not the walls' roughness, sets
      // how far the wall may slide before the list must be rebuilt.
      for (std::size_t k = 0; k < s.size(); ++k) {
        if (s.kind[k] == BottomWall) s.z[k] = 0.5;
        if (s.kind[k] == TopWall) s.z[k] = 6.5;
      }
      PairList list;
      const NeighbourSettings ns = settings();
      rebuild_pair_list(s, box, list, ns, false);
      ASSERT_GE(list.wall_probe, 0);
      EXPECT_DOUBLE_EQ(list.wall_height, 6.0);
      const double W = rng.uniform(-3.5, 3.5), m = rng.uniform(0.0, 0.02);
      const double a = W / list.wall_height;
      double plain_max = 0;
      for (std::size_t k = 0; k < s.size(); ++k) {
        if (s.kind[k] == TopWall) {
          s.x[k] = list.x0[k] + W;
        } else if (s.kind[k] == Free) {
          s.x[k] = list.x0[k] + a * (list.z0[k] - list.wall_z_bottom) + m * rng.uniform(-1, 1);
          if (dim == 3) s.y[k] = list.y0[k] + m * rng.uniform(-1, 1);
          s.z[k] = list.z0[k] + m * rng.uniform(-1, 1);
        }
        plain_max = std::max(plain_max, std::fabs(s.x[k] - list.x0[k]));
      }
      EXPECT_NEAR(affine_shear(s, box, list, 0.0).slope, a, 1e-12);
      if (pair_list_needs_rebuild(s, box, list, ns)) continue;
      ++kept;
      if (2.0 * plain_max > 3.0 * ns.skin) ++kept_beyond_plain;
      EXPECT_EQ(touching_pairs_missing(s, box, list), 0u)
          << "dim " << dim << " trial " << trial << ": W = " << W << ", m = " << m;
    }
  }
  EXPECT_GT(kept, trials / 5) << "too few states kept the list: the test would test nothing";
  EXPECT_GT(kept_beyond_plain, 5) << "the shear reference should keep lists the plain criterion would rebuild";
}

// ---------------------------------------------------------------------------
// Contact history across a rebuild, with re-sorting (carried by particle id)
// and without (carried by particle index).

// A jittered cubic (square) lattice of spacing 1 with radii in [0.5, 0.58]:
// most neighbours touch, none nearly coincide.
ParticleState touching_lattice(int dim, int cells, std::uint64_t seed) {
  Rng rng(seed, RngStream::TestData);
  ParticleState p;
  const int ny = dim == 3 ? cells : 1;
  for (int a = 0; a < cells; ++a)
    for (int b = 0; b < ny; ++b)
      for (int c = 0; c < cells; ++c) {
        const double x = a + 0.5 + rng.uniform(-0.05, 0.05);
        const double y = dim == 3 ? b + 0.5 + rng.uniform(-0.05, 0.05) : 0.0;
        const double z = c + 0.5 + rng.uniform(-0.05, 0.05);
        const std::size_t k = add_particle(p, dim, x, y, z, rng.uniform(0.5, 0.58), rng.uniform(-1, 1),
                                           rng.uniform(-1, 1), rng.uniform(-1, 1));
        p.wx[k] = rng.uniform(-1, 1);
        p.wy[k] = rng.uniform(-1, 1);
        p.wz[k] = rng.uniform(-1, 1);
      }
  // Store the particles in a scrambled order, so that a re-sort permutes them.
  std::vector<std::uint32_t> order(p.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) order[k] = k;
  for (std::size_t k = order.size() - 1; k > 0; --k)
    std::swap(order[k], order[static_cast<std::size_t>(rng.uniform() * static_cast<double>(k + 1))]);
  p.permute(order);
  return p;
}

struct History {
  double x, y, z;
};
// xi of every pair with history, keyed by (lower id, higher id) and oriented
// as the displacement of the lower id relative to the higher.
std::map<std::pair<std::int64_t, std::int64_t>, History> history_by_id(const ParticleState& s,
                                                                       const PairList& list) {
  std::map<std::pair<std::int64_t, std::int64_t>, History> h;
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (list.xi_x[k] == 0 && list.xi_y[k] == 0 && list.xi_z[k] == 0) continue;
    const std::int64_t a = s.id[list.i[k]], b = s.id[list.j[k]];
    const double sign = a < b ? 1.0 : -1.0;
    h[{std::min(a, b), std::max(a, b)}] = History{sign * list.xi_x[k], sign * list.xi_y[k], sign * list.xi_z[k]};
  }
  return h;
}

// Every pair of `before` in `after`, with bit-identical history.
void expect_same_histories(const std::map<std::pair<std::int64_t, std::int64_t>, History>& before,
                           const std::map<std::pair<std::int64_t, std::int64_t>, History>& after) {
  ASSERT_EQ(after.size(), before.size());
  for (const auto& [key, h] : before) {
    const auto it = after.find(key);
    ASSERT_NE(it, after.end()) << "history of pair (" << key.first << "," << key.second << ") lost";
    EXPECT_EQ(it->second.x, h.x);
    EXPECT_EQ(it->second.y, h.y);
    EXPECT_EQ(it->second.z, h.z);
  }
}

void check_history_survives(int dim, Box box, double tx, double ty, double tz, bool resort = true) {
  const DemConfig c = test::periodic_config(dim);
  ParticleState s = touching_lattice(dim, 6, 11 + dim);
  PairList list;
  rebuild_pair_list(s, box, list, settings(), false);
  PairForces pf;
  // A few evaluations with the random slip velocities build up histories.
  for (int n = 0; n < 3; ++n) compute_contact_forces(s, box, list, test::law_of(c), c.dt, pf);
  const auto before = history_by_id(s, list);
  ASSERT_GT(before.size(), s.size());  // most lattice bonds (dim per particle) touch
  const std::vector<std::int64_t> ids_before = s.id;
  // Per-particle force of the next evaluation, by id, for comparison below.
  ParticleState ref = s;
  PairList ref_list = list;
  compute_contact_forces(ref, box, ref_list, test::law_of(c), c.dt, pf);

  // Translate everything (the contacts do not change; many images do once
  // the rebuild wraps the positions), then rebuild with re-sorting.
  for (std::size_t k = 0; k < s.size(); ++k) {
    s.x[k] += tx;
    s.y[k] += ty;
    s.z[k] += tz;
  }
  rebuild_pair_list(s, box, list, settings(), resort);
  if (resort)
    EXPECT_NE(s.id, ids_before) << "the re-sort did not permute: the test would not exercise the transfer";
  else
    EXPECT_EQ(s.id, ids_before);
  // Same pairs, bit-identical history (the transfer copies and flips signs).
  expect_same_histories(before, history_by_id(s, list));
  int flipped = 0;
  for (std::size_t k = 0; k < list.size(); ++k) flipped += s.id[list.i[k]] > s.id[list.j[k]];
  EXPECT_GT(flipped, 0) << "no pair changed orientation: the sign flip is untested";

  // The next evaluation gives the same per-particle forces as without the
  // rebuild. Tolerance: the translation changes the rounding of the
  // separations (~1e-15 d), i.e. forces by ~k_n 1e-15 = 1e-11; 1e-8 absolute.
  compute_contact_forces(s, box, list, test::law_of(c), c.dt, pf);
  const std::vector<std::uint32_t> at = s.index_of_id();
  for (std::size_t k = 0; k < ref.size(); ++k) {
    const std::uint32_t m = at[static_cast<std::size_t>(ref.id[k])];
    EXPECT_NEAR(s.fx[m], ref.fx[k], 1e-8);
    EXPECT_NEAR(s.fy[m], ref.fy[k], 1e-8);
    EXPECT_NEAR(s.fz[m], ref.fz[k], 1e-8);
    EXPECT_NEAR(s.ty[m], ref.ty[k], 1e-8);
  }
}

TEST(PairListHistory, SurvivesResortAndImageChanges3D) {
  check_history_survives(3, test::periodic_box(3, 6.0), 3.0, 2.0, 0.0);
}

TEST(PairListHistory, SurvivesResortAndImageChanges2D) {
  check_history_survives(2, test::periodic_box(2, 6.0), 3.0, 0.0, 2.5);
}

TEST(PairListHistory, SurvivesImageChangesWithoutResort3D) {
  check_history_survives(3, test::periodic_box(3, 6.0), 3.0, 2.0, 0.0, false);
}

TEST(PairListHistory, SurvivesImageChangesWithoutResort2D) {
  check_history_survives(2, test::periodic_box(2, 6.0), 3.0, 0.0, 2.5, false);
}

// Two rebuilds without a re-sort: the second builds its list in the arrays
// of the first (PairList::previous) and must still carry every history.
TEST(PairListHistory, SurvivesTwoRebuildsWithoutResort) {
  const DemConfig c = test::periodic_config(3);
  Box box = test::periodic_box(3, 6.0);
  ParticleState s = touching_lattice(3, 6, 17);
  PairList list;
  rebuild_pair_list(s, box, list, settings(), false);
  PairForces pf;
  for (int n = 0; n < 3; ++n) compute_contact_forces(s, box, list, test::law_of(c), c.dt, pf);
  const auto before = history_by_id(s, list);
  ASSERT_GT(before.size(), s.size());
  rebuild_pair_list(s, box, list, settings(), false);
  rebuild_pair_list(s, box, list, settings(), false);
  expect_same_histories(before, history_by_id(s, list));
}

TEST(PairListHistory, SurvivesLeesEdwardsWrap) {
  Box box = test::periodic_box(3, 6.0);
  box.le_shift = 2.2;
  // Translating along z moves particles through the sliding boundary: their
  // partners are then found through the shifted image.
  check_history_survives(3, box, 0.0, 0.0, 2.5);
}

}  // namespace
}  // namespace gr::dem
