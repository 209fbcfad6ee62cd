// `propopt conmin` against the legacy Fortran CONMIN runs of reference/conmin-legacy/ (every
// public case, as-written and promoted builds): the call trace has the same requests in the same
// order with x, obj and g equal to 1e-10 relative (calls.csv, calls.r8.csv), the finals and the
// counts equal result.json / result.r8.json, and report.txt equals the legacy printout
// legacy-output*.txt line by line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <ostream>
#include <string>

#include "cli_run.hpp"
#include "legacy_reference.hpp"

namespace {

using nlohmann::json;

const std::filesystem::path kLegacy = std::filesystem::path(PROPOPT_SOURCE_DIR) / "reference/conmin-legacy";
constexpr double kRelativeTolerance = 1e-10;  // agreement with the legacy trace: 1e-10 relative

struct LegacyBuild {
  std::string name;  // case folder
  bool r8;           // promoted build (--constants double)
  std::string suffix() const { return r8 ? ".r8" : ""; }
  std::string constants() const { return r8 ? "double" : "legacy"; }
};

void PrintTo(const LegacyBuild& c, std::ostream* os) { *os << c.name << (c.r8 ? " (r8)" : " (as written)"); }

std::vector<LegacyBuild> all_case_builds() {
  std::vector<LegacyBuild> out;
  for (const auto& name : legacy::legacy_case_names(kLegacy)) {
    out.push_back({name, false});
    out.push_back({name, true});
  }
  return out;
}

std::string build_name(const testing::TestParamInfo<LegacyBuild>& param_info) {
  return param_info.param.name + (param_info.param.r8 ? "_r8" : "_legacy");
}

json read_json(const std::filesystem::path& path) { return json::parse(legacy::read_text(path)); }

void expect_values_close(const std::vector<double>& actual, const std::vector<double>& expected,
                         const std::string& what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  for (std::size_t i = 0; i < actual.size(); ++i)
    EXPECT_TRUE(legacy::close_relative(actual[i], expected[i], kRelativeTolerance))
        << what << "[" << i << "]: " << actual[i] << " vs legacy " << expected[i];
}

void expect_trace_matches(const legacy::Trace& actual, const legacy::Trace& expected) {
  ASSERT_EQ(actual.ndv, expected.ndv);
  ASSERT_EQ(actual.ncon, expected.ncon);
  ASSERT_EQ(actual.rows.size(), expected.rows.size()) << "number of requests";
  for (std::size_t k = 0; k < actual.rows.size(); ++k) {
    const auto& a = actual.rows[k];
    const auto& e = expected.rows[k];
    const std::string where = "call " + std::to_string(e.call);
    ASSERT_EQ(a.kind, e.kind) << where;
    EXPECT_EQ(a.call, e.call);
    EXPECT_EQ(a.infog, e.infog) << where;
    EXPECT_EQ(a.iter, e.iter) << where;
    expect_values_close(a.x, e.x, where + " x");
    expect_values_close({a.obj}, {e.obj}, where + " obj");
    expect_values_close(a.g, e.g, where + " g");
  }
}

std::vector<double> doubles(const json& j) { return j.get<std::vector<double>>(); }

void expect_result_matches(const json& actual, const json& expected) {
  expect_values_close(doubles(actual["final"]["x"]), doubles(expected["final"]["x"]), "final x");
  expect_values_close({actual["final"]["obj"].get<double>()}, {expected["final"]["obj"].get<double>()}, "final obj");
  expect_values_close(doubles(actual["final"]["g"]), doubles(expected["final"]["g"]), "final g");
  for (const char* count : {"iterations", "n_obj_calls", "n_obj_calls_for_finite_difference", "n_grad_calls"})
    EXPECT_EQ(actual[count], expected[count]) << count;
  for (const char* counter : {"NCAL1_function_evaluations", "NCAL2_gradient_evaluations"})
    EXPECT_EQ(actual["conmin_counters"][counter], expected["conmin_counters"][counter]) << counter;
  EXPECT_EQ(actual["termination"], expected["termination"]);
}

class LegacyRun : public testing::TestWithParam<LegacyBuild> {};

TEST_P(LegacyRun, TraceFinalsAndCountsMatchLegacy) {
  const auto& c = GetParam();
  legacy::TempDir tmp("legacy-run");
  const auto out = tmp / "out";
  const auto run = legacy::run_propopt("conmin " + legacy::quoted(kLegacy / c.name / "problem.json") + " --out " +
                                       legacy::quoted(out) + " --constants " + c.constants());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  expect_trace_matches(legacy::read_trace(out / "trace.csv"),
                       legacy::read_trace(kLegacy / c.name / ("calls" + c.suffix() + ".csv")));
  expect_result_matches(read_json(out / "result.json"),
                        read_json(kLegacy / c.name / ("result" + c.suffix() + ".json")));
}

INSTANTIATE_TEST_SUITE_P(PublicCases, LegacyRun, testing::ValuesIn(all_case_builds()), build_name);

// The comparison can tell the builds apart: reference/conmin-legacy/README.md, hs21_analytic
// needs 13 objective calls as written and 4 in the promoted build; the command does the same.
TEST(LegacyBuilds, Hs21AnalyticNeedsThirteenObjectiveCallsAsWrittenAndFourPromoted) {
  for (const auto& [constants, calls] : {std::pair{"legacy", 13}, std::pair{"double", 4}}) {
    legacy::TempDir tmp("legacy-builds");
    const auto out = tmp / "out";
    const auto run = legacy::run_propopt("conmin " + legacy::quoted(kLegacy / "hs21_analytic/problem.json") +
                                         " --out " + legacy::quoted(out) + " --constants " + constants);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_EQ(read_json(out / "result.json")["n_obj_calls"], calls) << constants;
  }
}

// --- report.txt against the legacy printout -------------------------------------------------

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) out.push_back(line);
  return out;
}

// The reference runs passed the array dimensions N1..N5 of their drivers, which the legacy
// report prints; a problem file leaves them to be derived. The test gives the run the same
// dimensions (from result.json "parameters"), in a copy of the problem file.
std::filesystem::path problem_with_reference_dimensions(const LegacyBuild& c, const legacy::TempDir& tmp) {
  auto problem = read_json(kLegacy / c.name / "problem.json");
  const auto parameters = read_json(kLegacy / c.name / ("result" + c.suffix() + ".json"))["parameters"];
  for (const char* n : {"N1", "N2", "N3", "N4", "N5"}) problem["options"][n] = parameters[n];
  const auto path = tmp / "problem.json";
  std::ofstream(path) << problem.dump(1);
  return path;
}

struct ReportCase {
  LegacyBuild build;
  int iprint;
  std::string file;
};

void PrintTo(const ReportCase& c, std::ostream* os) { *os << c.build.name << "/" << c.file; }

class LegacyReport : public testing::TestWithParam<ReportCase> {};

TEST_P(LegacyReport, ReportEqualsLegacyPrintoutLineByLine) {
  const auto& p = GetParam();
  legacy::TempDir tmp("legacy-report");
  const auto problem = problem_with_reference_dimensions(p.build, tmp);
  const auto out = tmp / "out";
  const auto run = legacy::run_propopt("conmin " + legacy::quoted(problem) + " --out " + legacy::quoted(out) +
                                       " --constants " + p.build.constants() + " --iprint " + std::to_string(p.iprint));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // report.txt is the legacy printout followed by propopt's verdict (two blank lines, then
  // "     VERDICT (propopt: ..."): the legacy part must equal the Fortran's, line for line.
  const auto report = legacy::read_text(out / "report.txt");
  const auto verdict_at = report.find("\n\n     VERDICT (propopt");
  ASSERT_NE(verdict_at, std::string::npos) << "no verdict after the legacy text";
  const auto actual = lines_of(report.substr(0, verdict_at));
  const auto expected = lines_of(legacy::read_text(kLegacy / p.build.name / p.file));
  std::size_t differences = 0;
  for (std::size_t i = 0; i < std::max(actual.size(), expected.size()); ++i) {
    const auto a = i < actual.size() ? actual[i] : "<missing>";
    const auto e = i < expected.size() ? expected[i] : "<missing>";
    if (a != e && ++differences <= 5)
      ADD_FAILURE() << p.file << " line " << i + 1 << "\n  legacy: " << e << "\n  port:   " << a;
  }
  EXPECT_EQ(differences, 0u);
}

std::vector<ReportCase> report_cases() {
  std::vector<ReportCase> out;
  for (const auto& b : all_case_builds()) out.push_back({b, 5, "legacy-output" + b.suffix() + ".txt"});
  for (const auto& [name, iprint] : {std::pair{"manual_ex1_rosen_suzuki_fd", 2},
                                     {"manual_ex2_rosen_suzuki_analytic", 1}, {"manual_ex3_three_bar_truss", 1}})
    for (const bool r8 : {false, true}) {
      const LegacyBuild b{name, r8};
      out.push_back({b, iprint, "legacy-output-manual-iprint" + std::to_string(iprint) + b.suffix() + ".txt"});
    }
  return out;
}

INSTANTIATE_TEST_SUITE_P(PublicCases, LegacyReport, testing::ValuesIn(report_cases()),
                         [](const testing::TestParamInfo<ReportCase>& param_info) {
                           const auto& c = param_info.param;
                           return c.build.name + (c.build.r8 ? "_r8" : "_legacy") + "_iprint" + std::to_string(c.iprint);
                         });

}  // namespace
