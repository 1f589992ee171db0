// (a) The force loop alone: gr::dem::compute_contact_forces on a fixed state
// (positions and velocities do not move; each call still advances the
// tangential histories by dt, as in a real step).
#include <exception>

#include "dense_shear_packing.hpp"

namespace {

void BM_ForceLoop(benchmark::State& state) {
  using namespace gr;
  bench::PreparedPacking* pp = nullptr;
  try {
    pp = &bench::prepared_packing({static_cast<int>(state.range(0)), static_cast<int>(state.range(1))});
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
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
BENCHMARK(BM_ForceLoop)->Apply([](benchmark::internal::Benchmark* b) { gr::bench::packing_args(b); });

}  // namespace

BENCHMARK_MAIN();
