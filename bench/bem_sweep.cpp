// Blade element analysis speed: a sweep of 100 advance ratios on 19 blade elements of the proxy
// propeller (Navy 5868-9, 2 blades, 25 deg), momentum and kinematic inflow, tabulated and linear
// sections. The budget: "a few milliseconds" for the momentum sweep (docs/performance.md).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <numbers>

#include "bem/bem.hpp"
#include "propopt/case_formats/bem_case.hpp"

namespace {

const std::filesystem::path kProxy = std::filesystem::path(PROPOPT_SOURCE_DIR) / "reference" / "propeller-4102";

bem::Propeller proxy() {
  const nlohmann::json j = {{"diameter", 3.048},           {"blades", 2},
                            {"hub_radius_over_R", 0.2},    {"stations_csv", "geometry.csv"},
                            {"beta_column", "beta_15_deg"}, {"beta75_deg", 25.0}};
  return propopt::read_propeller(j, kProxy);
}

std::shared_ptr<const bem::SectionModel> section(bool table) {
  if (table) return propopt::read_airfoil({{"table", "airfoil.csv"}, {"beyond_table", "flat_plate"}}, kProxy);
  bem::LinearSection::Parameters q;
  q.cl_alpha_per_rad = 5.654867;
  q.alpha0_rad = -5.0 * std::numbers::pi / 180.0;
  q.cl_max = 1.2;
  q.cl_min = -1.2;
  q.cd0 = 0.008;
  q.cl_at_cd0 = 0.3;
  q.cd2 = 0.01;
  return std::make_shared<bem::LinearSection>(q);
}

// Arguments: inflow (0 kinematic, 1 momentum), section (0 linear, 1 table).
void BM_Sweep100J19Elements(benchmark::State& state) {
  const auto p = proxy();
  const auto s = section(state.range(1) == 1);
  bem::AnalysisSettings set;
  set.inflow = state.range(0) == 1 ? bem::Inflow::momentum : bem::Inflow::kinematic;
  set.elements = 19;
  const auto elements = bem::blade_elements(p, set.elements);
  for (auto _ : state) {
    double sum = 0.0;
    for (int i = 0; i < 100; ++i) {
      const double J = 0.1 + 1.2 * i / 99.0;
      sum += bem::analyze(p, elements, *s, {J, 1000.0}, set).CT;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetLabel(std::string(bem::to_string(set.inflow)) + (state.range(1) ? ", table" : ", linear"));
}
BENCHMARK(BM_Sweep100J19Elements)->Args({1, 1})->Args({1, 0})->Args({0, 1})->Args({0, 0})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
