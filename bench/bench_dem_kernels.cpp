// The DEM kernels on dense sheared Lees-Edwards packings (2D/3D, 2000/8000
// particles, 1/2 OpenMP threads), in ns per particle-step:
//   BM_ForceLoop         (a) gr::dem::compute_contact_forces on a fixed state
//                            (positions and velocities stay put; each call
//                            still advances the tangential histories by dt)
//   BM_NeighbourRebuild  (b) gr::dem::rebuild_pair_list on a fixed state,
//                            without (resort:0) and with (resort:1) the
//                            spatial re-sort of the particle arrays
//   BM_TimeStep          (c) gr::dem::Simulation::step() in steady shear
// One program, so that each packing is prepared once for all three kernels
// (dense_shear_packing.hpp); --benchmark_filter=BM_ForceLoop etc. runs one
// kernel and prepares only the packings it needs.
#include <exception>

#include "dense_shear_packing.hpp"

namespace {

using namespace gr;

bench::PreparedPacking* packing_or_skip(benchmark::State& state) {
  try {
    return &bench::prepared_packing({static_cast<int>(state.range(0)), static_cast<int>(state.range(1))});
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return nullptr;
  }
}

void BM_ForceLoop(benchmark::State& state) {
  bench::PreparedPacking* pp = packing_or_skip(state);
  if (!pp) return;
  const int threads = bench::set_threads(state);
  dem::SimulationState s = pp->sim->state();  // a private copy: the cached one stays as prepared
  dem::PairForces out;
  const double dt = pp->config.dt;
  for (auto _ : state) {
    const dem::ContactSummary cs = dem::compute_contact_forces(s.particles, s.box, s.pairs, pp->law, dt, out);
    benchmark::DoNotOptimize(cs);
    benchmark::ClobberMemory();
  }
  bench::report_counters(state, s.particles.size(), s.pairs.size(), bench::touching_pairs(out), threads);
}
BENCHMARK(BM_ForceLoop)->Apply([](benchmark::internal::Benchmark* b) { bench::packing_args(b); });

// Each call does the whole work of a rebuild in a run: history collection by
// id, wrapping into the box, cell binning, (re-sort and re-binning,) candidate
// count and fill with history transfer, transpose, reference positions. The
// state does not move, so the list (and its histories) stay the same.
void BM_NeighbourRebuild(benchmark::State& state) {
  bench::PreparedPacking* pp = packing_or_skip(state);
  if (!pp) return;
  const int threads = bench::set_threads(state);
  const bool resort = state.range(3) != 0;
  dem::SimulationState s = pp->sim->state();
  for (auto _ : state) {
    dem::rebuild_pair_list(s.particles, s.box, s.pairs, pp->neighbour, resort);
    benchmark::DoNotOptimize(s.pairs.j.data());
    benchmark::ClobberMemory();
  }
  // Touching pairs: those of the prepared state (the rebuild keeps its pairs).
  bench::report_counters(state, s.particles.size(), s.pairs.size(),
                         bench::touching_pairs(pp->sim->pair_forces()), threads);
}
BENCHMARK(BM_NeighbourRebuild)->Apply([](benchmark::internal::Benchmark* b) { bench::packing_args(b, true); });

// Half kick, drift, rebuild check and (when the skin is used up) a rebuild,
// with a re-sort every run.sort_every rebuilds, forces, half kick. Each
// benchmark run starts from a copy of the prepared Simulation, so 1 and 2
// threads advance the same trajectory; rebuilds_per_step says how much of the
// step is amortised neighbour rebuilding.
void BM_TimeStep(benchmark::State& state) {
  bench::PreparedPacking* pp = packing_or_skip(state);
  if (!pp) return;
  const int threads = bench::set_threads(state);
  dem::Simulation sim = *pp->sim;
  const std::int64_t builds0 = sim.state().pairs.builds;
  try {
    for (auto _ : state) {
      sim.step();
      benchmark::ClobberMemory();
    }
  } catch (const std::exception& e) {  // InstabilityError
    state.SkipWithError(e.what());
    return;
  }
  bench::report_counters(state, sim.state().particles.size(), sim.state().pairs.size(),
                         bench::touching_pairs(sim.pair_forces()), threads);
  state.counters["rebuilds_per_step"] = benchmark::Counter(
      static_cast<double>(sim.state().pairs.builds - builds0), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_TimeStep)->Apply([](benchmark::internal::Benchmark* b) { bench::packing_args(b); });

}  // namespace

BENCHMARK_MAIN();
