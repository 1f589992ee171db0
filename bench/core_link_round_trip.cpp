// How far apart the machine's first two cores are: the round trip of one
// cache line bounced between two threads (each waits for the other's write,
// then writes), in ns, the median of 5 rounds of 100000 round trips.
// A two-thread dem-run moves its boundary particles' cache lines between
// the cores every step, so its speed-up over one thread follows this number:
// on the 2-vCPU guest of bench/RESULTS.md ("a host whose two cores are not
// always close") it was 410-530 ns while two threads gave 1.1-1.6x. Print it
// beside any two-thread timing (bench/vs_lammps.sh does). The threads are not
// pinned: the operating system places them, as it places dem-run's.
//
// Two more lines say whether a two-thread loss is the cores' or the
// program's: how long one thread's private work takes while the other
// thread does the same on its own data (1.00: the cores do not slow each
// other; barrier between iterations as in a time step), and what it costs
// to hand 200 cache lines written by one thread to the other and back
// through two barriers (about a 2D N = 2000 step's boundary particles).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

namespace {

double round_trip_ns(int n) {
  alignas(64) static std::atomic<long> line{0};
  line.store(0);
  std::thread other([n] {
    for (long i = 0; i < n; ++i) {
      while (line.load(std::memory_order_acquire) != 2 * i + 1) {
      }
      line.store(2 * i + 2, std::memory_order_release);
    }
  });
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < n; ++i) {
    line.store(2 * i + 1, std::memory_order_release);
    while (line.load(std::memory_order_acquire) != 2 * i + 2) {
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  other.join();
  return s / n * 1e9;
}

// A barrier of two threads that spins (as dem-run's does while a step runs).
class TwoThreadBarrier {
 public:
  void wait() {
    const unsigned g = generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) == 1) {
      arrived_.store(0, std::memory_order_relaxed);
      generation_.fetch_add(1, std::memory_order_release);
      return;
    }
    while (generation_.load(std::memory_order_acquire) == g) {
    }
  }

 private:
  alignas(64) std::atomic<unsigned> arrived_{0};
  alignas(64) std::atomic<unsigned> generation_{0};
};

// Seconds per iteration of a streaming update of 96 KB of private data (one
// thread's particle arrays at N = 1000), on one thread or on each of two
// (with a barrier after every iteration).
double private_work_seconds(int threads, int iterations) {
  TwoThreadBarrier barrier;
  std::vector<double> seconds(2 * 8);
  auto work = [&](int t) {
    std::vector<double> a(12000, 1.0), b(12000, 0.5);
    double busy = 0;
    for (int it = 0; it < iterations; ++it) {
      const auto t0 = std::chrono::steady_clock::now();
      for (int rep = 0; rep < 4; ++rep)
        for (std::size_t k = 0; k < a.size(); ++k) a[k] = a[k] * 0.999999 + b[k] * 1e-6;
      busy += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (threads == 2) barrier.wait();
    }
    seconds[8 * t] = busy / iterations + 0.0 * a[7];
  };
  std::thread other;
  if (threads == 2) other = std::thread(work, 1);
  work(0);
  if (threads == 2) other.join();
  return threads == 2 ? std::max(seconds[0], seconds[8]) : seconds[0];
}

// Seconds per hand-over of `lines` cache lines: one thread writes them, a
// barrier, the other reads them, a barrier (the two barriers alone are
// measured with lines = 0).
double hand_over_seconds(std::size_t lines, int iterations) {
  TwoThreadBarrier barrier;
  std::vector<double> buf(8 * lines + 8, 0.0);
  double sink = 0;
  std::thread reader([&] {
    for (int it = 0; it < iterations; ++it) {
      barrier.wait();
      double s = 0;
      for (std::size_t l = 0; l < lines; ++l) s += buf[8 * l];
      sink += s;
      barrier.wait();
    }
  });
  const auto t0 = std::chrono::steady_clock::now();
  for (int it = 0; it < iterations; ++it) {
    for (std::size_t l = 0; l < lines; ++l) buf[8 * l] = it + static_cast<double>(l);
    barrier.wait();
    barrier.wait();
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  reader.join();
  return s / iterations + 0.0 * sink;
}

}  // namespace

int main() {
  std::vector<double> t;
  for (int r = 0; r < 5; ++r) t.push_back(round_trip_ns(100000));
  std::sort(t.begin(), t.end());
  std::printf("core-to-core cache-line round trip: %.0f ns (median of 5; range %.0f-%.0f)\n", t[2], t.front(),
              t.back());
  const double one = private_work_seconds(1, 20000), two = private_work_seconds(2, 20000);
  std::printf("private work per thread, two threads against one: %.2f (%.1f us against %.1f us per iteration)\n",
              two / one, 1e6 * two, 1e6 * one);
  const double bare = hand_over_seconds(0, 20000), moved = hand_over_seconds(200, 20000);
  std::printf("two barriers: %.2f us; handing 200 written cache lines to the other core adds %.2f us\n", 1e6 * bare,
              1e6 * (moved - bare));
  return 0;
}
