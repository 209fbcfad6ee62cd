// Timings of the reproduction (propopt reproduce): one two-variable CONMIN optimization of Table 2
// on the default case, a Table 2 landscape (25 x 25 analyses), and the whole reproduction of the
// proxy variant without figures, serial and on 2 threads (the results are the same).
#include <benchmark/benchmark.h>

#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/studies/optimize/optimize.hpp"
#include "propopt/studies/optimize/optimize_analysis.hpp"
#include "propopt/studies/optimize/optimize_case.hpp"
#include "propopt/studies/paper/reproduce.hpp"

namespace {

using namespace propopt;

const OptimizationCase& default_optimization_case() {
  static const OptimizationCase oc = load_optimization_case(std::nullopt);
  return oc;
}

// Table 2, max C_T: [0/90/theta1/theta2]s at J = 0.5, beta75 = 15 deg, from (0, 0).
void BM_Table2MaxCTOptimization(benchmark::State& state) {
  const CoupledAnalysis analysis(default_optimization_case().analysis_case);
  const LaminateSpec laminate = parse_laminate("[0/90/theta1/theta2]s");
  OptimizationSettings settings;
  settings.fd_threads = static_cast<int>(state.range(0));
  const PlyOptimizationProblem problem{Objective::max_CT, laminate.variables, {0.0, 0.0}, -90.0, 90.0};
  int analyses = 0;
  for (auto _ : state) {
    const auto r = optimize_plies(problem, settings, ply_evaluator(analysis, laminate, {0.5, 15.0}));
    analyses = r.analyses;
    benchmark::DoNotOptimize(r.F_optimum);
  }
  state.counters["analyses"] = analyses;
}
BENCHMARK(BM_Table2MaxCTOptimization)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Table2Landscape25x25(benchmark::State& state) {
  const CoupledAnalysis analysis(default_optimization_case().analysis_case);
  const LaminateSpec laminate = parse_laminate("[0/90/theta1/theta2]s");
  for (auto _ : state) {
    const auto map = compute_landscape(ply_evaluator(analysis, laminate, {0.5, 15.0}), {-90.0, 90.0, 25},
                                       GridAxis{-90.0, 90.0, 25}, static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(map.values.data());
  }
}
BENCHMARK(BM_Table2Landscape25x25)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReproduceProxy(benchmark::State& state) {
  ReproduceSettings s;
  s.variants = {"proxy"};
  s.figures = false;
  s.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const auto r = run_reproduction(s);
    benchmark::DoNotOptimize(r.seconds);
  }
}
BENCHMARK(BM_ReproduceProxy)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// The default reproduction (every variant, concurrent when threads > 1, and the constrained study),
// without images: `propopt reproduce --no-figures`.
void BM_ReproduceAllVariants(benchmark::State& state) {
  ReproduceSettings s;
  s.figures = false;
  s.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const auto r = run_reproduction(s);
    benchmark::DoNotOptimize(r.seconds);
  }
}
BENCHMARK(BM_ReproduceAllVariants)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
