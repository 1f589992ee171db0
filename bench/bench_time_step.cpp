// (c) A whole time step: gr::dem::Simulation::step() in steady shear
// (half kick, drift, rebuild check and, when the skin is used up, a rebuild
// with a re-sort every run.sort_every rebuilds, forces, half kick). Every
// benchmark run starts from a copy of the prepared Simulation, so 1 and 2
// threads advance the same trajectory. rebuilds_per_step tells how much of
// the step cost is amortised neighbour rebuilding.
#include <exception>

#include "dense_shear_packing.hpp"

namespace {

void BM_TimeStep(benchmark::State& state) {
  using namespace gr;
  bench::PreparedPacking* pp = nullptr;
  try {
    pp = &bench::prepared_packing({static_cast<int>(state.range(0)), static_cast<int>(state.range(1))});
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const int threads = bench::set_threads(state);
  dem::Simulation sim = *pp->sim;  // a private copy: the cached one stays as prepared
  const std::int64_t builds0 = sim.state().pairs.builds;
  try {
    for (auto _ : state) {
      sim.step();
      benchmark::ClobberMemory();
    }
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  bench::report_counters(state, sim.state().particles.size(), sim.state().pairs.size(),
                         bench::touching_pairs(sim.pair_forces()), threads);
  state.counters["rebuilds_per_step"] = benchmark::Counter(
      static_cast<double>(sim.state().pairs.builds - builds0), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_TimeStep)->Apply([](benchmark::internal::Benchmark* b) { gr::bench::packing_args(b); });

}  // namespace

BENCHMARK_MAIN();
