// The hypothesis variants: a variant's calibration never reads a number it is scored on. The test
// changes every scored published number of Tables 1-3 (angles, optimum values, the initial values a
// variant is not fitted to, the printed % changes) and checks that the fit targets, and the fitted
// calibration itself, stay the same; changing a fit target does change them (so the test can fail).
#include <gtest/gtest.h>

#include <set>

#include "propopt/case_formats/comparison_paper.hpp"
#include "propopt/studies/optimize/optimize_case.hpp"
#include "propopt/studies/paper/calibration.hpp"
#include "propopt/studies/paper/comparison.hpp"
#include "propopt/studies/paper/variant_score.hpp"
#include "propopt/studies/paper/variants.hpp"
#include "propopt/studies/search/search_run.hpp"
#include "propopt/studies/search/search_scores.hpp"

namespace propopt {
namespace {

constexpr double kTable1Beta75 = 25.0;  // reference/ASSUMPTIONS.md: Table 1 runs at Table 3's state

bool is_determined(const std::vector<DeterminedNumber>& d, const PaperRow& row, const std::string& quantity) {
  for (const auto& n : d)
    if (n.table == row.table && n.objective == row.objective && n.quantity == quantity) return true;
  return false;
}

// Every scored number of the tables, changed by 50 %.
PaperTables with_scored_numbers_changed(const PaperTables& paper, const std::vector<DeterminedNumber>& determined) {
  PaperTables changed = paper;
  for (auto& row : changed.rows) {
    if (row.table == "fig5") continue;
    if (row.theta1_deg) *row.theta1_deg += 20.0;
    if (row.theta2_deg) *row.theta2_deg -= 20.0;
    if (row.optimum) *row.optimum *= 1.5;
    if (row.pct_change_printed) *row.pct_change_printed *= 1.5;
    if (row.initial && !is_determined(determined, row, "initial")) *row.initial *= 1.5;
  }
  return changed;
}

TEST(Variants, FitTargetsNeverIncludeAScoredNumber) {
  const PaperTables paper = load_paper_tables(default_paper_tables_path());
  for (const auto& v : variant_catalogue()) {
    const auto determined = determined_numbers(v, paper, kTable1Beta75);
    const PaperTables changed = with_scored_numbers_changed(paper, determined);
    EXPECT_EQ(fit_target_numbers(v, changed), fit_target_numbers(v, paper)) << v.name;
    // Every fit target of the tables is among the determined (unscored) numbers.
    for (const auto& t : fit_target_numbers(v, paper)) {
      if (t.table == "fig5") continue;
      bool found = false;
      for (const auto& d : determined) found |= d.table == t.table && d.objective == t.objective && d.quantity == t.quantity;
      EXPECT_TRUE(found) << v.name << ": " << t.table << " " << t.objective << " " << t.quantity;
    }
  }
}

// Table 1 runs at Table 3's state, so a fit to Table 3's metal values determines Table 1's initial
// values too (they are the same numbers): not scored.
TEST(Variants, Table1InitialValuesAreDeterminedByTable3sFit) {
  const PaperTables paper = load_paper_tables(default_paper_tables_path());
  const auto d = determined_numbers(variant_named("calibrated"), paper, kTable1Beta75);
  EXPECT_EQ(d.size(), 9u);  // the initial value of all nine rows
  EXPECT_TRUE(determined_numbers(variant_named("proxy"), paper, kTable1Beta75).empty());
  EXPECT_EQ(determined_numbers(variant_named("calibrated"), paper, 15.0).size(), 6u);
}

// The calibration itself, for every variant with a metal fit (calibrated, chord_line_datum,
// midplane_first, figure5_band, figure5_metal): its targets read from the paper give the same
// fitted chord and drag scales with every scored number changed (Tables 1-3's angles, optima,
// printed % changes and the initial values it does not fit), different ones with a fit target
// changed (Table 2's initial C_T; for figure5_metal also Fig. 5's metallic C_T at J = 0.45).
TEST(Variants, CalibrationIsUnchangedWhenAScoredNumberChanges) {
  const PaperTables paper = load_paper_tables(default_paper_tables_path());
  const OptimizationCase base = load_optimization_case(std::nullopt);
  int calibrated = 0;
  for (const auto& v : variant_catalogue()) {
    if (v.targets == FitTargets::none) continue;
    ++calibrated;
    OptimizationCase hypothesis = base;
    for (const auto& h : v.settings) apply_setting(hypothesis, h);
    std::vector<CalibrationParameter> params;
    for (const auto& p : v.fitted) params.push_back(calibration_parameter(p));
    const auto fitted = calibrate(hypothesis, params, variant_calibration_targets(v, paper));
    const PaperTables changed = with_scored_numbers_changed(paper, determined_numbers(v, paper, kTable1Beta75));
    const auto refit = calibrate(hypothesis, params, variant_calibration_targets(v, changed));
    ASSERT_EQ(fitted.values.size(), refit.values.size()) << v.name;
    for (std::size_t i = 0; i < fitted.values.size(); ++i) EXPECT_EQ(fitted.values[i].after, refit.values[i].after) << v.name;

    PaperTables target_changed = paper;
    for (auto& row : target_changed.rows)
      if (row.table == "2" && row.objective == "max C_T") *row.initial *= 1.1;
    const auto moved = calibrate(hypothesis, params, variant_calibration_targets(v, target_changed));
    EXPECT_NE(moved.values[0].after, fitted.values[0].after) << v.name;
  }
  EXPECT_EQ(calibrated, 5);
}

// Fig. 5's metal C_T as a fit target (variant figure5_metal): the targets are the Tables' four
// metal values plus Fig. 5's metallic C_T 0.041 at J = 0.45 and 0.02 at J = 0.55 (beta75 = 15 deg;
// J = 0.5's 0.035 is Table 2's initial C_T, already a target), C_T only; the fit moves when one of
// them changes, and the other variants never read them.
TEST(Variants, Figure5MetalCTIsAFitTargetOfFigure5Metal) {
  const PaperTables paper = load_paper_tables(default_paper_tables_path());
  const VariantDefinition& v = variant_named("figure5_metal");
  const auto targets = variant_calibration_targets(v, paper);
  ASSERT_EQ(targets.size(), 4u);
  EXPECT_EQ(targets[2].op.J, 0.45);
  EXPECT_EQ(targets[2].CT, 0.041);
  EXPECT_FALSE(targets[2].fit_CP);
  EXPECT_EQ(targets[3].op.J, 0.55);
  EXPECT_EQ(targets[3].CT, 0.02);
  EXPECT_EQ(targets[3].op.beta75_deg, 15.0);
  const auto numbers = fit_target_numbers(v, paper);
  ASSERT_EQ(numbers.size(), 6u);
  EXPECT_EQ(numbers[4], (PublishedNumber{"fig5", "metallic C_T", figure5_quantity(0.45), 0.041}));
  EXPECT_EQ(variant_calibration_targets(variant_named("calibrated"), paper).size(), 2u);

  const OptimizationCase base = load_optimization_case(std::nullopt);
  std::vector<CalibrationParameter> params;
  for (const auto& p : v.fitted) params.push_back(calibration_parameter(p));
  const auto fitted = calibrate(base, params, targets);
  PaperTables fig5_changed = paper;
  for (auto& row : fig5_changed.rows)
    if (row.table == "fig5" && row.objective == "metallic C_T" && row.J == 0.45) *row.initial *= 1.1;
  const auto moved = calibrate(base, params, variant_calibration_targets(v, fig5_changed));
  EXPECT_NE(moved.values[0].after, fitted.values[0].after);
  // calibrated does not read it: the same fit.
  const auto& c = variant_named("calibrated");
  EXPECT_EQ(calibrate(base, params, variant_calibration_targets(c, fig5_changed)).values[0].after,
            calibrate(base, params, variant_calibration_targets(c, paper)).values[0].after);
}

TEST(VariantScore, AnglesWrapAt180AndFitTargetsAndFlatRowsAreLeftOut) {
  EXPECT_DOUBLE_EQ(ply_angle_distance_deg(89.0, -89.0), 2.0);
  EXPECT_DOUBLE_EQ(ply_angle_distance_deg(-22.9, -24.76), 24.76 - 22.9);
  const std::vector<ComparisonRow> rows{
      {"v", "2", "max C_T", "theta1_deg", -31.1, -29.0, "", "", 0},  // within 3 deg
      {"v", "2", "max C_T", "theta2_deg", -7.59, -22.0, "", "", 0},  // not
      {"v", "2", "max C_T", "optimum", 0.05136, 0.0520, "", "", 0},  // within 3 %
      {"v", "2", "max C_T", "initial", 0.035, 0.035, "", "", 0},     // fit target: left out
      {"v", "2", "max eta", "theta1_deg", 29.06, 29.0, "", "", 0},   // flat row: left out
      {"v", "fig5", "metallic C_T", "CT_J0.45", 0.041, 0.041, "", "", 0},
  };
  const std::vector<DeterminedNumber> determined{{"2", "max C_T", "initial"}};
  const auto s = score_variant("v", rows, determined, {{"2", "max eta"}});
  EXPECT_EQ(s.total, 3);
  EXPECT_EQ(s.within, 2);
  EXPECT_EQ(s.numbers.size(), 5u);
}

// The same for `propopt study search` (app/studies/src/search/): a combination's fit stages (metal, then
// figure5_metal here) give the same fitted values, and its optimizations the same angles and values,
// with every scored number of the paper changed; only the model at the (moved) published angles and
// the score change. A changed fit target (Table 2's initial C_T) does move the fit.
TEST(Variants, SearchCombinationNeverReadsAScoredNumber) {
  const PaperTables paper = load_paper_tables(default_paper_tables_path());
  const OptimizationCase base = load_optimization_case(std::nullopt);
  const SearchSpace space = parse_search_space(R"({"settings": {"laminate.order": ["midplane_first"]},
      "fit": [{"settings": ["chord_scale", "cd_scale"], "targets": "metal"},
              {"settings": ["chord_scale"], "targets": "figure5_metal"}], "tables": [1]})",
                                               base);
  SearchRunSettings run;
  run.landscape_points = 5;
  run.line_points = 7;
  run.null.draws = 1;
  const auto determined = search_determined_numbers(space, paper, kTable1Beta75);
  EXPECT_EQ(determined.size(), 9u);  // every row's initial value: the metal fit's states
  const PaperTables changed = with_scored_numbers_changed(paper, determined);
  const CombinationRecord a = run_combination(space, 0, base, paper, run);
  const CombinationRecord b = run_combination(space, 0, base, changed, run);
  ASSERT_TRUE(a.ok()) << a.status;
  ASSERT_TRUE(b.ok()) << b.status;
  ASSERT_EQ(a.fitted.size(), 3u);
  for (std::size_t i = 0; i < a.fitted.size(); ++i) EXPECT_EQ(a.fitted[i].second, b.fitted[i].second) << a.fitted[i].first;
  ASSERT_EQ(a.runs.size(), 3u);
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    EXPECT_EQ(a.runs[i].theta_deg, b.runs[i].theta_deg);
    EXPECT_EQ(a.runs[i].optimum, b.runs[i].optimum);
    EXPECT_EQ(a.runs[i].best, b.runs[i].best);
    EXPECT_NE(a.runs[i].at_published, b.runs[i].at_published);  // the published angles moved by 20 deg
  }
  EXPECT_NE(score_combination(a, paper, -1, determined).within + 100 * score_combination(a, paper, -1, determined).value_within,
            score_combination(b, changed, -1, determined).within +
                100 * score_combination(b, changed, -1, determined).value_within);

  PaperTables target_changed = paper;
  for (auto& row : target_changed.rows)
    if (row.table == "2" && row.objective == "max C_T") *row.initial *= 1.1;
  const FitOutcome moved = run_fit_stages(base, space.fit, target_changed);
  EXPECT_NE(moved.values[0].second, a.fitted[0].second);
}

}  // namespace
}  // namespace propopt
