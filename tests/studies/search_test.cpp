// `propopt study search` without running a combination: SPACE.json's numbering and its bad input
// (exit 2, the field named), the value-equivalent score on a built case, the chance baseline on
// built cases (random published numbers: nothing beyond it; the paper one combination's own
// numbers: beyond it), and the journal's records reading back to the same bits.
#include <gtest/gtest.h>

#include <cmath>

#include <fstream>
#include <sstream>

#include "propopt/base/errors.hpp"
#include "propopt/studies/optimize/optimize_case.hpp"
#include "propopt/studies/paper/hypotheses.hpp"
#include "propopt/studies/search/search_journal.hpp"
#include "propopt/studies/search/search_null.hpp"
#include "propopt/studies/search/search_scores.hpp"
#include "propopt/studies/search/search_select.hpp"
#include "propopt/studies/search/search_space.hpp"

namespace propopt {
namespace {

const OptimizationCase& default_case() {
  static const OptimizationCase c = load_optimization_case(std::nullopt);
  return c;
}

std::string error_of(const std::string& space) {
  try {
    (void)parse_search_space(space, default_case());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A small space: 2 x 2 x 3 = 12 combinations, the last key (rpm) fastest.
TEST(SearchSpace, CombinationsAreNumberedRowMajorInTheKeysAsWritten) {
  const SearchSpace s = parse_search_space(R"({"settings": {"laminate.order": ["outer_first", "midplane_first"],
      "analysis.inflow": ["momentum", "kinematic"], "operating.rpm": [800, 1000, 1200]},
      "fit": [{"settings": ["propeller.chord_scale", "cd_scale"], "targets": "metal"},
              {"settings": ["structure.thickness_scale"], "targets": "figure5_band"}], "tables": [3, 2]})",
                                           default_case());
  ASSERT_EQ(s.size(), 12u);
  EXPECT_EQ(combination_text(s.combination(0)), "laminate.order=outer_first; analysis.inflow=momentum; operating.rpm=800");
  EXPECT_EQ(combination_text(s.combination(1)), "laminate.order=outer_first; analysis.inflow=momentum; operating.rpm=1000");
  EXPECT_EQ(combination_text(s.combination(3)), "laminate.order=outer_first; analysis.inflow=kinematic; operating.rpm=800");
  EXPECT_EQ(combination_text(s.combination(11)),
            "laminate.order=midplane_first; analysis.inflow=kinematic; operating.rpm=1200");
  ASSERT_EQ(s.fit.size(), 2u);
  EXPECT_EQ(s.fit[0].parameters[1].key, "airfoil.cd_scale");
  EXPECT_EQ(s.fit[1].target, SearchTarget::figure5_band);
  EXPECT_EQ(s.tables, (std::vector<std::string>{"2", "3"}));  // in table order
}

// The reference of the held-out comparison: the combination at the default case's own levels
// (outer_first, 1000 rpm: 1 x 3 + 1 = 4), wherever they stand in the lists; none without them.
TEST(SearchSpace, TheCaseOwnCombinationIsFoundByItsLevels) {
  const SearchSpace s = parse_search_space(R"({"settings": {"laminate.order": ["midplane_first", "outer_first"],
    "operating.rpm": [800, 1000, 1200]}})", default_case());
  EXPECT_EQ(case_combination(s, default_case()), std::optional<std::size_t>(4));
  const SearchSpace without = parse_search_space(R"({"settings": {"operating.rpm": [800, 1200]}})", default_case());
  EXPECT_FALSE(case_combination(without, default_case()).has_value());
}

TEST(SearchSpace, BadInputNamesTheField) {
  EXPECT_NE(error_of(R"({"settings": {"operating.rpm": [1000]}, "colour": 1})").find("SPACE.json: colour: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"settings": {"operating.rpm": [1000], "laminate.colour": ["red"]}})")
                .find("SPACE.json: settings.laminate.colour[0]: "),
            std::string::npos);
  EXPECT_NE(error_of(R"({"settings": {"operating.rpm": [1000, -5]}})").find("SPACE.json: settings.operating.rpm[1]: "),
            std::string::npos);
  EXPECT_NE(error_of(R"({"settings": {"operating.rpm": []}})").find("SPACE.json: settings.operating.rpm: a non-empty list"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"settings": {}})").find("SPACE.json: settings:"), std::string::npos);
  EXPECT_NE(error_of(R"({"settings": {"airfoil.cd_scale": [1, 2]},
                         "fit": [{"settings": ["cd_scale"], "targets": "metal"}]})")
                .find("SPACE.json: fit[0].settings[0]: 'airfoil.cd_scale' is fitted and also searched"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"settings": {"operating.rpm": [1000]}, "fit": [{"settings": ["cd_scale"], "targets": "moon"}]})")
                .find("SPACE.json: fit[0].targets: 'moon' is not one of"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"settings": {"operating.rpm": [1000]},
                         "fit": [{"settings": ["cd_scale", "chord_scale"], "targets": "figure5_band"}]})")
                .find("figure5_band fits exactly one setting"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"settings": {"operating.rpm": [1000]}, "tables": [4]})").find("SPACE.json: tables: '4'"),
            std::string::npos);
  EXPECT_NE(error_of("{").find("SPACE.json: not valid JSON"), std::string::npos);
}

// reference/search/default-space.json covers every documented hypothesis (hypotheses.hpp, the
// sensitivity study's list, reference/ASSUMPTIONS.md "Model hypotheses"): each is searched, at
// more than one level, or fitted.
SearchSpace reference_space(const std::string& name) {
  std::ifstream in(std::string(PROPOPT_SOURCE_DIR) + "/reference/search/" + name);
  std::ostringstream text;
  text << in.rdbuf();
  return parse_search_space(text.str(), default_case());
}

TEST(SearchSpace, TheDefaultSpaceCoversEveryDocumentedHypothesis) {
  const SearchSpace s = reference_space("default-space.json");
  for (const auto& h : unknown_settings()) {
    bool covered = false;
    for (const auto& a : s.axes) covered |= a.key == h.key && a.levels.size() > 1;
    for (const auto& f : s.fit)
      for (const auto& p : f.parameters) covered |= p.key == h.key;
    EXPECT_TRUE(covered) << h.key;
  }
  EXPECT_EQ(s.size(), 3888u);
  bool drag_shape = false;
  for (const auto& a : s.axes) drag_shape |= a.key == "airfoil.cd_polar_k" && a.levels.size() == 3;
  EXPECT_TRUE(drag_shape);  // the section drag's shape is in the default space
}

// docs/search.md's run: 2 x 3 x 2 x 3 x 2 x 3 = 216 combinations with figure5_band's fits, whose
// combination 0 is the default case's own settings (the variant figure5_band, the reference).
TEST(SearchSpace, TheFocusedSpaceStartsAtFigure5Band) {
  const SearchSpace s = reference_space("focused-space.json");
  EXPECT_EQ(s.size(), 216u);
  EXPECT_EQ(case_combination(s, default_case()), std::optional<std::size_t>(0));
  ASSERT_EQ(s.fit.size(), 2u);
  EXPECT_EQ(s.fit[0].target, SearchTarget::metal);
  EXPECT_EQ(s.fit[1].target, SearchTarget::figure5_band);
}

// A built record: one optimization per row of the paper's Table 2, our numbers as given.
RunRecord run_at(const std::string& table, const std::string& objective, std::vector<double> theta, double optimum,
                 double initial, double at_published, double threshold) {
  RunRecord r;
  r.table = table;
  r.objective = objective;
  r.theta_deg = std::move(theta);
  r.optimum = r.best = optimum;
  r.initial = initial;
  r.threshold = threshold;
  r.at_published = at_published;
  return r;
}

// Table 2 max eta (paper: theta = (-37.2, -89.9) deg, eta 0.541): a built model whose eta is flat
// along theta2, so the paper's point with theta2 20 deg away from ours has our optimum's value to
// within CONMIN's threshold: the angle misses the 3 deg window, the optimum is value-equivalent. A
// point 2 thresholds worse is not.
TEST(SearchScores, AnAngleOffAlongAFlatDirectionIsValueEquivalent) {
  const PaperTables paper = load_paper_tables(default_paper_tables_path());
  const PaperRow& row = paper.optimization("2", "max eta");
  ASSERT_TRUE(row.theta1_deg && row.theta2_deg && row.optimum);
  const double theta1 = *row.theta1_deg, theta2 = *row.theta2_deg + 20.0;
  auto eta = [&](double t1, double) { return 0.541 - 1e-6 * (t1 - theta1) * (t1 - theta1); };  // flat in theta2
  const double threshold = 1e-4 * 0.541;  // DELFUN's default 1e-4 |F|
  CombinationRecord rec;
  rec.runs.push_back(run_at("2", "max eta", {theta1, theta2}, eta(theta1, theta2), 0.5, eta(*row.theta1_deg, *row.theta2_deg),
                            threshold));
  const CombinationScore s = score_combination(rec, paper, -1, {});
  bool theta2_scored = false;
  for (const auto& n : s.numbers)
    if (n.quantity == "theta2_deg") {
      theta2_scored = true;
      EXPECT_FALSE(n.within);  // 20 deg off
      EXPECT_NEAR(n.error, 20.0, 1e-9);
    }
  EXPECT_TRUE(theta2_scored);
  ASSERT_EQ(s.value_total, 1);
  EXPECT_EQ(s.value_within, 1);
  EXPECT_TRUE(value_equivalent(true, 0.541, 0.541 - 0.5 * threshold, threshold));
  EXPECT_FALSE(value_equivalent(true, 0.541, 0.541 - 2.0 * threshold, threshold));
  EXPECT_FALSE(value_equivalent(false, 0.1, 0.1 + 2.0 * threshold, threshold));  // min C_P: worse is larger
  EXPECT_FALSE(value_equivalent(true, 0.541, std::nan(""), threshold));
}

// Built combinations over Tables 2 and 3 with our numbers drawn at random (a model that knows
// nothing of the paper), against a paper whose numbers are random too.
std::vector<CombinationRecord> random_records(const PaperTables& paper, int n, std::uint64_t seed, int draws) {
  std::vector<CombinationRecord> out;
  for (int k = 0; k < n; ++k) {
    const PaperTables ours = null_paper(paper, {1, seed + static_cast<std::uint64_t>(k) * 7919u, 0.25}, 0);
    CombinationRecord rec;
    rec.index = static_cast<std::size_t>(k);
    for (const std::string table : {"2", "3"})
      for (const std::string objective : {"max C_T", "min C_P", "max eta"}) {
        const PaperRow& r = ours.optimization(table, objective);
        RunRecord run = run_at(table, objective, {*r.theta1_deg, *r.theta2_deg}, *r.optimum, *r.initial, *r.optimum * 0.999,
                               1e-4 * *r.optimum);
        for (int d = 0; d < draws; ++d) run.at_draws.push_back(*r.optimum * (d % 2 ? 0.9999 : 0.99));
        rec.runs.push_back(run);
      }
    out.push_back(rec);
  }
  return out;
}

// The built searches' space (one axis, Tables 2 and 3) and 10 null draws.
SearchSpace tables_2_and_3_space() {
  SearchSpace space;
  space.axes.push_back({"operating.rpm", {}});
  space.tables = {"2", "3"};
  return space;
}
SearchRunSettings ten_draws() {
  SearchRunSettings settings;
  settings.null = {10, 3, 0.25};
  return settings;
}

// The paper with one built combination's own numbers in place of the published ones.
PaperTables paper_of(const PaperTables& real, const CombinationRecord& record) {
  PaperTables own = real;
  for (auto& row : own.rows)
    for (const auto& run : record.runs)
      if (row.table == run.table && row.objective == run.objective) {
        row.theta1_deg = run.theta_deg[0];
        row.theta2_deg = run.theta_deg[1];
        row.optimum = run.optimum;
        row.initial = run.initial;
      }
  return own;
}

// The chance baseline. On 20 built searches whose published numbers are random, held-out choices
// beat the null's every draw at most at the rate chance gives (1/(D + 1) = 1/11 per comparison;
// 4 comparisons each: expected 20 x 4 / 11 = 7.3, at most 20 allowed), so no combination "explains"
// a random paper systematically; where the paper is one combination's own numbers, that combination
// is chosen and beats the null on the held-out table (the test can fail both ways).
TEST(SearchSelect, NoCombinationBeatsTheNullOnARandomPaper) {
  const PaperTables real = load_paper_tables(default_paper_tables_path());
  const SearchSpace space = tables_2_and_3_space();
  const SearchRunSettings settings = ten_draws();
  int beats = 0, comparisons = 0;
  for (std::uint64_t trial = 0; trial < 20; ++trial) {
    const PaperTables random_paper = null_paper(real, {1, 1000 + trial, 0.25}, 0);
    const auto records = random_records(real, 12, 50 + trial * 101, settings.null.draws);
    const SearchAnalysis a = analyse_search(records, random_paper, space, settings);
    for (const auto& h : a.held_out)
      if (h.kind == ScoreKind::within_tolerance) {
        ++comparisons;
        beats += h.beats_null;
      }
  }
  EXPECT_EQ(comparisons, 40);
  EXPECT_LE(beats, 10);

  // The paper is combination 5's own numbers: chosen on Table 2, it scores every number of Table 3.
  auto records = random_records(real, 12, 50, settings.null.draws);
  const PaperTables own = paper_of(real, records[5]);
  const SearchAnalysis a = analyse_search(records, own, space, settings);
  ASSERT_FALSE(a.held_out.empty());
  EXPECT_EQ(a.held_out[0].chosen, 5u);
  EXPECT_TRUE(a.held_out[0].beats_null);
}

// The held-out choice against a reference combination on the same numbers. The paper is combination
// 5's own numbers: chosen on Table 2, it has every held-out number of Table 3 that it and the
// reference (combination 7, random) both score within tolerance, the reference fewer; against
// itself as the reference it cannot win.
TEST(SearchSelect, TheHeldOutChoiceIsComparedWithTheReferenceOnTheSameNumbers) {
  const PaperTables real = load_paper_tables(default_paper_tables_path());
  const SearchSpace space = tables_2_and_3_space();
  const SearchRunSettings settings = ten_draws();
  auto records = random_records(real, 12, 50, settings.null.draws);
  const PaperTables own = paper_of(real, records[5]);
  const SearchAnalysis a = analyse_search(records, own, space, settings, 7);
  ASSERT_TRUE(a.reference.has_value());
  const HeldOut& h = a.held_out[0];  // within tolerance, chosen on Table 2
  ASSERT_EQ(h.chosen, 5u);
  EXPECT_GT(h.same_numbers, 0);
  EXPECT_LE(h.same_numbers, std::min(h.held_out.total, h.reference_held_out.total));
  EXPECT_EQ(h.chosen_within, h.same_numbers);
  EXPECT_LT(h.reference_within, h.chosen_within);
  EXPECT_TRUE(h.beats_reference);
  const SearchAnalysis self = analyse_search(records, own, space, settings, 5);
  EXPECT_EQ(self.held_out[0].chosen_within, self.held_out[0].reference_within);
  EXPECT_FALSE(self.held_out[0].beats_reference);
  EXPECT_FALSE(analyse_search(records, own, space, settings, 99).reference.has_value());  // no such combination

  // With three tables each score also has the reverse splits, chosen on two tables, scored on the
  // third: the choice on Tables 2+3 is combination 5 again (Table 1 has no numbers here).
  EXPECT_EQ(a.held_out.size(), 4u);  // two tables: Table 2, Table 3 per score
  SearchSpace three = space;
  three.tables = {"1", "2", "3"};
  const SearchAnalysis r = analyse_search(records, own, three, settings, 7);
  ASSERT_EQ(r.held_out.size(), 12u);
  EXPECT_EQ(r.held_out[3].chosen_on, (std::vector<std::string>{"2", "3"}));
  EXPECT_EQ(r.held_out[3].scored_on, (std::vector<std::string>{"1"}));
  EXPECT_EQ(r.held_out[3].chosen, 5u);
  EXPECT_EQ(r.held_out[5].chosen_on, (std::vector<std::string>{"1", "2"}));
}

// Every number of a record reads back from its journal line to the same bits (NaN as NaN).
TEST(SearchJournal, RecordsReadBackToTheSameBits) {
  CombinationRecord r;
  r.index = 7;
  r.settings = "laminate.order=midplane_first";
  r.fitted = {{"propeller.chord_scale", 0.1 + 0.2}, {"airfoil.cd_scale", 2.7182818284590452}};
  r.fit_residual = 1.0 / 3.0;
  r.runs.push_back(run_at("2", "max C_T", {-22.123456789012345, 1e-300}, 0.046712345678901234, 0.035, std::nan(""), 4.6e-6));
  r.runs[0].at_draws = {0.0441, std::nan("")};
  const CombinationRecord back = record_from_json(nlohmann::json::parse(record_json(r).dump()));
  EXPECT_EQ(record_json(back).dump(), record_json(r).dump());
  EXPECT_EQ(back.fitted[0].second, 0.1 + 0.2);
  EXPECT_EQ(back.runs[0].theta_deg[0], -22.123456789012345);
  EXPECT_TRUE(std::isnan(back.runs[0].at_published));
  EXPECT_TRUE(std::isnan(back.runs[0].at_draws[1]));
}

}  // namespace
}  // namespace propopt
