// (b) The neighbour rebuild alone: gr::dem::rebuild_pair_list on a fixed
// state, without (resort:0) and with (resort:1) the spatial re-sort of the
// particle arrays. Each call does the full work of a rebuild in a run:
// history collection by id, wrapping, cell binning, (sort,) candidate count
// and fill with history transfer, transpose, reference positions.
#include <exception>

#include "dense_shear_packing.hpp"

namespace {

void BM_NeighbourRebuild(benchmark::State& state) {
  using namespace gr;
  bench::PreparedPacking* pp = nullptr;
  try {
    pp = &bench::prepared_packing({static_cast<int>(state.range(0)), static_cast<int>(state.range(1))});
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const int threads = bench::set_threads(state);
  const bool resort = state.range(3) != 0;
  dem::SimulationState s = pp->sim->state();  // a private copy: the cached one stays as prepared
  for (auto _ : state) {
    dem::rebuild_pair_list(s.particles, s.box, s.pairs, pp->neighbour, resort);
    benchmark::DoNotOptimize(s.pairs.j.data());
    benchmark::ClobberMemory();
  }
  // Touching pairs of the prepared state (the rebuild keeps the same pairs).
  bench::report_counters(state, s.particles.size(), s.pairs.size(), bench::touching_pairs(pp->sim->pair_forces()),
                         threads);
}
BENCHMARK(BM_NeighbourRebuild)->Apply([](benchmark::internal::Benchmark* b) { gr::bench::packing_args(b, true); });

}  // namespace

BENCHMARK_MAIN();
