#pragma once
// The thread team a step runs on (run_in_team below): which member the
// calling thread is, and the contiguous block of items each member owns. Its
// size is OpenMP's thread count (omp_get_max_threads(): dem-run --threads,
// OMP_NUM_THREADS); one member when built without OpenMP. Blocks depend only
// on (n, t, nt), so loops that split their work with them in one region give
// each item to the same thread every time, and need no barrier between them
// when they touch only their own items.
#include <atomic>
#include <cstddef>
#include <functional>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace gr::dem {

struct TeamMember {
  std::size_t t = 0;   // this thread's number in the team
  std::size_t nt = 1;  // threads in the team
};

// Upper bound on the size of the next parallel region's team.
inline std::size_t max_team_size() {
#ifdef _OPENMP
  return static_cast<std::size_t>(omp_get_max_threads());
#else
  return 1;
#endif
}

struct ParticleBlock {
  std::size_t begin = 0, end = 0;  // [begin, end)
};

// Member t's share of n items split evenly.
inline ParticleBlock even_block(std::size_t n, std::size_t t, std::size_t nt) {
  return ParticleBlock{n * t / nt, n * (t + 1) / nt};
}

// A barrier for the team of one parallel region that spins for a while
// before it sleeps. A time step at N = 2000 is ~70-140 us of work with about
// five barriers; an OpenMP barrier under OMP_WAIT_POLICY=passive (what the
// test scripts and the SLURM profile set) sleeps in the kernel at once, and a
// futex wake-up on a virtual machine costs tens of microseconds, so the
// barriers cost more than the halved work (bench/RESULTS.md). This one spins
// about as long as a step's phase takes, then waits on the atomic (a futex),
// so an oversubscribed machine still gets the core back. Same memory effects
// as a barrier: everything a thread wrote before wait() is visible to every
// thread after it (release/acquire on the generation). One object per team;
// every member calls wait(nt) the same number of times.
class SpinBarrier {
 public:
  SpinBarrier() = default;
  // Between parallel regions no thread waits, so a copy is a fresh barrier
  // (lets the owner of one, Simulation, be copied).
  SpinBarrier(const SpinBarrier&) {}
  SpinBarrier& operator=(const SpinBarrier&) { return *this; }

  void wait(std::size_t nt) {
    if (nt <= 1) return;
    const unsigned gen = generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == nt) {
      arrived_.store(0, std::memory_order_relaxed);
      generation_.fetch_add(1, std::memory_order_release);
      generation_.notify_all();
      return;
    }
    for (int i = 0; i < kSpins; ++i) {
      if (generation_.load(std::memory_order_acquire) != gen) return;
      pause();
    }
    while (generation_.load(std::memory_order_acquire) == gen) generation_.wait(gen, std::memory_order_acquire);
  }

 private:
  static constexpr int kSpins = 4000;  // ~50-200 us of pause instructions
  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  alignas(64) std::atomic<unsigned> arrived_{0};
  alignas(64) std::atomic<unsigned> generation_{0};
};

// Runs job(member) on every member of the process's thread team (the
// calling thread is member 0) and returns when all have finished: a
// parallel region without OpenMP's fork and join. The team is made once,
// with max_team_size() threads, and kept; between regions its workers wait
// on a SpinBarrier (a bounded spin, then a sleep), so a region that follows
// another within ~100 us starts without a kernel wake-up. Under
// OMP_WAIT_POLICY=passive every OpenMP region start and end was a futex
// sleep and wake-up of tens of microseconds on this KVM guest, as much as a
// 2000-particle step's work (bench/RESULTS.md). A region opened inside a
// region runs on its caller alone (as OpenMP without nesting); regions
// opened from two threads at once take turns. The job must not throw.
void run_in_team(const std::function<void(const TeamMember&)>& job);

}  // namespace gr::dem
