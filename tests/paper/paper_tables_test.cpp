// The paper's numbers are read as data (reference/paper-tables.csv), and the comparison has one row
// per published number: 33 rows a variant for Tables 1-3 plus the nine Fig. 5 statements.
#include <gtest/gtest.h>

#include "propopt/base/errors.hpp"
#include "propopt/case_formats/comparison_paper.hpp"
#include "propopt/studies/paper/comparison.hpp"

namespace propopt {
namespace {

TEST(PaperTables, Table3MaxCTIsReadFromTheCsv) {
  const auto paper = load_paper_tables(default_paper_tables_path());
  const auto& row = paper.optimization("3", "max C_T");
  EXPECT_DOUBLE_EQ(*row.theta1_deg, -57.54);  // Table 3 of the paper
  EXPECT_DOUBLE_EQ(*row.theta2_deg, -16.6);
  EXPECT_DOUBLE_EQ(*row.optimum, 0.06714);
  EXPECT_DOUBLE_EQ(*row.initial, 0.05233);
  EXPECT_DOUBLE_EQ(row.J, 0.8);
  EXPECT_DOUBLE_EQ(*row.beta075_deg, 25.0);
}

TEST(PaperTables, Table1BetaIsTheDisputedText) {
  const auto paper = load_paper_tables(default_paper_tables_path());
  const auto& row = paper.optimization("1", "max eta");
  EXPECT_DOUBLE_EQ(*row.beta075_deg, 15.0);  // the text's value; the reproduction assumes 25
  EXPECT_NE(row.beta075_text.find("25"), std::string::npos);
  EXPECT_FALSE(row.theta2_deg.has_value());
  EXPECT_DOUBLE_EQ(*row.theta1_deg, 26.8);
}

TEST(PaperTables, NineFigure5Statements) {
  const auto paper = load_paper_tables(default_paper_tables_path());
  EXPECT_EQ(paper.figure5().size(), 9u);
}

TEST(PaperTables, MalformedCsvIsBadInput) {
  EXPECT_THROW(parse_paper_tables("table,objective\n1\n"), InputError);
  EXPECT_THROW(parse_paper_tables("# only a comment\n"), InputError);
}

TEST(Comparison, ThirtyThreeRowsAVariantPlusFigure5) {
  const auto paper = load_paper_tables(default_paper_tables_path());
  std::vector<ComputedOptimization> computed;
  for (const std::string table : {"1", "2", "3"})
    for (Objective o : kAllObjectives)
      computed.push_back({table, o, table == "1" ? std::vector<double>{1.0} : std::vector<double>{1.0, 2.0}, 0.5, 0.25});
  const std::vector<ComputedFigure5> fig5{{0.45, 0.04, 0.03, 0.05}, {0.5, 0.03, 0.02, 0.04}, {0.55, 0.02, 0.01, 0.03}};
  const auto rows = compare_with_paper("proxy", paper, computed, fig5);
  EXPECT_EQ(rows.size(), 33u + 9u);
  // Table 2, min C_P, theta2: published 22.96, computed 2.0, difference computed - published.
  bool found = false;
  for (const auto& r : rows)
    if (r.table == "2" && r.objective == "min C_P" && r.quantity == "theta2_deg") {
      found = true;
      EXPECT_DOUBLE_EQ(r.published, 22.96);
      EXPECT_DOUBLE_EQ(r.difference(), 2.0 - 22.96);
    }
  EXPECT_TRUE(found);
  const std::string csv = comparison_csv(rows);
  // The older columns keep their places; label and failed_analyses are appended after them.
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "variant,table,objective,quantity,published,computed,difference,significant,label,failed_analyses");
  EXPECT_NE(csv.find("proxy,fig5,metallic C_T,CT_J0.45,0.041,0.04,"), std::string::npos);
}

TEST(Objectives, NamesOnTheCommandLineAndInThePaper) {
  EXPECT_EQ(parse_objective("max-eta"), Objective::max_eta);
  EXPECT_EQ(paper_name(Objective::min_CP), "min C_P");
  EXPECT_THROW(parse_objective("max-thrust"), InputError);
  // Table 2 max C_T: 0.05136 against 0.035 is the paper's 46.75 % (recomputed 46.74 %).
  EXPECT_NEAR(improvement_percent(Objective::max_CT, 0.035, 0.05136), 46.74, 0.01);
  // Table 2 min C_P: 0.01976 against 0.023 is a 14.09 % reduction.
  EXPECT_NEAR(improvement_percent(Objective::min_CP, 0.023, 0.01976), 14.09, 0.01);
}

}  // namespace
}  // namespace propopt
