// Speed of the coupled aeroelastic analysis (the budget: one analysis of a new laminate, assembly
// + factorization + loop, under 2 ms on one core; the Figs. 5-7 sweep, 25 angles x 3 J x 2 beta75
// settings, well under a second; the figures: docs/performance.md).
#include <benchmark/benchmark.h>

#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/case_formats/case_file.hpp"
#include "propopt/studies/sweep/sweep.hpp"

namespace {

const propopt::CoupledAnalysis& analysis() {
  static const propopt::CoupledAnalysis a(propopt::default_case());
  return a;
}

// The default case with the element centre nodes condensed (structure.solver banded_condensed).
const propopt::CoupledAnalysis& condensed_analysis() {
  static const propopt::CoupledAnalysis a([] {
    auto c = propopt::default_case();
    c.structure.plate.solver = fem::PlateSettings::Solver::banded_condensed;
    return c;
  }());
  return a;
}

// The benchmark argument picks the solver: 0 the default, 1 condensed.
const propopt::CoupledAnalysis& analysis_for(const benchmark::State& state) {
  return state.range(0) == 1 ? condensed_analysis() : analysis();
}

// A new laminate every iteration: assembly, factorization and the whole loop (argument 1: with
// the element centre nodes condensed).
void BM_CoupledAnalysisNewLaminate(benchmark::State& state) {
  const auto& a = analysis_for(state);
  double theta = -89.0;
  int passes = 0;
  for (auto _ : state) {
    const std::vector<double> plies{0, 90, theta, theta, 90, 0};
    const auto r = a.run(plies, {0.5, 15.0});
    benchmark::DoNotOptimize(r.CT);
    passes = r.passes;
    theta = theta > 89.0 ? -89.0 : theta + 1.7;
  }
  state.counters["passes"] = passes;
}
BENCHMARK(BM_CoupledAnalysisNewLaminate)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The loop alone on a factored laminate (what each further operating point costs).
void BM_CoupledLoopFactoredLaminate(benchmark::State& state) {
  const auto& a = analysis();
  const std::vector<double> plies{0, 90, -30, -30, 90, 0};
  const auto blade = a.structure(plies);
  for (auto _ : state) benchmark::DoNotOptimize(a.run(*blade, {0.5, 15.0}).CT);
}
BENCHMARK(BM_CoupledLoopFactoredLaminate)->Unit(benchmark::kMillisecond);

// Assembly + factorization alone (argument 1: condensed).
void BM_FactorLaminate(benchmark::State& state) {
  const auto& a = analysis_for(state);
  double theta = -89.0;
  for (auto _ : state) {
    const std::vector<double> plies{0, 90, theta, theta, 90, 0};
    benchmark::DoNotOptimize(a.structure(plies).get());
    theta = theta > 89.0 ? -89.0 : theta + 1.7;
  }
}
BENCHMARK(BM_FactorLaminate)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Figs. 5-7: theta -90:90:7.5 (25 values, 24 laminates) x J 0.45, 0.5, 0.55 x beta75 15, 25.
void BM_SweepFigs5to7(benchmark::State& state) {
  const auto& a = analysis();
  propopt::SweepSpec spec;
  spec.theta_deg = propopt::parse_value_list("-90:90:7.5", "theta");
  spec.J = {0.45, 0.5, 0.55};
  spec.beta75_deg = {15, 25};
  spec.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(propopt::run_sweep(a, spec).rows.size());
}
BENCHMARK(BM_SweepFigs5to7)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
