// `propopt reproduce` runs every variant by default, concurrently when it has more than
// one thread; each variant's numbers must be the bits of running it alone on one thread. A reduced
// reproduction (Table 2 only, a 5-point grid, no sweep): proxy, calibrated and figure5_metal together
// on 2 threads against each alone on 1 thread, every optimum angle, value, history and comparison row.
#include <gtest/gtest.h>

#include "propopt/studies/paper/reproduce.hpp"

namespace propopt {
namespace {

ReproduceSettings reduced(std::vector<std::string> variants, int threads) {
  ReproduceSettings s;
  s.variants = std::move(variants);
  s.tables = {"2"};
  s.landscape_points = 5;
  s.sweep = false;
  s.restart_from_grid_best = false;
  s.figures = false;
  s.constrained_study = true;
  s.threads = threads;
  return s;
}

void expect_same_bits(const VariantResult& a, const VariantResult& b) {
  ASSERT_EQ(a.name, b.name);
  ASSERT_EQ(a.runs.size(), b.runs.size()) << a.name;
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    const auto& x = a.runs[i].conmin;
    const auto& y = b.runs[i].conmin;
    EXPECT_EQ(x.optimum_deg, y.optimum_deg) << a.name << " run " << i;
    EXPECT_EQ(x.objective_quantity(), y.objective_quantity()) << a.name << " run " << i;
    EXPECT_EQ(x.path_deg, y.path_deg) << a.name << " run " << i;
    EXPECT_EQ(x.iterations, y.iterations) << a.name << " run " << i;
  }
  ASSERT_EQ(a.comparison.size(), b.comparison.size()) << a.name;
  for (std::size_t i = 0; i < a.comparison.size(); ++i) {
    EXPECT_EQ(a.comparison[i].computed, b.comparison[i].computed) << a.name << " row " << i;
    EXPECT_EQ(a.comparison[i].significant, b.comparison[i].significant) << a.name << " row " << i;
  }
  EXPECT_EQ(a.case_json, b.case_json) << a.name;
  EXPECT_EQ(a.score.within, b.score.within) << a.name;
  for (const auto& [table, map] : a.landscapes) {
    ASSERT_EQ(map.values.size(), b.landscapes.at(table).values.size());
    for (std::size_t i = 0; i < map.values.size(); ++i)
      EXPECT_EQ(map.values[i].CT, b.landscapes.at(table).values[i].CT) << a.name << " landscape " << table;
  }
}

TEST(Reproduce, RunsEveryVariantByDefault) {
  EXPECT_EQ(ReproduceSettings{}.variants, std::vector<std::string>{"all"});
  EXPECT_EQ(variant_catalogue_names().size(), 6u);  // proxy, calibrated, chord_line_datum, midplane_first,
                                                    // figure5_band, figure5_metal
}

TEST(Reproduce, ConcurrentVariantsAreTheBitsOfEachRunAlone) {
  const std::vector<std::string> names{"proxy", "calibrated", "figure5_metal"};
  const ReproductionResult together = run_reproduction(reduced(names, 2));
  ASSERT_EQ(together.variants.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const ReproductionResult alone = run_reproduction(reduced({names[i]}, 1));
    ASSERT_EQ(alone.variants.size(), 1u);
    expect_same_bits(together.variants[i], alone.variants.front());
    if (names[i] == "proxy") {  // the constrained study ran on the proxy's case in both
      ASSERT_TRUE(together.constrained && alone.constrained);
      ASSERT_EQ(together.constrained->points.size(), alone.constrained->points.size());
      for (std::size_t p = 0; p < alone.constrained->points.size(); ++p)
        EXPECT_EQ(together.constrained->points[p].conmin.optimum_deg, alone.constrained->points[p].conmin.optimum_deg);
    }
  }
}

}  // namespace
}  // namespace propopt
