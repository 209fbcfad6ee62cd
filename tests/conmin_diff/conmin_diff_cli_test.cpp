// `propopt conmin-diff`: exit 0 for the same run, 1 for different runs, 2 for bad input; and a
// fresh `propopt conmin` trace of manual Example 2 against the legacy calls.csv.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "cli_run.hpp"

namespace {

const std::string kRef = "reference/conmin-legacy/";

TEST(ConminDiffCommand, SameTraceExitsZero) {
  const auto r = legacy::run_propopt("conmin-diff " + kRef + "tp37/calls.csv " + kRef +
                                     "tp37/calls.csv");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("same within tolerance"), std::string::npos) << r.output;
}

TEST(ConminDiffCommand, DifferentRunsExitOneAndNameTheFirstDivergence) {
  // The as-written and the promoted (r8) builds of HS35 with finite differences take 6 and 11
  // iterations (reference/conmin-legacy/README.md): their printouts part early.
  const auto r = legacy::run_propopt("conmin-diff " + kRef + "hs35_fd/legacy-output.txt " + kRef +
                                     "hs35_fd/legacy-output.r8.txt");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("first divergence: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("differ: "), std::string::npos) << r.output;
}

TEST(ConminDiffCommand, FreshPortTraceMatchesTheLegacyCalls) {
  legacy::TempDir out("conmin-diff");
  const auto run = legacy::run_propopt("conmin " + kRef +
                                       "manual_ex2_rosen_suzuki_analytic/problem.json --out " +
                                       legacy::quoted(out / "run"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto r = legacy::run_propopt("conmin-diff " + legacy::quoted(out / "run" / "trace.csv") +
                                     " " + kRef + "manual_ex2_rosen_suzuki_analytic/calls.csv");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(ConminDiffCommand, LegacyPrintoutAndPropoptsReportOfTheSameRunAreTheSame) {
  // TP37 at IPRINT = 5: the legacy printout against report.txt of `propopt conmin --iprint 5` on
  // its problem file, with the legacy driver's array dimensions N1..N5 (printed in the heading).
  legacy::TempDir out("conmin-diff-verdict");
  std::ifstream in(kRef + "tp37/problem.json");
  std::stringstream text;
  text << in.rdbuf();
  std::string problem = text.str();
  const std::string options = "\"options\": {";
  problem.replace(problem.find(options), options.size(),
                  options + "\"N1\": 5, \"N2\": 8, \"N3\": 5, \"N4\": 5, \"N5\": 10, ");
  std::ofstream(out / "tp37.json") << problem;
  const auto run = legacy::run_propopt("conmin " + legacy::quoted(out / "tp37.json") + " --iprint 5 --out " +
                                       legacy::quoted(out / "run"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string files = kRef + "tp37/legacy-output.txt " + legacy::quoted(out / "run" / "report.txt");
  const auto r = legacy::run_propopt("conmin-diff " + files);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("propopt's VERDICT block: A: none, B: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("left out of the comparison"), std::string::npos) << r.output;
  const auto with_verdict = legacy::run_propopt("conmin-diff --compare-verdict " + files);
  EXPECT_EQ(with_verdict.exit_code, 1) << with_verdict.output;
  EXPECT_NE(with_verdict.output.find("first divergence: verdict: "), std::string::npos) << with_verdict.output;
}

TEST(ConminDiffCommand, BadInputExitsTwo) {
  const auto missing = legacy::run_propopt("conmin-diff no-such-file.txt " + kRef + "tp37/calls.csv");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("cannot be read"), std::string::npos) << missing.output;
  const auto kinds = legacy::run_propopt("conmin-diff " + kRef + "tp37/calls.csv " + kRef +
                                         "tp37/legacy-output.txt");
  EXPECT_EQ(kinds.exit_code, 2) << kinds.output;
  const auto tol = legacy::run_propopt("conmin-diff --rtol -1 " + kRef + "tp37/calls.csv " + kRef +
                                       "tp37/calls.csv");
  EXPECT_EQ(tol.exit_code, 2) << tol.output;
  EXPECT_NE(tol.output.find("--rtol"), std::string::npos) << tol.output;
  for (const char* value : {"inf", "nan", "-1e-3"}) {
    const auto atol = legacy::run_propopt(std::string("conmin-diff --atol ") + value + " " + kRef +
                                          "tp37/legacy-output.txt " + kRef + "tp37/legacy-output.txt");
    EXPECT_EQ(atol.exit_code, 2) << atol.output;
    EXPECT_NE(atol.output.find("--atol must be a finite number >= 0"), std::string::npos) << atol.output;
  }
}

}  // namespace
