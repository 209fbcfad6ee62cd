// `propopt study sensitivity` through the real executable: an unknown setting is bad input (exit 2,
// the option named, nothing written); one setting writes the baseline's and the setting's rows of
// every published quantity with the documented columns.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_run.hpp"

namespace {

int run(const std::string& args, std::string* output) {
  const legacy::CliResult r = legacy::run_propopt(args);
  *output += r.output;
  return r.exit_code;
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("propopt_study_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(StudySensitivityCli, UnknownSettingIsBadInput) {
  const auto dir = fresh_dir("bad");
  std::string out;
  EXPECT_EQ(run("study sensitivity --settings rpm,colour --out " + dir.string(), &out), 2) << out;
  EXPECT_NE(out.find("--settings: 'colour' is not one of"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(StudySensitivityCli, OneSettingWritesEveryPublishedQuantity) {
  const auto dir = fresh_dir("tip");
  std::string out;
  ASSERT_EQ(run("study sensitivity --settings tip_loss --no-figures --quiet --out " + dir.string(), &out), 0) << out;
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
  std::filesystem::remove_all(dir);
}

}  // namespace
