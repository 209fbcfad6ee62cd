// Timings of `propopt study search` (app/studies/src/search/): four combinations of the default space's
// kind (ply order x inflow; chord and drag fitted to the metal values, then the thickness scale to
// Fig. 5's band; all three tables on the default grids; 10 null draws), on 1 and 2 threads; and four
// that share their analysis in pairs (ply order x CONMIN's DELFUN, the same fits and tables: the
// fits, the fitted analysis and its memo built once per pair, search_reuse.hpp), with the sharing on
// and off (--no-reuse). Counters: combinations per CPU-second of the process and per wall second;
// the efficiency 1 -> 2 threads is the ratio of the two wall rates over 2. The ranks' efficiency:
// bench/search_ranks.sh (mpirun).
#include <benchmark/benchmark.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "propopt/studies/search/search.hpp"

namespace {

using namespace propopt;

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

constexpr const char* kSeparate = R"({"settings": {"laminate.order": ["outer_first", "midplane_first"],
                                      "analysis.inflow": ["momentum", "kinematic"]},
    "fit": [{"settings": ["chord_scale", "cd_scale"], "targets": "metal"},
            {"settings": ["thickness_scale"], "targets": "figure5_band"}]})";
constexpr const char* kShared = R"({"settings": {"laminate.order": ["outer_first", "midplane_first"],
                                      "optimization.conmin.DELFUN": [0.001, 0.0001]},
    "fit": [{"settings": ["chord_scale", "cd_scale"], "targets": "metal"},
            {"settings": ["thickness_scale"], "targets": "figure5_band"}]})";

std::filesystem::path bench_space(const char* text) {
  const auto p = std::filesystem::temp_directory_path() / ("propopt-bench-space-" + std::to_string(getpid()) + ".json");
  std::ofstream(p) << text;
  return p;
}

// Four combinations of `space_text` on range(0) threads, sharing analyses unless range(1) is 0.
void run_four(benchmark::State& state, const char* space_text) {
  const auto space = bench_space(space_text);
  const auto out = std::filesystem::temp_directory_path() / ("propopt-bench-search-" + std::to_string(getpid()));
  SearchSettings s;
  s.space_file = space;
  s.figures = false;
  s.threads = static_cast<int>(state.range(0));
  s.run.reuse = state.range(1) != 0;
  double cpu = 0.0, wall = 0.0;
  std::size_t combinations = 0;
  const auto journal = out.string() + ".journal";
  for (auto _ : state) {
    std::filesystem::remove_all(out);
    std::filesystem::remove_all(journal);
    s.out = out;
    const double c0 = cpu_seconds();
    const SearchOutcome r = run_search(s, SearchRanks{});
    cpu += cpu_seconds() - c0;
    wall += r.seconds;
    combinations += r.combinations;
  }
  std::filesystem::remove_all(out);
  std::filesystem::remove_all(journal);
  std::filesystem::remove(space);
  state.counters["combinations_per_cpu_s"] = static_cast<double>(combinations) / cpu;
  state.counters["combinations_per_wall_s"] = static_cast<double>(combinations) / wall;
}

void BM_SearchFourCombinations(benchmark::State& state) { run_four(state, kSeparate); }
void BM_SearchFourSharingInPairs(benchmark::State& state) { run_four(state, kShared); }
BENCHMARK(BM_SearchFourCombinations)->Args({1, 1})->Args({2, 1})->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_SearchFourSharingInPairs)
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
