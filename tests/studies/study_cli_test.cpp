// `propopt study sensitivity` through the real executable: an unknown setting is bad input (exit 2,
// the option named, nothing written); one setting writes the baseline's and the setting's rows of
// every published quantity with the documented columns.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.hpp"

namespace {

TEST(StudySensitivityCli, UnknownSettingIsBadInput) {
  const legacy::TempDir tmp("study-bad");
  const auto dir = tmp / "out";
  std::string out;
  EXPECT_EQ(run_propopt("study sensitivity --settings rpm,colour --out " + dir.string(), &out), 2) << out;
  EXPECT_NE(out.find("--settings: 'colour' is not one of"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(StudySensitivityCli, OneSettingWritesEveryPublishedQuantity) {
  const legacy::TempDir tmp("study-tip");
  const auto dir = tmp / "out";
  std::string out;
  ASSERT_EQ(run_propopt("study sensitivity --settings tip_loss --no-figures --quiet --out " + dir.string(), &out), 0) << out;
  std::ifstream csv(dir / "sensitivity.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header, "setting,value,table,objective,quantity,computed");
  int baseline = 0, varied = 0, pct = 0;
  while (std::getline(csv, line)) {
    baseline += line.rfind("baseline,", 0) == 0;
    varied += line.rfind("tip_loss,false,", 0) == 0;
    pct += line.find(",pct_change,") != std::string::npos;
  }
  // 9 optimizations x (angles + optimum, initial, % change): 3 x 4 + 6 x 5 = 42, plus 9 Fig. 5 rows.
  EXPECT_EQ(baseline, 51);
  EXPECT_EQ(varied, 51);
  EXPECT_EQ(pct, 18);
}

}  // namespace
