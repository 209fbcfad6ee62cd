// The case on the command line: the same overrides (--laminate, --rpm, --chord-scale) on analyze
// and optimize, validated as the case file is; and a case file copied to another folder with
// absolute data paths (as `propopt reproduce` writes results/<variant>/case.json) reruns as it is.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;

nlohmann::json json_of(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// optimize --rpm 1300 --chord-scale 0.9: its initial (metal) values are those of
// analyze --metal with the same overrides at the same point (Table 3's J = 0.8, beta75 = 25).
TEST(CaseOverrides, OptimizeTakesTheRpmAndChordScaleOfAnalyze) {
  const legacy::TempDir tmp("overrides");
  const auto opt = tmp / "optimize", ana = tmp / "analyze";
  ASSERT_EQ(run_propopt("optimize --objective max-CT --rpm 1300 --chord-scale 0.9 --J 0.8 --beta75 25 --out " + opt.string()), 0);
  ASSERT_EQ(run_propopt("analyze --metal --rpm 1300 --chord-scale 0.9 --J 0.8 --beta75 25 --out " + ana.string()), 0);
  const auto o = json_of(opt / "result.json"), a = json_of(ana / "result.json");
  EXPECT_EQ(o["initial"]["CT"].get<double>(), a["CT"].get<double>());
  EXPECT_EQ(o["initial"]["CP"].get<double>(), a["CP"].get<double>());
}

TEST(CaseOverrides, OutOfRangeOverridesAreExitTwoWithoutOutput) {
  const legacy::TempDir tmp("overrides-bad");
  const auto dir = tmp / "out";
  EXPECT_EQ(run_propopt("optimize --objective max-CT --rpm -5 --out " + dir.string()), 2);
  EXPECT_EQ(run_propopt("optimize --objective max-CT --chord-scale 20 --out " + dir.string()), 2);
  EXPECT_EQ(run_propopt("analyze --rpm 0 --out " + dir.string()), 2);
  EXPECT_FALSE(fs::exists(dir));
}

// The default case written to a temporary folder with its data paths made absolute gives the
// default case's result.json number for number.
TEST(CaseOverrides, ACaseWithAbsoluteDataPathsRerunsFromAnotherFolder) {
  const legacy::TempDir tmp("overrides-moved");
  const auto moved = tmp / "moved", here = tmp / "here", there = tmp / "there";
  fs::create_directories(moved);
  std::ofstream(moved / "case.json") << legacy::default_case_with_absolute_paths().dump(2);
  ASSERT_EQ(run_propopt("analyze --J 0.5 --values -22.5 --out " + here.string()), 0);
  ASSERT_EQ(run_propopt("analyze " + (moved / "case.json").string() + " --J 0.5 --values -22.5 --out " + there.string()), 0);
  auto a = json_of(here / "result.json"), b = json_of(there / "result.json");
  for (auto* j : {&a, &b}) {
    j->erase("seconds");
    j->erase("case");
  }
  EXPECT_EQ(a, b);
}

}  // namespace
