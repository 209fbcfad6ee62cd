// The CONMIN port's reverse-communication loop on two constrained problems large enough that
// the optimizer's own work dominates (bench/conmin_large_problems.hpp): 100 variables with 50
// linear constraints (CNMN05's B = -A'A and CNMN08's pivoting on up to 51 rows), and 20
// variables with 10 quadratic constraints (per-request overhead). The counters give the
// iterations and requests of one run (35 / 100 and 14 / 43: the same as the legacy Fortran
// CONMIN's call sequence on the same problems, see docs/performance.md).
//
// `--once=linear` or `--once=quadratic` (`--once=quadratic-copying` for the copying answers)
// runs one optimization outside the benchmark library, in the function `conmin_bench_run_once`,
// so that an instruction counter sees exactly one run (`--warm` runs one uncounted optimization
// first, so that the count leaves out what a process pays once: lazy symbol binding and the
// set-up of malloc):
//   valgrind --tool=callgrind --toggle-collect=conmin_bench_run_once
//            bench_conmin_reverse_loop --once=quadratic
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string_view>

#include "conmin_large_problems.hpp"

namespace {

auto ignore = [](conmin::Request, const conmin::Solver&) {};

void run(benchmark::State& state, const conmin_bench::LargeProblem& problem,
         bool copying = false) {
  const auto options = conmin_bench::benchmark_options();
  conmin_bench::RunResult r;
  for (auto _ : state) {
    r = copying ? conmin_bench::run_reverse_loop_copying(problem, options, ignore)
                : conmin_bench::run_reverse_loop(problem, options, ignore);
    benchmark::DoNotOptimize(r.obj);
  }
  state.counters["iterations_per_run"] = r.iterations;
  state.counters["requests_per_run"] = r.requests;
}

void BM_Linear100Variables50Constraints(benchmark::State& state) {
  run(state, conmin_bench::linear_problem());
}
BENCHMARK(BM_Linear100Variables50Constraints)->Unit(benchmark::kMicrosecond);

void BM_Quadratic20Variables10Constraints(benchmark::State& state) {
  run(state, conmin_bench::quadratic_problem());
}
BENCHMARK(BM_Quadratic20Variables10Constraints)->Unit(benchmark::kMicrosecond);

// The same run answered through set_values(obj, g) / set_gradient(df, dg) (copies).
void BM_Quadratic20Variables10ConstraintsCopying(benchmark::State& state) {
  run(state, conmin_bench::quadratic_problem(), true);
}
BENCHMARK(BM_Quadratic20Variables10ConstraintsCopying)->Unit(benchmark::kMicrosecond);

}  // namespace

/// One optimization, from the solver's construction to its destruction (the problem and the
/// options are built before): the unit of the instruction counts in conmin/README.md. Not
/// inlined and with C linkage so that the counter can be told its plain name.
extern "C" [[gnu::noinline]] conmin_bench::RunResult conmin_bench_run_once(
    const conmin_bench::LargeProblem& problem, const conmin::Options& options, bool copying) {
  return copying ? conmin_bench::run_reverse_loop_copying(problem, options, ignore)
                 : conmin_bench::run_reverse_loop(problem, options, ignore);
}

int main(int argc, char** argv) {
  bool warm = false;  // --warm: one uncounted run first (lazy symbol binding, malloc's set-up)
  for (int i = 1; i < argc; ++i) warm = warm || std::string_view(argv[i]) == "--warm";
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (!arg.starts_with("--once=")) continue;
    const bool copying = arg.ends_with("-copying");
    const auto problem = arg.starts_with("--once=linear") ? conmin_bench::linear_problem()
                                                          : conmin_bench::quadratic_problem();
    const auto options = conmin_bench::benchmark_options();
    if (warm) {
      const auto first = copying ? conmin_bench::run_reverse_loop_copying(problem, options, ignore)
                                 : conmin_bench::run_reverse_loop(problem, options, ignore);
      benchmark::DoNotOptimize(first.obj);
    }
    const auto r = conmin_bench_run_once(problem, options, copying);
    std::printf("iterations %d, requests %d, OBJ %.17g\n", r.iterations, r.requests, r.obj);
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
