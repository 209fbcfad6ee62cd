// A reduced reproduction on the real coupled analysis (the default case, variant proxy, Tables 1
// and 2): every CONMIN optimum must be at least as good as the best point of a dense grid near it
// (7 x 7 points over +-1.5 deg, 0.5 deg apart; the grid is the oracle), within a relative tolerance
// of 5e-4 for CONMIN's own stopping rules (DELFUN = 1e-4 relative for ITRM = 3 iterations).
#include <gtest/gtest.h>

#include <cmath>

#include "propopt/studies/paper/reproduce.hpp"

namespace propopt {
namespace {

constexpr double kStoppingTolerance = 5e-4;

const ReproductionResult& reduced_reproduction() {
  static const ReproductionResult result = [] {
    ReproduceSettings s;
    s.variants = {"proxy"};
    s.tables = {"1", "2"};
    s.landscape_points = 5;  // the whole-square search is not what this test checks
    s.line_points = 13;
    s.oracle_radius_deg = 1.5;
    s.oracle_points = 7;
    s.restart_from_grid_best = false;
    s.sweep = false;
    s.figures = false;
    s.threads = 2;
    return run_reproduction(s);
  }();
  return result;
}

// One test (one reduced reproduction, computed once per process): CONMIN against the oracle grid,
// the comparison rows of Tables 1 and 2 (9 + 12, no Fig. 5 rows without the sweep; the published
// column is the paper's, Table 2 max C_T theta1 = -31.1 deg), and the initial values, which are the
// metallic blade's as in the paper (the same for a table's three objectives, eta = J C_T / C_P).
TEST(PaperOracle, ReducedReproductionAgainstTheGridOracle) {
  const auto& res = reduced_reproduction();
  ASSERT_EQ(res.variants.size(), 1u);
  const auto& runs = res.variants[0].runs;
  ASSERT_EQ(runs.size(), 6u);  // Table 1 and Table 2, three objectives each
  for (const auto& r : runs) {
    SCOPED_TRACE("Table " + r.spec.table + " " + std::string(paper_name(r.spec.objective)));
    ASSERT_FALSE(r.conmin.analysis_failed) << r.conmin.failure;
    const double ours = r.conmin.objective_quantity();
    const double grid = r.grid_near.quantity;
    const double tol = kStoppingTolerance * std::abs(grid);
    if (is_maximized(r.spec.objective))
      EXPECT_GE(ours, grid - tol);
    else
      EXPECT_LE(ours, grid + tol);
    EXPECT_DOUBLE_EQ(r.metal.CT, runs[r.spec.table == "1" ? 0 : 3].metal.CT);
    EXPECT_NEAR(r.metal.eta, r.spec.op.J * r.metal.CT / r.metal.CP, 1e-9);
  }
  const auto& rows = res.variants[0].comparison;
  EXPECT_EQ(rows.size(), 21u);
  bool found = false;
  for (const auto& row : rows)
    if (row.table == "2" && row.objective == "max C_T" && row.quantity == "theta1_deg") {
      found = true;
      EXPECT_DOUBLE_EQ(row.published, -31.1);
      EXPECT_TRUE(std::isfinite(row.computed));
    }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace propopt
