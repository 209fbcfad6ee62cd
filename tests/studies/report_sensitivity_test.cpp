// report.md's Sensitivity section (`propopt reproduce --sensitivity`): its cells are the swings of
// the rows sensitivity.csv is written from (a built study: Table 2 max C_T's % change 46.7 at the
// baseline, rpm 700 -> 30.2 and 1600 -> 71.3; theta1 -31.1 -> -25 and -40), and without the study
// report.md says in one line how to get it.
#include <gtest/gtest.h>

#include "propopt/studies/paper/report_sensitivity.hpp"

namespace propopt {
namespace {

SensitivityResult built_study() {
  SensitivityResult r;
  r.rows = {{"baseline", "", "2", "max C_T", "pct_change", 46.7},
            {"baseline", "", "2", "max C_T", "theta1_deg", -31.1},
            {"baseline", "", "2", "max C_T", "theta2_deg", -7.59},
            {"rpm", "700", "2", "max C_T", "pct_change", 30.2},
            {"rpm", "700", "2", "max C_T", "theta1_deg", -25.0},
            {"rpm", "700", "2", "max C_T", "theta2_deg", -7.59},
            {"rpm", "1600", "2", "max C_T", "pct_change", 71.3},
            {"rpm", "1600", "2", "max C_T", "theta1_deg", -40.0},
            {"rpm", "1600", "2", "max C_T", "theta2_deg", -10.0}};
  return r;
}

TEST(ReportSensitivity, CellsAreTheSwingsOfTheCsvRows) {
  const SensitivityResult study = built_study();
  EXPECT_EQ(swing_cell(study.rows, "rpm", "2", "max C_T", "pct_change", propopt_common::signed_significant(3)), "-16.5 .. +24.6");
  EXPECT_EQ(swing_cell(study.rows, "rpm", "2", "max C_T", "theta1_deg", propopt_common::signed_significant(3)), "-8.9 .. +6.1");
  EXPECT_EQ(swing_cell(study.rows, "rpm", "3", "max C_T", "pct_change", propopt_common::signed_significant(3)), "n/a");
  SensitivityResult one = study;
  one.rows.resize(6);  // rpm 700 only: one number
  EXPECT_EQ(swing_cell(one.rows, "rpm", "2", "max C_T", "pct_change", propopt_common::signed_significant(3)), "-16.5");
  const std::string md = sensitivity_section(study, "calibrated");
  EXPECT_NE(md.find("## Sensitivity"), std::string::npos);
  EXPECT_NE(md.find("around variant `calibrated`"), std::string::npos);
  EXPECT_NE(md.find("| `rpm` | 700, 1600 |"), std::string::npos) << md;
  EXPECT_NE(md.find("-16.5 .. +24.6"), std::string::npos) << md;
  EXPECT_NE(md.find("-8.9 .. +6.1 / -2.41 .. +0"), std::string::npos) << md;
  EXPECT_NE(md.find("| baseline | |"), std::string::npos) << md;
}

TEST(ReportSensitivity, WithoutTheStudyOneLineSaysHowToGetIt) {
  const std::string md = sensitivity_section(std::nullopt, "");
  EXPECT_NE(md.find("`propopt reproduce --sensitivity[=VARIANT]`"), std::string::npos);
  EXPECT_EQ(std::count(md.begin(), md.end(), '\n'), 4);  // heading, blank, the line, blank
}

}  // namespace
}  // namespace propopt
