// FSDT plate solver speed on the paper's blade mesh (19 blade elements x 4 chordwise elements,
// 9-node quadrilaterals, Fig. 1) and on meshes refined 2x and 4x each way:
//   FemBuildModel     assemble K + factor (what the optimizer pays per laminate)
//   FemAssembleFactorSolve   the same plus one load case
//   FemSolve          one more right-hand side on an existing factorization (aeroelastic loop)
//   FemMeshGeometry   the mesh-only work PlateAssembler does once per mesh
// The argument is the refinement factor r (span elements 19 r, chord elements 4 r); the sparse
// variants use Eigen's simplicial Cholesky instead of LAPACK dpbtrf.
#include <benchmark/benchmark.h>

#include <cmath>

#include "fem/fem.hpp"

namespace {

// A tapered blade planform: chord 0.10 m at the root to 0.06 m at the tip over 0.5 m, thickness
// 6 mm to 2 mm, the chord's leading edge swept slightly.
fem::Mesh blade(int refine) {
  const int n = 19 * refine;
  std::vector<fem::PlanformStation> stations;
  for (int i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    stations.push_back({0.05 + 0.5 * s, -0.03 + 0.01 * s, 0.10 - 0.04 * s});
  }
  auto mesh = fem::blade_mesh(stations, 4 * refine);
  mesh.set_linear_thickness_along_x(0.006, 0.002);
  return mesh;
}

const fem::Material kCarbon{153e9, 10.9e9, 5.9e9, 5.9e9, 3.759e9, 0.3, std::nullopt};
const fem::Layup kLayup{{0, 90, 22.5, 22.5, 90, 0}, {}};

fem::PlateSettings settings_for(bool sparse) {
  fem::PlateSettings s;
  if (sparse) s.solver = fem::PlateSettings::Solver::sparse_cholesky;
  return s;
}

void label(benchmark::State& state, const fem::PlateModel& m) {
  state.counters["equations"] = m.num_equations();
  state.counters["half_band"] = m.bandwidth();
}

template <bool Sparse>
void FemBuildModel(benchmark::State& state) {
  const fem::PlateAssembler assembler(blade(static_cast<int>(state.range(0))));
  for (auto _ : state) {
    auto model = assembler.model(kCarbon, kLayup, fem::Boundary::clamped_root, settings_for(Sparse));
    benchmark::DoNotOptimize(&model);
  }
  label(state, assembler.model(kCarbon, kLayup, fem::Boundary::clamped_root, settings_for(Sparse)));
}

template <bool Sparse>
void FemAssembleFactorSolve(benchmark::State& state) {
  const fem::PlateAssembler assembler(blade(static_cast<int>(state.range(0))));
  const auto probe = assembler.model(kCarbon, kLayup, fem::Boundary::clamped_root, settings_for(Sparse));
  const Eigen::VectorXd f = probe.pressure_load([](double x, double) { return 1000.0 * x; });
  for (auto _ : state) {
    const auto model = assembler.model(kCarbon, kLayup, fem::Boundary::clamped_root, settings_for(Sparse));
    auto u = model.solve(f);
    benchmark::DoNotOptimize(u.data());
  }
  label(state, probe);
}

template <bool Sparse>
void FemSolve(benchmark::State& state) {
  const fem::PlateAssembler assembler(blade(static_cast<int>(state.range(0))));
  const auto model = assembler.model(kCarbon, kLayup, fem::Boundary::clamped_root, settings_for(Sparse));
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
BENCHMARK(FemMeshGeometry)->Arg(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
