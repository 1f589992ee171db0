#pragma once
// How the team shares a step's work: thread t takes the fraction
// [edge(t), edge(t+1)) of the particles (or of the pair list), and the
// fractions follow the threads' measured busy times, so that a thread that
// is slower at the same work (the one whose cache lines the other reads
// across the block boundary; bench/RESULTS.md) gets less of it.
//
// Any split gives bitwise the same answer: every per-particle and per-pair
// value is computed by one thread from the same inputs whichever thread it
// is, contacts are numbered in list order, and the only results combined
// across threads are a max, integer counts and a flag (docs/dem-model.md,
// "Determinism contract"). The split is not part of the state: a restart
// starts even.
#include <cstddef>
#include <vector>

#include "dem/thread_team.hpp"

namespace gr::dem {

class WorkSplit {
 public:
  // An even split for nt threads (no change if already for nt and not fixed).
  void prepare(std::size_t nt);
  std::size_t threads() const { return edge_.size() - 1; }
  double edge(std::size_t t) const { return edge_[t]; }
  // Thread t's block of n items.
  ParticleBlock block(std::size_t n, std::size_t t) const;

  // Thread t adds its busy time (seconds) at the shares of this split; each
  // thread writes its own slot.
  void add_busy(std::size_t t, double seconds) { busy_[t].seconds += seconds; }
  // Moves the shares halfway towards equal finishing times from the busy
  // times added since the last call, then forgets them. No change while any
  // thread has no time recorded, or when the split is fixed.
  void rebalance();
  // Fixed shares (positive, one per thread; normalised): no rebalancing.
  // For tests and benchmarks.
  void fix(const std::vector<double>& shares);

 private:
  struct alignas(64) Busy {
    double seconds = 0;
  };
  std::vector<double> edge_{0.0, 1.0};
  std::vector<Busy> busy_{1};
  bool fixed_ = false;
};

}  // namespace gr::dem
