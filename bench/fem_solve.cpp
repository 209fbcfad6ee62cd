// FSDT plate solver speed on the paper's blade mesh (19 blade elements x 4 chordwise elements,
// 9-node quadrilaterals, Fig. 1) and on meshes refined 2x and 4x each way:
//   FemBuildModel     assemble K + factor (what the optimizer pays per laminate)
//   FemAssembleFactorSolve   the same plus one load case
//   FemSolve          one more right-hand side on an existing factorization (aeroelastic loop)
//   FemMeshGeometry   the mesh-only work PlateAssembler does once per mesh
// The argument is the refinement factor r (span elements 19 r, chord elements 4 r). The template
// arguments pick the solver: <false> LAPACK dpbtrf, <true> Eigen's simplicial Cholesky, <false,
// true> dpbtrf after static condensation of the element centre nodes (banded_condensed).
#include <benchmark/benchmark.h>

#include <cmath>

#include "blade_plate.hpp"

namespace {

using fem_bench::blade;
using fem_bench::kCarbon;
using fem_bench::kLayup;

fem::PlateSettings settings_for(bool sparse, bool condensed) {
  fem::PlateSettings s;
  if (sparse) s.solver = fem::PlateSettings::Solver::sparse_cholesky;
  if (condensed) s.solver = fem::PlateSettings::Solver::banded_condensed;
  return s;
}

void label(benchmark::State& state, const fem::PlateModel& m) {
  state.counters["equations"] = m.num_equations();
  state.counters["half_band"] = m.bandwidth();
}

template <bool Sparse, bool Condensed = false>
void FemBuildModel(benchmark::State& state) {
  const fem::PlateAssembler assembler(blade(static_cast<int>(state.range(0))));
  for (auto _ : state) {
    auto model = assembler.model(kCarbon, kLayup, fem::Boundary::clamped_root, settings_for(Sparse, Condensed));
    benchmark::DoNotOptimize(&model);
  }
  label(state, assembler.model(kCarbon, kLayup, fem::Boundary::clamped_root, settings_for(Sparse, Condensed)));
}

template <bool Sparse, bool Condensed = false>
void FemAssembleFactorSolve(benchmark::State& state) {
  const fem::PlateAssembler assembler(blade(static_cast<int>(state.range(0))));
  const auto probe = assembler.model(kCarbon, kLayup, fem::Boundary::clamped_root, settings_for(Sparse, Condensed));
  const Eigen::VectorXd f = probe.pressure_load([](double x, double) { return 1000.0 * x; });
  for (auto _ : state) {
    const auto model = assembler.model(kCarbon, kLayup, fem::Boundary::clamped_root, settings_for(Sparse, Condensed));
    auto u = model.solve(f);
    benchmark::DoNotOptimize(u.data());
  }
  label(state, probe);
}

template <bool Sparse, bool Condensed = false>
void FemSolve(benchmark::State& state) {
  const fem::PlateAssembler assembler(blade(static_cast<int>(state.range(0))));
  const auto model = assembler.model(kCarbon, kLayup, fem::Boundary::clamped_root, settings_for(Sparse, Condensed));
  const Eigen::VectorXd f = model.pressure_load([](double x, double) { return 1000.0 * x; });
  for (auto _ : state) {
    auto u = model.solve(f);
    benchmark::DoNotOptimize(u.data());
  }
  label(state, model);
}

void FemMeshGeometry(benchmark::State& state) {
  const auto mesh = blade(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const fem::PlateAssembler assembler(mesh);
    benchmark::DoNotOptimize(&assembler);
  }
}

}  // namespace

BENCHMARK(FemBuildModel<false>)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(FemAssembleFactorSolve<false>)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(FemSolve<false>)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(FemBuildModel<true>)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(FemSolve<true>)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);
BENCHMARK(FemBuildModel<false, true>)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(FemAssembleFactorSolve<false, true>)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(FemSolve<false, true>)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(FemMeshGeometry)->Arg(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
