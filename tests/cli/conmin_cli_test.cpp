// `propopt conmin` through the real executable: every kind of bad input exits with code 2, a
// message naming the field, and no output file in DIR; a NaN during the run exits with code 3
// after writing the outputs with the reason "analysis failed" and the last good design; the
// shipped teaching examples (reference/examples/) run as their README says.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <ostream>
#include <string>

#include "cli_run.hpp"
#include "legacy_reference.hpp"

namespace {

using nlohmann::json;

const std::filesystem::path kSource(PROPOPT_SOURCE_DIR);

std::size_t files_in(const std::filesystem::path& dir) {
  if (!std::filesystem::exists(dir)) return 0;
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) n += entry.is_regular_file() ? 1 : 0;
  return n;
}

// A small valid problem (HS21-like, NFDG=1) that each bad-input case breaks in one place.
const char* kValid = R"J({
  "variables": [{"name": "x1", "initial": 2, "lower": 2, "upper": 50},
                {"name": "x2", "initial": -1, "lower": -50, "upper": 50}],
  "objective": {"expression": "0.01*x1^2 + x2^2 - 100", "gradient": ["0.02*x1", "2*x2"]},
  "constraints": [{"expression": "1 - x1 + 0.1*x2", "gradient": ["-1", "0.1"], "linear": true}],
  "options": {"NFDG": 1, "ITMAX": 50}
})J";

struct BadInput {
  std::string label;
  std::string file_text;      // written to problem.json ("" = do not write it)
  std::string extra_args;     // appended to the command line
  std::string message_part;   // must appear in the output
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.label; }

class ConminBadInput : public testing::TestWithParam<BadInput> {};

TEST_P(ConminBadInput, ExitsTwoNamingTheFieldAndWritesNothing) {
  const auto& c = GetParam();
  legacy::TempDir tmp("conmin-bad");
  const auto problem = tmp / "problem.json";
  if (!c.file_text.empty()) std::ofstream(problem) << c.file_text;
  const auto out = tmp / "out";
  const auto run = legacy::run_propopt("conmin " + legacy::quoted(problem) + " --out " + legacy::quoted(out) + " " + c.extra_args);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(c.message_part), std::string::npos) << run.output;
  EXPECT_EQ(files_in(out), 0u) << "output files left in " << out;
}

std::string edited(const std::string& from, const std::string& to) {
  std::string s = kValid;
  const auto at = s.find(from);
  if (at == std::string::npos) throw std::logic_error("no \"" + from + "\" in the valid problem");
  return s.replace(at, from.size(), to);
}

const BadInput kBadInputs[] = {
    {"MissingFile", "", "", "does not exist"},
    {"MalformedJson", std::string(kValid).substr(0, 60), "", "not valid JSON"},
    {"UnknownOptionName", edited("\"ITMAX\"", "\"ITMAXX\""), "", "options.ITMAXX: unknown option name"},
    {"OptionOutOfRange", edited("\"NFDG\": 1", "\"NFDG\": 4"), "", "options.NFDG: 4 is outside the allowed range [0, 2]"},
    {"NoDesignVariables", R"J({"variables": [], "objective": {"expression": "1"}})J", "", "NDV = 0"},
    {"LowerAboveUpper", edited("\"lower\": -50, \"upper\": 50", "\"lower\": 5, \"upper\": 4"), "",
     "variables[1] (x2): lower 5 > upper 4"},
    {"ExpressionDoesNotParse", edited("1 - x1 + 0.1*x2", "1 - x1 + *x2"), "", "constraints[0].expression: cannot parse"},
    {"UnknownVariable", edited("0.02*x1", "0.02*x3"), "", "objective.gradient[0]: \"0.02*x3\" names an unknown variable \"x3\""},
    {"GradientOfWrongLength", edited("[\"-1\", \"0.1\"]", "[\"-1\"]"), "",
     "constraints[0].gradient: has 1 entries, expected 2"},
    {"GradientMissingForNfdg1", edited(", \"gradient\": [\"-1\", \"0.1\"]", ""), "",
     "constraints[0].gradient: missing: NFDG=1 needs every constraint gradient"},
    {"NanAtInitialPoint", edited("0.01*x1^2 + x2^2 - 100", "sqrt(x2)"), "", "objective.expression: \"sqrt(x2)\" is NaN at the initial point"},
    {"InfAtInitialPoint", edited("1 - x1 + 0.1*x2", "1/(x1-2)"), "", "constraints[0].expression: \"1/(x1-2)\" is +Inf at the initial point"},
    {"UnknownTopLevelKey", edited("\"options\"", "\"option\""), "", "option is not a known key (allowed: constraints, description"},
    {"BadConstantsFlag", kValid, "--constants quad", "--constants"},
    {"IprintOutOfRange", kValid, "--iprint 9", "--iprint"},
};

INSTANTIATE_TEST_SUITE_P(ConminProblemFile, ConminBadInput, testing::ValuesIn(kBadInputs),
                         [](const testing::TestParamInfo<BadInput>& param_info) { return param_info.param.label; });

// A bad run must not touch the outputs of an earlier good run in the same folder.
TEST(ConminCommand, BadInputLeavesEarlierOutputsUntouched) {
  legacy::TempDir tmp("conmin-keep");
  const auto good = tmp / "good.json";
  std::ofstream(good) << kValid;
  const auto out = tmp / "out";
  ASSERT_EQ(legacy::run_propopt("conmin " + legacy::quoted(good) + " --out " + legacy::quoted(out)).exit_code, 0);
  const auto before = legacy::read_text(out / "result.json");
  const auto bad = tmp / "bad.json";
  std::ofstream(bad) << edited("\"ITMAX\"", "\"ITMAXX\"");
  EXPECT_EQ(legacy::run_propopt("conmin " + legacy::quoted(bad) + " --out " + legacy::quoted(out)).exit_code, 2);
  EXPECT_EQ(legacy::read_text(out / "result.json"), before);
  EXPECT_EQ(files_in(out), 4u);
}

// log(x) decreases without bound as x -> 0+: from x = 1 the line search steps to x < 0, where
// log is NaN. The run stops there: exit 3, outputs written, last good design x = 1, OBJ = 0.
TEST(ConminCommand, NanDuringTheRunIsAnalysisFailedWithTheLastGoodDesign) {
  legacy::TempDir tmp("conmin-nan");
  const auto problem = tmp / "log.json";
  std::ofstream(problem) << R"J({"variables": [{"name": "x", "initial": 1}],
    "objective": {"expression": "log(x)", "gradient": ["1/x"]}, "options": {"NFDG": 1}})J";
  const auto out = tmp / "out";
  const auto run = legacy::run_propopt("conmin " + legacy::quoted(problem) + " --out " + legacy::quoted(out));
  EXPECT_EQ(run.exit_code, 3) << run.output;
  EXPECT_NE(run.output.find("NaN or Inf"), std::string::npos) << run.output;
  ASSERT_EQ(files_in(out), 4u);
  const auto result = json::parse(legacy::read_text(out / "result.json"));
  EXPECT_EQ(result["termination_reason"], "analysis failed");
  EXPECT_EQ(result["final"]["x"], json::array({1.0}));
  EXPECT_EQ(result["final"]["obj"], 0.0);
  const auto trace = legacy::read_trace(out / "trace.csv");
  ASSERT_FALSE(trace.rows.empty());
  EXPECT_LT(trace.rows.back().x[0], 0.0);
  EXPECT_TRUE(std::isnan(trace.rows.back().obj));
}

// reference/examples/README.md: each teaching example runs and ends where the legacy run ends
// (the example files are the legacy problem files with comments; finals from result.json).
class TeachingExample : public testing::TestWithParam<std::pair<std::string, std::string>> {};

TEST_P(TeachingExample, RunsAsDocumentedAndEndsAtTheLegacyOptimum) {
  const auto& [example, legacy_case] = GetParam();
  legacy::TempDir tmp("conmin-example");
  const auto out = tmp / "out";
  const auto run = legacy::run_propopt("conmin reference/examples/" + example + " --out " + legacy::quoted(out));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto actual = json::parse(legacy::read_text(out / "result.json"));
  const auto expected = json::parse(legacy::read_text(kSource / "reference/conmin-legacy" / legacy_case / "result.json"));
  EXPECT_EQ(actual["final"]["obj"], expected["final"]["obj"]);
  EXPECT_EQ(actual["final"]["x"], expected["final"]["x"]);
  EXPECT_EQ(actual["iterations"], expected["iterations"]);
}

INSTANTIATE_TEST_SUITE_P(ReferenceExamples, TeachingExample,
                         testing::Values(std::pair{"manual_ex1_rosen_suzuki.json", "manual_ex1_rosen_suzuki_fd"},
                                         std::pair{"manual_ex2_rosen_suzuki_gradients.json", "manual_ex2_rosen_suzuki_analytic"},
                                         std::pair{"manual_ex3_three_bar_truss.json", "manual_ex3_three_bar_truss"},
                                         std::pair{"tp37.json", "tp37"}),
                         [](const auto& param_info) {
                           auto name = param_info.param.first.substr(0, param_info.param.first.find('.'));
                           return name;
                         });

// The --help texts read the range table (input_ranges.hpp): the CONMIN manual's IPRINT 0..5, and
// the plate case's 1..1000 elements per direction and 1..200 plies.
TEST(CommandHelp, RangesInTheHelpAreTheValidatedOnes) {
  const auto conmin = legacy::run_propopt("conmin --help");
  EXPECT_EQ(conmin.exit_code, 0);
  EXPECT_NE(conmin.output.find("print level of report.txt in [0, 5]"), std::string::npos) << conmin.output;
  const auto plate = legacy::run_propopt("plate --help");
  EXPECT_EQ(plate.exit_code, 0);
  EXPECT_NE(plate.output.find("layup of [1, 200] angles in [-360, 360] deg"), std::string::npos) << plate.output;
  EXPECT_NE(plate.output.find("mesh of [1, 1000] span and chord elements"), std::string::npos) << plate.output;
}

}  // namespace
