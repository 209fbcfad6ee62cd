// The case on the command line: the same overrides (--laminate, --rpm, --chord-scale) on analyze
// and optimize, validated as the case file is; and a case file copied to another folder with
// absolute data paths (as `propopt reproduce` writes results/<variant>/case.json) reruns as it is.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;

int run(const std::string& args) { return legacy::run_propopt(args).exit_code; }

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("propopt-overrides-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

nlohmann::json json_of(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// optimize --rpm 1300 --chord-scale 0.9: its initial (metal) values are those of
// analyze --metal with the same overrides at the same point (Table 3's J = 0.8, beta75 = 25).
TEST(CaseOverrides, OptimizeTakesTheRpmAndChordScaleOfAnalyze) {
  const auto opt = fresh("optimize"), ana = fresh("analyze");
  ASSERT_EQ(run("optimize --objective max-CT --rpm 1300 --chord-scale 0.9 --J 0.8 --beta75 25 --out " + opt.string()), 0);
  ASSERT_EQ(run("analyze --metal --rpm 1300 --chord-scale 0.9 --J 0.8 --beta75 25 --out " + ana.string()), 0);
  const auto o = json_of(opt / "result.json"), a = json_of(ana / "result.json");
  EXPECT_EQ(o["initial"]["CT"].get<double>(), a["CT"].get<double>());
  EXPECT_EQ(o["initial"]["CP"].get<double>(), a["CP"].get<double>());
  fs::remove_all(opt);
  fs::remove_all(ana);
}

TEST(CaseOverrides, OutOfRangeOverridesAreExitTwoWithoutOutput) {
  const auto dir = fresh("bad");
  EXPECT_EQ(run("optimize --objective max-CT --rpm -5 --out " + dir.string()), 2);
  EXPECT_EQ(run("optimize --objective max-CT --chord-scale 20 --out " + dir.string()), 2);
  EXPECT_EQ(run("analyze --rpm 0 --out " + dir.string()), 2);
  EXPECT_FALSE(fs::exists(dir));
}

// The default case written to a temporary folder with its data paths made absolute gives the
// default case's result.json number for number.
TEST(CaseOverrides, ACaseWithAbsoluteDataPathsRerunsFromAnotherFolder) {
  const auto moved = fresh("moved"), here = fresh("here"), there = fresh("there");
  fs::create_directories(moved);
  std::ofstream(moved / "case.json") << legacy::default_case_with_absolute_paths().dump(2);
  ASSERT_EQ(run("analyze --J 0.5 --values -22.5 --out " + here.string()), 0);
  ASSERT_EQ(run("analyze " + (moved / "case.json").string() + " --J 0.5 --values -22.5 --out " + there.string()), 0);
  auto a = json_of(here / "result.json"), b = json_of(there / "result.json");
  for (auto* j : {&a, &b}) {
    j->erase("seconds");
    j->erase("case");
  }
  EXPECT_EQ(a, b);
  for (const auto& d : {moved, here, there}) fs::remove_all(d);
}

}  // namespace
