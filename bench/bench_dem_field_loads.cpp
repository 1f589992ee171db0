// Why the force passes read particles from records (dem/contact_forces.hpp,
// kParticleRecord): the contact test of a pair list, in ns per pair, with
// the particles' x, y, z, r loaded
//   BM_ContactTestGather   field by field through the pair's indices (the
//                          vectoriser's 8-lane gathers, one per field and side)
//   BM_ContactTestRecords  as one 32-byte record per particle, eight records
//                          loaded whole and transposed into columns (AVX-512;
//                          skipped on builds without it)
// on N particles in a cube with pairs (i, j), i in order and j within the
// next 150 indices (a list over a spatially sorted packing: neighbours lie
// close in memory), 2-7 pairs per particle. Both give the same answers
// (checked at the start). Range: N (2000 fits the L2 cache, 8000 does not).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace {

struct Pairs {
  std::vector<double> x, y, z, r;  // per particle, one array per field
  std::vector<double> rec;         // per particle, x y z r in one record
  std::vector<std::uint32_t> i, j;
};

const Pairs& pairs_of(std::size_t n) {
  static std::vector<std::pair<std::size_t, Pairs>> made;
  for (const auto& [m, p] : made)
    if (m == n) return p;
  Pairs p;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  p.x.resize(n), p.y.resize(n), p.z.resize(n), p.r.assign(n, 0.5);
  p.rec.resize(4 * n + 8);
  for (std::size_t k = 0; k < n; ++k) p.x[k] = u(rng), p.y[k] = u(rng), p.z[k] = u(rng);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t q = 0; q < 4; ++q) p.rec[4 * k + q] = q == 0 ? p.x[k] : q == 1 ? p.y[k] : q == 2 ? p.z[k] : p.r[k];
  for (std::size_t k = 0; k < n; ++k) {
    const int m = 2 + static_cast<int>(rng() % 6);
    for (int q = 0; q < m; ++q) {
      p.i.push_back(static_cast<std::uint32_t>(k));
      p.j.push_back(static_cast<std::uint32_t>((k + 1 + rng() % 150) % n));
    }
  }
  while (p.i.size() % 8) p.i.push_back(0), p.j.push_back(1);
  made.emplace_back(n, std::move(p));
  return made.back().second;
}

void test_gather(const Pairs& p, std::uint8_t* __restrict touching) {
  const std::uint32_t *__restrict pi = p.i.data(), *__restrict pj = p.j.data();
  const double *__restrict x = p.x.data(), *__restrict y = p.y.data(), *__restrict z = p.z.data(),
               *__restrict r = p.r.data();
  const std::size_t npairs = p.i.size();
#pragma omp simd
  for (std::size_t k = 0; k < npairs; ++k) {
    const std::uint32_t i = pi[k], j = pj[k];
    const double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i], rs = r[i] + r[j];
    touching[k] = !(dx * dx + dy * dy + dz * dz >= rs * rs);
  }
}

#if defined(__AVX512F__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // GCC 12's insertf64x4 (dem/contact_forces.cpp)
// Eight records as four columns (the transpose of dem/contact_forces.cpp, load_columns8).
inline void columns8(const double* rec, const std::uint32_t* idx, __m512d (&col)[4]) {
  auto two = [&](int q) {
    return _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_loadu_pd(rec + 4 * idx[q])),
                              _mm256_loadu_pd(rec + 4 * idx[q + 4]), 1);
  };
  const __m512d a0 = two(0), a1 = two(1), a2 = two(2), a3 = two(3);
  const __m512d e01 = _mm512_unpacklo_pd(a0, a1), o01 = _mm512_unpackhi_pd(a0, a1);
  const __m512d e23 = _mm512_unpacklo_pd(a2, a3), o23 = _mm512_unpackhi_pd(a2, a3);
  const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13), hi = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  col[0] = _mm512_permutex2var_pd(e01, lo, e23);
  col[1] = _mm512_permutex2var_pd(o01, lo, o23);
  col[2] = _mm512_permutex2var_pd(e01, hi, e23);
  col[3] = _mm512_permutex2var_pd(o01, hi, o23);
}
#pragma GCC diagnostic pop

void test_records(const Pairs& p, std::uint8_t* __restrict touching) {
  const double* rec = p.rec.data();
  for (std::size_t k = 0; k < p.i.size(); k += 8) {
    __m512d a[4], b[4];
    columns8(rec, p.i.data() + k, a);
    columns8(rec, p.j.data() + k, b);
    const __m512d dx = _mm512_sub_pd(b[0], a[0]), dy = _mm512_sub_pd(b[1], a[1]), dz = _mm512_sub_pd(b[2], a[2]);
    const __m512d rs = _mm512_add_pd(a[3], b[3]);
    const __m512d r2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
    const __mmask8 far = _mm512_cmp_pd_mask(r2, _mm512_mul_pd(rs, rs), _CMP_GE_OQ);
    _mm_storel_epi64(reinterpret_cast<__m128i*>(touching + k), _mm_maskz_set1_epi8(static_cast<__mmask16>(~far & 0xFF), 1));
  }
}
#endif

void BM_ContactTestGather(benchmark::State& state) {
  const Pairs& p = pairs_of(static_cast<std::size_t>(state.range(0)));
  std::vector<std::uint8_t> touching(p.i.size());
  for (auto _ : state) {
    test_gather(p, touching.data());
    benchmark::DoNotOptimize(touching.data());
    benchmark::ClobberMemory();
  }
  state.counters["time_per_pair"] = benchmark::Counter(static_cast<double>(p.i.size()),
                                                     benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}

void BM_ContactTestRecords(benchmark::State& state) {
#if defined(__AVX512F__)
  const Pairs& p = pairs_of(static_cast<std::size_t>(state.range(0)));
  std::vector<std::uint8_t> touching(p.i.size()), reference(p.i.size());
  test_gather(p, reference.data());
  test_records(p, touching.data());
  if (touching != reference) {
    state.SkipWithError("records and gathers disagree");
    return;
  }
  for (auto _ : state) {
    test_records(p, touching.data());
    benchmark::DoNotOptimize(touching.data());
    benchmark::ClobberMemory();
  }
  state.counters["time_per_pair"] = benchmark::Counter(static_cast<double>(p.i.size()),
                                                     benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
#else
  state.SkipWithError("built without AVX-512");
#endif
}

BENCHMARK(BM_ContactTestGather)->Arg(2000)->Arg(8000);
BENCHMARK(BM_ContactTestRecords)->Arg(2000)->Arg(8000);

}  // namespace

BENCHMARK_MAIN();
