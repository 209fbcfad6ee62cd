// Cost of the problem-file path of `propopt conmin`: one evaluation of the expressions
// (muparser without optimizer, Fortran arithmetic) and a whole CONMIN run on a legacy case.
#include <benchmark/benchmark.h>

#include "conmin_lab/problem.hpp"
#include "conmin_lab/problem_run.hpp"

namespace {

const std::string kLegacy = std::string(PROPOPT_SOURCE_DIR) + "/reference/conmin-legacy/";

// Objective and constraints of the 3-bar truss (6 constraints with divisions and sqrt).
void BM_EvaluateThreeBarTruss(benchmark::State& state) {
  const auto p = propopt::load_conmin_problem(kLegacy + "manual_ex3_three_bar_truss/problem.json");
  for (auto _ : state) benchmark::DoNotOptimize(p.evaluate(p.initial));
}
BENCHMARK(BM_EvaluateThreeBarTruss);

// The 10-variable extended Rosenbrock objective and its analytic gradient.
void BM_EvaluateExtendedRosenbrock10(benchmark::State& state) {
  const auto p = propopt::load_conmin_problem(kLegacy + "unc_extrosen10_analytic/problem.json");
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.objective(p.initial));
    benchmark::DoNotOptimize(p.objective_gradient(p.initial));
  }
}
BENCHMARK(BM_EvaluateExtendedRosenbrock10);

// A whole TP37 run (104 requests, report at IPRINT 5), as `propopt conmin` does it minus files.
void BM_RunTp37(benchmark::State& state) {
  const auto p = propopt::load_conmin_problem(kLegacy + "tp37/problem.json");
  propopt::ConminRunSettings settings;
  settings.iprint = 5;
  for (auto _ : state) benchmark::DoNotOptimize(propopt::run_conmin_problem(p, settings));
}
BENCHMARK(BM_RunTp37)->Unit(benchmark::kMicrosecond);

// Loading and compiling a problem file.
void BM_LoadThreeBarTruss(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(propopt::load_conmin_problem(kLegacy + "manual_ex3_three_bar_truss/problem.json"));
}
BENCHMARK(BM_LoadThreeBarTruss)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
