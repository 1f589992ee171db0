// How far apart the machine's first two cores are: the round trip of one
// cache line bounced between two threads (each waits for the other's write,
// then writes), in ns, the median of 5 rounds of 100000 round trips.
// A two-thread dem-run moves its boundary particles' cache lines between
// the cores every step, so its speed-up over one thread follows this number:
// on the 2-vCPU guest of bench/RESULTS.md ("a host whose two cores are not
// always close") it was 410-530 ns while two threads gave 1.1-1.6x. Print it
// beside any two-thread timing (bench/vs_lammps.sh does). The threads are not
// pinned: the operating system places them, as it places dem-run's.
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

}  // namespace

int main() {
  std::vector<double> t;
  for (int r = 0; r < 5; ++r) t.push_back(round_trip_ns(100000));
  std::sort(t.begin(), t.end());
  std::printf("core-to-core cache-line round trip: %.0f ns (median of 5; range %.0f-%.0f)\n", t[2], t.front(),
              t.back());
  return 0;
}
