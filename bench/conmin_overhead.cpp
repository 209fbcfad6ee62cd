// The CONMIN port's own cost per iteration on a 100-variable constrained quadratic with analytic
// gradients (NFDG = 1), so that almost all the time is the optimizer: direction finding (CNMN05/
// CNMN08 with the active constraints and bounds), line search and bookkeeping.
//
//   f = sum_i (i+1) (x_i - 1)^2,  g1 = (sum_i x_i - 40)/40 <= 0,  g2 = (sum_i x_i^2 - 30)/30 <= 0,
//   -10 <= x_i <= 10, x0 = 0.2.
#include <benchmark/benchmark.h>

#include <cmath>
#include <conmin/conmin.hpp>
#include <span>

namespace {

constexpr int kVariables = 100;

conmin::Problem constrained_quadratic() {
  conmin::Problem p;
  p.ndv = kVariables;
  p.ncon = 2;
  p.lower.assign(kVariables, -10.0);
  p.upper.assign(kVariables, 10.0);
  p.values = [](std::span<const double> x, double& f, std::span<double> g) {
    double sum = 0, sum2 = 0;
    f = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double d = x[i] - 1.0;
      f += static_cast<double>(i + 1) * d * d;
      sum += x[i];
      sum2 += x[i] * x[i];
    }
    g[0] = (sum - 40.0) / 40.0;
    g[1] = (sum2 - 30.0) / 30.0;
  };
  p.gradient = [](std::span<const double> x, std::span<double> df, std::span<double> dg,
                  std::span<const int>) {
    const std::size_t n = x.size();
    for (std::size_t i = 0; i < n; ++i) {
      df[i] = 2.0 * static_cast<double>(i + 1) * (x[i] - 1.0);
      dg[i] = 1.0 / 40.0;
      dg[n + i] = 2.0 * x[i] / 30.0;
    }
  };
  return p;
}

void BM_ConminOverheadPerIteration(benchmark::State& state) {
  const auto problem = constrained_quadratic();
  conmin::MinimizeSettings settings;
  settings.options.nfdg = 1;
  settings.options.itmax = 100;
  settings.options.delfun = 1e-8;  // tight tolerances: 38 iterations, 100 calls per run
  settings.options.dabfun = 1e-8;
  long iterations = 0;
  long evaluations = 0;
  for (auto _ : state) {
    const auto summary = conmin::minimize(problem, std::vector<double>(kVariables, 0.2), settings);
    iterations += summary.iterations;
    evaluations += summary.objective_calls;
    benchmark::DoNotOptimize(summary.obj);
  }
  state.counters["iterations_per_run"] =
      static_cast<double>(iterations) / static_cast<double>(state.iterations());
  state.counters["calls_per_run"] =
      static_cast<double>(evaluations) / static_cast<double>(state.iterations());
  state.counters["time_per_iteration"] = benchmark::Counter(
      static_cast<double>(iterations), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ConminOverheadPerIteration)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
