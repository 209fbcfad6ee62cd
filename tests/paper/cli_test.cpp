// `propopt optimize` and `propopt reproduce` through the real executable: bad input gets a message
// naming the field, exit code 2 and no output; a small optimization writes its three files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.hpp"

namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("propopt_paper_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

bool has_no_files(const std::filesystem::path& dir) {
  return !std::filesystem::exists(dir) || std::filesystem::is_empty(dir);
}

struct BadInput {
  const char* name;
  const char* args;     // after "--out DIR"
  const char* message;  // must appear in the output
};

class OptimizeBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(OptimizeBadInput, ExitTwoNamesTheFieldNoOutput) {
  const auto& p = GetParam();
  const auto dir = fresh_dir(p.name);
  std::string out;
  EXPECT_EQ(run_propopt(std::string(p.args) + " --out " + dir.string(), &out), 2) << out;
  EXPECT_NE(out.find(p.message), std::string::npos) << out;
  EXPECT_TRUE(has_no_files(dir));
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, OptimizeBadInput,
    ::testing::Values(
        BadInput{"objective", "optimize --objective max-thrust --laminate \"[0/90/theta]s\"", "--objective"},
        BadInput{"laminate", "optimize --objective max-CT --laminate \"[0/90/theta\"", "laminate"},
        BadInput{"no_variable", "optimize --objective max-CT --laminate \"[0/90/45]s\"", "--laminate"},
        BadInput{"J_zero", "optimize --objective max-CT --J 0", "--J must be in (0, 3]"},
        BadInput{"J_negative", "optimize --objective min-CP --J -0.5", "--J must be in (0, 3]"},
        BadInput{"start_count", "optimize --objective max-CT --laminate \"[0/90/theta1/theta2]s\" --start 10", "--start"},
        BadInput{"start_range", "optimize --objective max-CT --start 120", "--start"},
        BadInput{"case_missing", "optimize no-such-case.json --objective max-CT", "no-such-case.json"},
        BadInput{"variants", "reproduce --variants proxy,best", "--variants"},
        BadInput{"grid", "reproduce --grid 1", "--grid"},
        BadInput{"tables", "reproduce --tables 4", "--tables"},
        BadInput{"calibrate", "reproduce --calibrate tip_speed", "tip_speed"},
        BadInput{"sensitivity", "reproduce --sensitivity=best", "--sensitivity"}),
    [](const ::testing::TestParamInfo<BadInput>& param_info) { return std::string(param_info.param.name); });

// Table 1's max C_T through the command line: result.json with the optimum, the metallic initial
// value and the termination; history.csv with a header and one row per CONMIN request.
TEST(OptimizeCommand, Table1MaxCTWritesItsThreeFiles) {
  const auto dir = fresh_dir("table1");
  std::string out;
  ASSERT_EQ(run_propopt("optimize --objective max-CT --laminate \"[0/90/theta]s\" --J 0.8 --beta75 25 --out " + dir.string(), &out), 0)
      << out;
  std::ifstream in(dir / "result.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("objective"), "max-CT");
  EXPECT_TRUE(j.at("optimum_deg").contains("theta"));
  EXPECT_GE(j.at("optimum_deg").at("theta").get<double>(), -90.0);
  EXPECT_LE(j.at("optimum_deg").at("theta").get<double>(), 90.0);
  EXPECT_GT(j.at("analyses").get<int>(), 2);
  EXPECT_GT(j.at("optimum").at("CT").get<double>(), 0.0);
  // An optimizer that maximizes C_T from theta = 0 ends no lower than where it started.
  EXPECT_GE(j.at("optimum").at("CT").get<double>(), j.at("start").at("CT").get<double>());
  std::ifstream h(dir / "history.csv");
  std::string header;
  std::getline(h, header);
  EXPECT_EQ(header, "call,kind,theta_deg,obj,CT,CP,eta,infog,iter");
  EXPECT_TRUE(std::filesystem::exists(dir / "conmin_report.txt"));
  std::filesystem::remove_all(dir);
}

// The default case with its data paths made absolute and a divergence limit of 0.7 deg of elastic
// twist: [0/90/0]s (0.67 deg) passes, the designs CONMIN tries toward theta = -23 deg diverge.
std::filesystem::path case_with_divergence_limit(double limit_deg) {
  auto j = legacy::default_case_with_absolute_paths();
  j["aeroelastic"]["divergence_twist_deg"] = limit_deg;
  const auto file = fresh_dir("divergence_case").string() + ".json";
  std::ofstream(file) << j.dump(1);
  return file;
}

// A diverging analysis during the optimization: exit 3, "analysis failed", the files written with
// the last good design (the start, theta = 0), the failed analysis in history.csv as nan.
TEST(OptimizeCommand, DivergenceDuringTheRunIsAnalysisFailed) {
  const auto case_file = case_with_divergence_limit(0.7);
  const auto dir = fresh_dir("divergence");
  std::string out;
  EXPECT_EQ(run_propopt("optimize " + case_file.string() + " --objective max-CT --J 0.8 --beta75 25 --out " + dir.string(), &out), 3)
      << out;
  EXPECT_NE(out.find("analysis failed"), std::string::npos) << out;
  std::ifstream in(dir / "result.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("termination"), "analysis failed");
  EXPECT_DOUBLE_EQ(j.at("optimum_deg").at("theta").get<double>(), 0.0);
  EXPECT_NE(j.at("analysis_failure").get<std::string>().find("divergence"), std::string::npos);
  std::filesystem::remove_all(dir);
  std::filesystem::remove(case_file);
}

}  // namespace
