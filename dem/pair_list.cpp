#include "dem/pair_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dem/thread_team.hpp"

namespace gr::dem {
namespace {

long floor_div(long a, long b) {
  long q = a / b;
  if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
  return q;
}

// Uniform cells of side >= the largest pair cutoff.
struct CellGrid {
  long nx = 1, ny = 1, nz = 1;
  double csx = 1, csy = 1, csz = 1, zmin = 0;
  bool periodic_z = false;
  std::vector<std::uint32_t> start;   // particles of cell c: [start[c], start[c+1])
  std::vector<std::uint32_t> members;

  long cell_x(double x) const { return std::clamp<long>(static_cast<long>(std::floor(x / csx)), 0, nx - 1); }
  long cell_y(double y) const { return std::clamp<long>(static_cast<long>(std::floor(y / csy)), 0, ny - 1); }
  long cell_z(double z) const {
    return std::clamp<long>(static_cast<long>(std::floor((z - zmin) / csz)), 0, nz - 1);
  }
  long index(long cx, long cy, long cz) const { return (cz * ny + cy) * nx + cx; }
};

CellGrid make_grid(const ParticleState& s, const Box& box, double rc) {
  CellGrid g;
  g.nx = static_cast<long>(std::floor(box.Lx / rc));
  if (g.nx < 3) throw std::logic_error("pair list: box shorter than three cells in x");
  g.csx = box.Lx / static_cast<double>(g.nx);
  if (box.dimension == 3) {
    g.ny = static_cast<long>(std::floor(box.Ly / rc));
    if (g.ny < 3) throw std::logic_error("pair list: box shorter than three cells in y");
    g.csy = box.Ly / static_cast<double>(g.ny);
  }
  g.periodic_z = box.periodic_z;
  if (box.periodic_z) {
    g.nz = static_cast<long>(std::floor(box.Lz / rc));
    if (g.nz < 3) throw std::logic_error("pair list: box shorter than three cells in z");
    g.csz = box.Lz / static_cast<double>(g.nz);
    g.zmin = 0;
  } else {
    double lo = s.z.empty() ? 0 : s.z[0], hi = lo;
    for (double z : s.z) {
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
    g.zmin = lo;
    const double h = std::max(hi - lo, 0.0);
    g.nz = std::max<long>(1, static_cast<long>(std::floor(h / rc)));
    g.csz = std::max(h / static_cast<double>(g.nz), rc);
  }
  return g;
}

void fill_cells(CellGrid& g, const ParticleState& s, std::vector<long>& cell_of) {
  const std::size_t n = s.size();
  const long ncell = g.nx * g.ny * g.nz;
  cell_of.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const long cy = g.ny > 1 ? g.cell_y(s.y[k]) : 0;
    cell_of[k] = g.index(g.cell_x(s.x[k]), cy, g.cell_z(s.z[k]));
  }
  g.start.assign(static_cast<std::size_t>(ncell) + 1, 0);
  for (std::size_t k = 0; k < n; ++k) ++g.start[static_cast<std::size_t>(cell_of[k]) + 1];
  for (long c = 0; c < ncell; ++c) g.start[c + 1] += g.start[c];
  g.members.resize(n);
  std::vector<std::uint32_t> cursor(g.start.begin(), g.start.end() - 1);
  for (std::size_t k = 0; k < n; ++k) g.members[cursor[cell_of[k]]++] = static_cast<std::uint32_t>(k);
}

void wrap_into_box(ParticleState& s, Box& box) {
  const double le_v = box.le_velocity();
  if (box.periodic_z) box.le_shift = wrap(box.le_shift, box.Lx);
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (box.periodic_z) {
      while (s.z[k] >= box.Lz) {
        s.z[k] -= box.Lz;
        s.x[k] -= box.le_shift;
        s.vx[k] -= le_v;
      }
      while (s.z[k] < 0) {
        s.z[k] += box.Lz;
        s.x[k] += box.le_shift;
        s.vx[k] += le_v;
      }
    }
    s.x[k] = wrap(s.x[k], box.Lx);
    if (box.dimension == 3) s.y[k] = wrap(s.y[k], box.Ly);
  }
}

// History of the old list keyed by particle id: for each lower id, the
// (higher id, xi) of its pairs that carry history.
struct HistoryById {
  std::vector<std::uint32_t> offset;
  std::vector<std::int64_t> partner;
  std::vector<double> hx, hy, hz;
};

HistoryById collect_history(const ParticleState& s, const PairList& list) {
  HistoryById h;
  const std::size_t n = s.size();
  h.offset.assign(n + 1, 0);
  auto has = [&](std::size_t k) { return list.xi_x[k] != 0.0 || list.xi_y[k] != 0.0 || list.xi_z[k] != 0.0; };
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (!has(k)) continue;
    const auto lo = std::min(s.id[list.i[k]], s.id[list.j[k]]);
    ++h.offset[static_cast<std::size_t>(lo) + 1];
  }
  for (std::size_t a = 0; a < n; ++a) h.offset[a + 1] += h.offset[a];
  const std::size_t m = h.offset[n];
  h.partner.resize(m);
  h.hx.resize(m);
  h.hy.resize(m);
  h.hz.resize(m);
  std::vector<std::uint32_t> cursor(h.offset.begin(), h.offset.end() - 1);
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (!has(k)) continue;
    const auto a = s.id[list.i[k]], b = s.id[list.j[k]];
    const auto lo = std::min(a, b), hi = std::max(a, b);
    // xi is the displacement of i relative to j; store it oriented lo -> hi.
    const double sign = (a == lo) ? 1.0 : -1.0;
    const std::uint32_t at = cursor[static_cast<std::size_t>(lo)]++;
    h.partner[at] = hi;
    h.hx[at] = sign * list.xi_x[k];
    h.hy[at] = sign * list.xi_y[k];
    h.hz[at] = sign * list.xi_z[k];
  }
  return h;
}

// One candidate found by a thread, kept until the list's offsets are known.
struct FoundPair {
  std::uint32_t j;
  std::int32_t img_x, img_y, img_z;
};

// A thread's candidates: found[0..used) (the vector's size is its room).
// One cache line each: the threads update theirs all through the visit, and
// two in one line made every update a transfer between the cores (the
// parallel visit was slower per particle than the serial one).
struct alignas(64) FoundPairs {
  std::vector<FoundPair> found;
  std::size_t used = 0;
  // Room for `more` candidates past `used`.
  void make_room(std::size_t more) {
    if (used + more > found.size()) found.resize(std::max(2 * found.size(), used + more));
  }
};

// The candidate pairs of the list: every j > i within the cutoff
// r_i + r_j + skin (final radii), with the periodic and Lees-Edwards image of
// j that is that close, visited in a fixed order (cell by cell, then
// particle index), so that counting and filling see the same pairs.
struct CandidatePairs {
  const ParticleState& s;
  const Box& box;
  const CellGrid& grid;
  double rc;    // cell search radius
  double skin;

  // Appends i's candidates to out in that order. The cells of one row that
  // share an image are consecutive, so their members are one range of
  // grid.members; each member is tested without a branch (its entry is
  // written, and kept by advancing `used` only if it is a candidate): the
  // tests j > i and d < cutoff are as unpredictable as coin flips, and a
  // rebuild spent most of its time in their mispredictions
  // (bench/RESULTS.md, 2026-12-24). The arithmetic is the one the
  // per-candidate loop did, so the same pairs in the same order.
  void visit(std::size_t i, FoundPairs& out) const {
    const long nx = grid.nx, ny = grid.ny, nz = grid.nz;
    const bool three_d = box.dimension == 3;
    const double xi = s.x[i], yi = s.y[i], zi = s.z[i], ri = s.final_radius[i];
    const bool wall_i = s.kind[i] != Free;
    const auto ii = static_cast<std::uint32_t>(i);
    const double* __restrict x = s.x.data();
    const double* __restrict y = s.y.data();
    const double* __restrict z = s.z.data();
    const double* __restrict rf = s.final_radius.data();
    const std::uint8_t* __restrict kind = s.kind.data();
    const std::uint32_t* __restrict members = grid.members.data();
    long z_lo, z_hi;
    if (grid.periodic_z) {
      z_lo = static_cast<long>(std::floor((zi - rc) / grid.csz));
      z_hi = static_cast<long>(std::floor((zi + rc) / grid.csz));
    } else {
      z_lo = std::max<long>(0, static_cast<long>(std::floor((zi - grid.zmin - rc) / grid.csz)));
      z_hi = std::min<long>(nz - 1, static_cast<long>(std::floor((zi - grid.zmin + rc) / grid.csz)));
    }
    long y_lo = 0, y_hi = 0;
    if (three_d) {
      y_lo = static_cast<long>(std::floor((yi - rc) / grid.csy));
      y_hi = static_cast<long>(std::floor((yi + rc) / grid.csy));
    }
    for (long cz = z_lo; cz <= z_hi; ++cz) {
      const long img_z = grid.periodic_z ? floor_div(cz, nz) : 0;
      const long czw = cz - img_z * nz;
      const double shift = static_cast<double>(img_z) * box.le_shift;
      const double oz = static_cast<double>(img_z) * box.Lz;
      const double xt = xi - shift;
      const long x_lo = static_cast<long>(std::floor((xt - rc) / grid.csx));
      const long x_hi = static_cast<long>(std::floor((xt + rc) / grid.csx));
      for (long cy = y_lo; cy <= y_hi; ++cy) {
        const long img_y = three_d ? floor_div(cy, ny) : 0;
        const long cyw = cy - img_y * ny;
        const double oy = static_cast<double>(img_y) * box.Ly;
        for (long cx = x_lo; cx <= x_hi;) {
          const long img_x = floor_div(cx, nx);
          const long cxw = cx - img_x * nx;
          // The cells cx.. of this row with the same x image.
          const long last = std::min(x_hi, (img_x + 1) * nx - 1);
          const long c = grid.index(cxw, cyw, czw);
          const std::uint32_t m0 = grid.start[c], m1 = grid.start[c + (last - cx) + 1];
          const double ox = static_cast<double>(img_x) * box.Lx;
          const FoundPair image{0, static_cast<std::int32_t>(img_x), static_cast<std::int32_t>(img_y),
                                static_cast<std::int32_t>(img_z)};
          out.make_room(m1 - m0);
          FoundPair* __restrict o = out.found.data();
          std::size_t used = out.used;
          for (std::uint32_t m = m0; m < m1; ++m) {
            const std::uint32_t j = members[m];
            const double dx = x[j] + ox + shift - xi;
            const double dy = three_d ? y[j] + oy - yi : 0.0;
            const double dz = z[j] + oz - zi;
            const double cut = ri + rf[j] + skin;
            // frozen-frozen: never a contact
            const bool keep = (j > ii) & !(wall_i & (kind[j] != Free)) & (dx * dx + dy * dy + dz * dz < cut * cut);
            o[used] = image;
            o[used].j = j;
            used += keep;
          }
          out.used = used;
          cx = last + 1;
        }
      }
    }
  }
};

// Cells of side >= the largest pair cutoff, filled; with `resort`, the
// particles are first put in cell order (stable, so ties keep their order):
// neighbours in space become neighbours in memory.
CellGrid filled_grid(ParticleState& s, const Box& box, double rc, bool resort) {
  CellGrid grid = make_grid(s, box, rc);
  std::vector<long> cell_of;
  fill_cells(grid, s, cell_of);
  if (resort) {
    s.permute(grid.members);
    fill_cells(grid, s, cell_of);
  }
  return grid;
}

// The old list's pairs by particle index, for a rebuild that does not
// re-sort: the indices are then the ones the old list was built with, and
// every pair is (i, j > i) in both lists, so pair (i, j)'s history is
// found among i's old pairs, where each thread reads it in parallel
// (collect_history, the id-keyed alternative, is a serial pass over the
// list: 15% of a 2D rebuild on one thread). A history of three zeros of
// either sign carries as +0, as collect_history leaves it.
using HistoryByIndex = PairList::PreviousPairs;

inline void carried_history(const HistoryByIndex& old, const ParticleState&, std::uint32_t i, std::uint32_t j,
                            double& hx, double& hy, double& hz) {
  if (old.offset.empty()) return;  // no list before this one
  for (std::uint32_t k = old.offset[i]; k < old.offset[i + 1]; ++k) {
    if (old.j[k] != j) continue;
    if (old.xi_x[k] != 0.0 || old.xi_y[k] != 0.0 || old.xi_z[k] != 0.0) {
      hx = old.xi_x[k];
      hy = old.xi_y[k];
      hz = old.xi_z[k];
    }
    return;
  }
}

// The history of pair (i, j) in the old list, found by the particles' ids
// and oriented from i to j (zero if the pair is new).
inline void carried_history(const HistoryById& history, const ParticleState& s, std::uint32_t i, std::uint32_t j,
                            double& hx, double& hy, double& hz) {
  const std::int64_t id_i = s.id[i], id_j = s.id[j];
  const std::int64_t lo = std::min(id_i, id_j), hi = std::max(id_i, id_j);
  const double sign = (id_i == lo) ? 1.0 : -1.0;
  for (std::uint32_t h = history.offset[lo]; h < history.offset[lo + 1]; ++h) {
    if (history.partner[h] == hi) {
      hx = sign * history.hx[h];
      hy = sign * history.hy[h];
      hz = sign * history.hz[h];
      return;
    }
  }
}

// The list in one pass over the candidates: each thread visits its own
// block of particles (a function of N and the team size only) into a buffer
// of its own, counting per particle; the CSR offsets follow from the counts;
// then each thread copies its block's pairs to their places, every pair's
// tangential history carried over from the old list (History: by index, or
// by particle id after a re-sort). The
// pairs and their order are the ones a count-then-fill pass (which visited
// every candidate twice) made.
template <class History>
void build_pairs(const CandidatePairs& candidates, const History& history, PairList& list) {
  const ParticleState& s = candidates.s;
  const std::size_t n = s.size();
  std::vector<std::uint32_t> count(n + 1, 0);
  const std::size_t previous_pairs = list.size();
  std::vector<FoundPairs> found(max_team_size());
  SpinBarrier barrier;
  run_in_team([&](const TeamMember& me) {
    const ParticleBlock pb = even_block(n, me.t, me.nt);
    FoundPairs& mine = found[me.t];
    mine.found.resize(previous_pairs / me.nt + previous_pairs / (8 * me.nt) + 64);
    for (std::size_t i = pb.begin; i < pb.end; ++i) {
      const std::size_t before = mine.used;
      candidates.visit(i, mine);
      count[i + 1] = static_cast<std::uint32_t>(mine.used - before);
    }
    barrier.wait(me.nt);
    if (me.t == 0) {
      list.offset.assign(n + 1, 0);
      for (std::size_t i = 0; i < n; ++i) list.offset[i + 1] = list.offset[i] + count[i + 1];
      const std::size_t npairs = list.offset[n];
      list.i.resize(npairs);
      list.j.resize(npairs);
      list.img_x.resize(npairs);
      list.img_y.resize(npairs);
      list.img_z.resize(npairs);
      list.xi_x.resize(npairs);
      list.xi_y.resize(npairs);
      list.xi_z.resize(npairs);
    }
    barrier.wait(me.nt);  // every thread sees the offsets
    std::uint32_t at = list.offset[pb.begin];
    std::size_t m = 0;
    for (std::size_t i = pb.begin; i < pb.end; ++i) {
      for (std::uint32_t c = 0; c < count[i + 1]; ++c, ++m, ++at) {
        const FoundPair& f = mine.found[m];
        list.i[at] = static_cast<std::uint32_t>(i);
        list.j[at] = f.j;
        list.img_x[at] = f.img_x;
        list.img_y[at] = f.img_y;
        list.img_z[at] = f.img_z;
        double hx = 0.0, hy = 0.0, hz = 0.0;
        carried_history(history, s, static_cast<std::uint32_t>(i), f.j, hx, hy, hz);
        list.xi_x[at] = hx;
        list.xi_y[at] = hy;
        list.xi_z[at] = hz;
      }
    }
  });
}

// The transpose: for each particle, the pairs in which it is j, in list order.
void transpose_for_gather(PairList& list, std::size_t n) {
  const std::size_t npairs = list.size();
  list.as_j_offset.assign(n + 1, 0);
  for (std::size_t k = 0; k < npairs; ++k) ++list.as_j_offset[list.j[k] + 1];
  for (std::size_t i = 0; i < n; ++i) list.as_j_offset[i + 1] += list.as_j_offset[i];
  list.as_j_pair.resize(npairs);
  std::vector<std::uint32_t> cursor(list.as_j_offset.begin(), list.as_j_offset.end() - 1);
  for (std::size_t k = 0; k < npairs; ++k) list.as_j_pair[cursor[list.j[k]]++] = static_cast<std::uint32_t>(k);
}

}  // namespace

void rebuild_pair_list(ParticleState& s, Box& box, PairList& list, const NeighbourSettings& ns, bool resort) {
  const double rc = 2.0 * ns.max_radius + ns.skin;
  if (resort || list.offset.size() != s.size() + 1) {
    const HistoryById history = collect_history(s, list);
    wrap_into_box(s, box);
    const CellGrid grid = filled_grid(s, box, rc, resort);
    build_pairs(CandidatePairs{s, box, grid, rc, ns.skin}, history, list);
  } else {
    // The old pairs move to the scratch, and the new list is built in the
    // arrays of the build before them.
    HistoryByIndex& old = list.previous;
    old.offset.swap(list.offset);
    old.j.swap(list.j);
    old.xi_x.swap(list.xi_x);
    old.xi_y.swap(list.xi_y);
    old.xi_z.swap(list.xi_z);
    wrap_into_box(s, box);
    const CellGrid grid = filled_grid(s, box, rc, false);
    build_pairs(CandidatePairs{s, box, grid, rc, ns.skin}, old, list);
  }
  transpose_for_gather(list, s.size());
  // Where the list was built: the rebuild criterion measures from here.
  list.x0 = s.x;
  list.y0 = s.y;
  list.z0 = s.z;
  list.le_shift0 = box.le_shift;
  find_sliding_wall(s, list);
  ++list.builds;
}

void find_sliding_wall(const ParticleState& s, PairList& list) {
  list.wall_probe = -1;
  if (list.z0.size() != s.size()) return;
  double top = 0, bottom = 0;
  std::size_t n_top = 0, n_bottom = 0;
  std::int64_t probe = -1;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s.kind[k] == TopWall) {
      if (probe < 0) probe = static_cast<std::int64_t>(k);
      top += list.z0[k];
      ++n_top;
    } else if (s.kind[k] == BottomWall) {
      bottom += list.z0[k];
      ++n_bottom;
    }
  }
  if (n_top == 0 || n_bottom == 0) return;
  const double z_top = top / static_cast<double>(n_top), z_bottom = bottom / static_cast<double>(n_bottom);
  if (!(z_top > z_bottom)) return;
  list.wall_probe = probe;
  list.wall_z_bottom = z_bottom;
  list.wall_height = z_top - z_bottom;
}

AffineShear affine_shear(const ParticleState& s, const Box& box, const PairList& list, double pending_wall_dx) {
  if (box.periodic_z) return AffineShear{(box.le_shift - list.le_shift0) / box.Lz, 0.5 * box.Lz};
  if (list.wall_probe < 0 || list.x0.size() != s.size()) return AffineShear{};
  const auto k = static_cast<std::size_t>(list.wall_probe);
  return AffineShear{((s.x[k] + pending_wall_dx) - list.x0[k]) / list.wall_height, list.wall_z_bottom};
}

bool pair_list_needs_rebuild(const ParticleState& s, const Box& box, const PairList& list,
                             const NeighbourSettings& ns) {
  if (list.x0.size() != s.size()) return true;
  const AffineShear shear = affine_shear(s, box, list, 0.0);
  const double a = shear.slope, zc = shear.centre;
  double max_d2 = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {  // serial: the step measures this in its own team loop
    const double dx = (s.x[k] - list.x0[k]) - a * (list.z0[k] - zc), dy = s.y[k] - list.y0[k];
    const double dz = s.z[k] - list.z0[k];
    max_d2 = std::max(max_d2, dx * dx + dy * dy + dz * dz);
  }
  return displacement_needs_rebuild(max_d2, a, ns);
}

bool displacement_needs_rebuild(double max_d2, double slope, const NeighbourSettings& ns) {
  const double d = std::sqrt(max_d2), a = std::fabs(slope);
  return 2.0 * d + a * (2.0 * ns.max_radius + 2.0 * d) > ns.skin;
}

}  // namespace gr::dem
