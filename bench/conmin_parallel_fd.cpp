// Parallel finite differences (MinimizeSettings::fd_threads) on an analysis that costs about
// 1 ms: the NDV perturbed points of one CNMN01 gradient are evaluated concurrently. The call
// sequence is bit-identical to the serial run (tests/conmin/api_test.cpp); this measures the
// wall-clock speed-up for a smooth 8-variable constrained function whose evaluation costs 1 ms,
// either CPU-bound (a busy loop: the speed-up is limited by the free cores) or latency-bound (a
// sleep). Of the 55 calls of a run, 40 are finite-difference points (5 gradients x 8), so the
// ideal speed-up with 8 threads is 55/20 = 2.75.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <conmin/conmin.hpp>
#include <span>
#include <thread>

namespace {

constexpr int kVariables = 8;

/// How the 1 ms analysis spends its time: computing (busy loop on a core) or waiting (sleep, as
/// for an external analysis program or a remote service).
enum class Cost { cpu, latency };

void wait_one_millisecond() { std::this_thread::sleep_for(std::chrono::microseconds(1000)); }

void burn_one_millisecond() {
  const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(1000);
  volatile double sink = 0;
  while (std::chrono::steady_clock::now() < until) sink = sink + 1.0;
}

conmin::Problem slow_problem(Cost cost) {
  conmin::Problem p;
  p.ndv = kVariables;
  p.ncon = 1;
  p.lower.assign(kVariables, -5.0);
  p.upper.assign(kVariables, 5.0);
  p.values = [cost](std::span<const double> x, double& f, std::span<double> g) {
    if (cost == Cost::cpu) {
      burn_one_millisecond();
    } else {
      wait_one_millisecond();
    }
    f = 0;
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      f += (x[i] - 0.1 * static_cast<double>(i)) * (x[i] - 0.1 * static_cast<double>(i)) +
           0.1 * std::sin(x[i]);
      s += x[i] * x[i];
    }
    g[0] = s / 4.0 - 1.0;
  };
  return p;
}

void run_fd_benchmark(benchmark::State& state, Cost cost) {
  const auto problem = slow_problem(cost);
  conmin::MinimizeSettings settings;
  settings.options.nfdg = 0;
  settings.options.itmax = 6;
  settings.fd_threads = static_cast<int>(state.range(0));
  int calls = 0;
  for (auto _ : state) {
    const auto summary = conmin::minimize(problem, std::vector<double>(kVariables, 1.0), settings);
    calls = summary.objective_calls;
    benchmark::DoNotOptimize(summary.obj);
  }
  state.counters["calls_per_run"] = calls;
}
void BM_FiniteDifferenceCpuBound(benchmark::State& state) { run_fd_benchmark(state, Cost::cpu); }
void BM_FiniteDifferenceLatencyBound(benchmark::State& state) {
  run_fd_benchmark(state, Cost::latency);
}
BENCHMARK(BM_FiniteDifferenceCpuBound)
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Arg(8)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
BENCHMARK(BM_FiniteDifferenceLatencyBound)
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Arg(8)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
