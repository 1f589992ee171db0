#pragma once
// Shared set-up of the DEM benchmarks: dense, sheared, wall-free packings
// (Lees-Edwards) of 2000 or 8000 particles in 2D or 3D, prepared once per
// configuration and process and kept in a static map.
//
// Preparation = Simulation construction (insertion of shrunken particles) +
// the compaction phase (compaction_time = 20 t0: the particles grow to full
// size, then settle) + kProductionSteps steps of shear at shear_rate 0.1.
// It is not timed, and runs with GR_BENCH_PREP_THREADS OpenMP threads (default
// 1: on a shared 2-core machine a second thread that gets descheduled stalls
// every parallel region, which can make 2 threads many times slower than 1).
// Each benchmark then sets its own thread count with omp_set_num_threads.
//
// Reported per benchmark (all as state.counters, so they reach the JSON):
//   ns_per_particle_step  wall-clock ns per (particle x call of the kernel)
//   pairs_per_particle    Verlet pairs (within r_i + r_j + skin) / particle
//   contacts_per_particle touching pairs x 2 / particle (coordination number)
//   threads               OpenMP threads the kernel ran with
#include <benchmark/benchmark.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>

#include "common/ini_file.hpp"
#include "dem/case_config.hpp"
#include "dem/contact_forces.hpp"
#include "dem/pair_list.hpp"
#include "dem/simulation.hpp"

namespace gr::bench {

inline constexpr std::int64_t kProductionSteps = 300;
inline constexpr std::uint64_t kSeed = 1;
inline constexpr double kShearRate = 0.1;
inline constexpr double kCompactionTime = 20;  // t0

struct PackingKey {
  int dim = 3;
  int n = 0;
  auto operator<=>(const PackingKey&) const = default;
};

struct PreparedPacking {
  dem::DemConfig config;
  std::unique_ptr<dem::Simulation> sim;  // at the end of the preparation; never advanced afterwards
  dem::ContactParams law;                // as Simulation builds it
  dem::NeighbourSettings neighbour;      // as Simulation builds it
  double prepare_seconds = 0;
};

// Periodic side of a square (2D) or cubic (3D) box holding n particles of the
// default size distribution (diameters uniform in [0.8, 1.2]) at solid
// fraction phi. Lz then follows from the same volume in the library, so the box
// is only roughly square/cubic (the realised sizes differ from the mean).
inline double box_side(int dim, int n, double phi) {
  const double lo = 0.8, hi = 1.2, pi = std::numbers::pi;
  if (dim == 3) {
    const double mean_d3 = (std::pow(hi, 4) - std::pow(lo, 4)) / (4.0 * (hi - lo));
    return std::cbrt(n * pi / 6.0 * mean_d3 / phi);
  }
  const double mean_d2 = (std::pow(hi, 3) - std::pow(lo, 3)) / (3.0 * (hi - lo));
  return std::sqrt(n * pi / 4.0 * mean_d2 / phi);
}

inline std::string case_text(const PackingKey& key) {
  const double phi = key.dim == 3 ? 0.6 : 0.8;
  const double L = std::round(10.0 * box_side(key.dim, key.n, phi)) / 10.0;
  std::ostringstream t;
  t << "[system]\n"
    << "dimension = " << key.dim << "\n"
    << "geometry = lees_edwards\n"
    << "n_particles = " << key.n << "\n"
    << "Lx = " << L << "\n";
  if (key.dim == 3) t << "Ly = " << L << "\n";
  t << "packing_fraction = " << phi << "\n"
    << "[contact]\n"
    << "kappa = 1e4\n"
    << "mu_p = 0.4\n"
    // At phi = 0.6 the 3D packing is above frictional jamming: under shear at
    // fixed volume the largest overlap sits near 0.04-0.06 d (kappa = 1e4),
    // which trips the default guard of 0.05 d within a few hundred steps. The
    // guard only stops runs; raising it changes no force.
    << "overlap_limit = 0.1\n"
    << "[load]\n"
    << "shear_rate = " << kShearRate << "\n"
    << "[prepare]\n"
    // RSA of the shrunken particles: 0.3 (the default) fails in 3D at these
    // sizes (a large sphere finds no hole in 2000 attempts near 0.27).
    << "insertion_packing = " << (key.dim == 3 ? 0.25 : 0.3) << "\n"
    << "compaction_time = " << kCompactionTime << "\n"
    << "[run]\n"
    // Production long enough never to reach Phase::Done inside a benchmark.
    << "delta_n = 1000\n"
    << "n_out = 1000000000\n";
  return t.str();
}

inline int prep_threads() {
  const char* e = std::getenv("GR_BENCH_PREP_THREADS");
  const int t = e ? std::atoi(e) : 1;
  return t > 0 ? t : 1;
}

inline std::size_t touching_pairs(const dem::PairForces& pf) {
  std::size_t c = 0;
  for (auto t : pf.touching) c += t;
  return c;
}

inline PreparedPacking& prepared_packing(const PackingKey& key) {
  static std::map<PackingKey, PreparedPacking> cache;
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;

  const auto t0 = std::chrono::steady_clock::now();
  omp_set_num_threads(prep_threads());
  PreparedPacking p;
  p.config = dem::load_case(parse_ini_text(case_text(key), "bench.ini"), {}).config;
  const dem::DemConfig& c = p.config;
  p.law = dem::contact_params(c);
  p.neighbour = dem::NeighbourSettings{c.skin, 0.5 * (1.0 + c.polydispersity)};
  p.sim = std::make_unique<dem::Simulation>(c, kSeed);
  dem::Simulation& sim = *p.sim;
  while (sim.state().phase == dem::Phase::Compaction) sim.step();
  for (std::int64_t k = 0; k < kProductionSteps; ++k) sim.step();
  p.prepare_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const auto& s = sim.state();
  const double np = static_cast<double>(s.particles.size());
  std::fprintf(stderr,
               "# prepared dim=%d n=%d (%d threads): box %.1f x %.1f x %.2f, %lld steps (dt = %.3g), %.1f s; "
               "pairs/particle %.2f, contacts/particle %.2f, max overlap %.4f d\n",
               key.dim, key.n, prep_threads(), s.box.Lx, s.box.Ly, s.box.Lz, static_cast<long long>(s.step), c.dt,
               p.prepare_seconds, static_cast<double>(s.pairs.size()) / np,
               2.0 * static_cast<double>(touching_pairs(sim.pair_forces())) / np, sim.last_max_overlap());
  return cache.emplace(key, std::move(p)).first->second;
}

// Counters common to every benchmark. calls_per_iteration: kernel calls per
// benchmark iteration (1 everywhere here).
inline void report_counters(benchmark::State& state, std::size_t n_particles, std::size_t n_pairs,
                            std::size_t n_touching, int threads) {
  using benchmark::Counter;
  const double n = static_cast<double>(n_particles);
  // value n*1e-9, times iterations, divided by seconds, inverted: ns per particle-step.
  // Rates use real (wall-clock) time because every benchmark is UseRealTime().
  state.counters["ns_per_particle_step"] =
      Counter(n * 1e-9, Counter::kIsIterationInvariantRate | Counter::kInvert);
  state.counters["pairs_per_particle"] = Counter(static_cast<double>(n_pairs) / n);
  state.counters["contacts_per_particle"] = Counter(2.0 * static_cast<double>(n_touching) / n);
  state.counters["threads"] = Counter(threads);
}

// Arguments dim x n x threads (plus the extra ones), in a readable order.
inline void packing_args(benchmark::internal::Benchmark* b, bool with_resort = false) {
  if (with_resort) {
    b->ArgNames({"dim", "n", "threads", "resort"});
  } else {
    b->ArgNames({"dim", "n", "threads"});
  }
  for (int dim : {2, 3}) {
    for (int n : {2000, 8000}) {
      for (int resort : {0, 1}) {
        if (!with_resort && resort == 1) continue;
        for (int threads : {1, 2}) {
          if (with_resort) {
            b->Args({dim, n, threads, resort});
          } else {
            b->Args({dim, n, threads});
          }
        }
      }
    }
  }
  b->UseRealTime();  // OpenMP: CPU time would add up the threads
  b->Unit(benchmark::kMicrosecond);
}

// Sets the kernel's thread count from the "threads" argument and returns it.
inline int set_threads(const benchmark::State& state) {
  const int t = static_cast<int>(state.range(2));
  omp_set_num_threads(t);
  return t;
}

}  // namespace gr::bench
