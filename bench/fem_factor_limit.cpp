// How close the plate factorization is to what the core can do: its flop count against the
// core's practical limit (the figures: docs/performance.md).
//   FemBandCholesky/r/c  LAPACK dpbtrf alone on a band matrix of the size the blade mesh gives
//                      (19 r x 4 r elements: the equations and half-bandwidth of PlateModel; c = 1
//                      with the element centre nodes condensed), with its exact flop count; compare
//                      with FemBuildModel/r of bench_fem_solve, which adds the assembly.
//   DgemmPeak          a 256 x 256 x 256 dgemm from the same OpenBLAS on one thread: the practical
//                      peak of a core for dense double arithmetic.
// The counter GFlops of each is its flops over its CPU time; their ratio is how much of the core's
// peak the banded Cholesky reaches.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "blade_plate.hpp"

extern "C" {
void dpbtrf_(const char* uplo, const int* n, const int* kd, double* ab, const int* ldab, int* info,
             std::size_t uplo_len);
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k, const double* alpha,
            const double* a, const int* lda, const double* b, const int* ldb, const double* beta, double* c,
            const int* ldc, std::size_t transa_len, std::size_t transb_len);
}

namespace {

// The equations and half-bandwidth of the blade plate of bench_fem_solve at refinement r (clamped
// root), condensed or not. Building it also sets OpenBLAS to one thread per call (fem).
std::pair<int, int> blade_band(int refine, bool condensed = false) {
  fem::PlateSettings s;
  if (condensed) s.solver = fem::PlateSettings::Solver::banded_condensed;
  const fem::PlateModel m(fem_bench::blade(refine), fem_bench::kCarbon, fem_bench::kLayup, fem::Boundary::clamped_root, s);
  return {m.num_equations(), m.bandwidth()};
}

// dpbtrf's floating-point operations: column j has m = min(kd, n - 1 - j) entries below the
// diagonal: one square root, m divisions and the rank-1 update of the m x m lower triangle
// (m (m + 1) / 2 multiply-add pairs).
double band_cholesky_flops(int n, int kd) {
  double flops = 0;
  for (int j = 0; j < n; ++j) {
    const double m = std::min(kd, n - 1 - j);
    flops += 1 + m + m * (m + 1);
  }
  return flops;
}

// A symmetric, diagonally dominant band matrix (lower storage, LAPACK's AB(kd+1, n)).
std::vector<double> spd_band(int n, int kd) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> off(-1.0, 1.0);
  const int ld = kd + 1;
  std::vector<double> ab(static_cast<std::size_t>(ld) * static_cast<std::size_t>(n), 0.0);
  for (int j = 0; j < n; ++j) {
    ab[static_cast<std::size_t>(j) * ld] = 2.0 * kd + 1.0;
    for (int i = 1; i <= kd && j + i < n; ++i) ab[static_cast<std::size_t>(j) * ld + static_cast<std::size_t>(i)] = off(rng);
  }
  return ab;
}

void FemBandCholesky(benchmark::State& state) {
  const auto [n, kd] = blade_band(static_cast<int>(state.range(0)), state.range(1) == 1);
  const std::vector<double> matrix = spd_band(n, kd);
  std::vector<double> ab(matrix.size());
  const int ldab = kd + 1;
  for (auto _ : state) {
    std::memcpy(ab.data(), matrix.data(), matrix.size() * sizeof(double));  // about 1 % of the time
    int info = 0;
    dpbtrf_("L", &n, &kd, ab.data(), &ldab, &info, 1);
    if (info != 0) state.SkipWithError("dpbtrf failed");
    benchmark::DoNotOptimize(ab.data());
  }
  state.counters["equations"] = n;
  state.counters["half_band"] = kd;
  state.counters["GFlops"] = benchmark::Counter(band_cholesky_flops(n, kd) * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

void DgemmPeak(benchmark::State& state) {
  (void)blade_band(1);  // one OpenBLAS thread, as fem runs it
  const int n = 256;
  std::vector<double> a(static_cast<std::size_t>(n) * n, 0.5), b(a.size(), 0.25), c(a.size(), 0.0);
  const double one = 1.0, zero = 0.0;
  for (auto _ : state) {
    dgemm_("N", "N", &n, &n, &n, &one, a.data(), &n, b.data(), &n, &zero, c.data(), &n, 1, 1);
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["GFlops"] = benchmark::Counter(2.0 * n * n * n * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(FemBandCholesky)->ArgsProduct({{1, 2, 4}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(DgemmPeak)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
