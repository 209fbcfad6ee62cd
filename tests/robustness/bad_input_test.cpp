// Every kind of bad input (docs/cli.md: input rules and limits), one test each: `propopt` exits
// with 2 (bad input) and its message names the field (file and key, or option) and the allowed
// range or limit, never an "internal error", a crash, a NaN written as a result, or gigabytes
// read or allocated first.
// The inputs are edits of the shipped cases (reference/) written into a temporary folder.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kExitInput = 2;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// `text` with its first `from` replaced by `to` (the test fails if `from` is not there).
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "the fixture has no " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

class BadInput : public ::testing::Test {
 protected:
  legacy::TempDir dir{"robustness"};

  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  }
  // The default coupled case (reference/cases/default.json) with absolute data paths, as text,
  // its rpm 777 and E11 1.53e11 so that a text edit finds them.
  static json coupled_json() {
    json j = legacy::default_case_with_absolute_paths();
    j["operating"]["rpm"] = 777;
    j["material"]["E11"] = 1.53e11;
    return j;
  }
  static std::string coupled_case() { return coupled_json().dump(2); }
  // Its blade-element part: the case of `propopt bem`.
  static std::string bem_case() {
    json j = coupled_json();
    json b;
    for (const char* k : {"propeller", "airfoil", "operating", "analysis"}) b[k] = j[k];
    return b.dump(2);
  }
  static std::string plate_case() { return read_text(fs::path(PROPOPT_SOURCE_DIR) / "reference/fe-benchmarks/plate-example.json"); }
  static std::string problem() { return read_text(fs::path(PROPOPT_SOURCE_DIR) / "reference/examples/tp37.json"); }

  // Runs `propopt <command> <file> <options> --out DIR/out`; expects exit 2, every fragment in
  // the message, no "internal error" and nothing written.
  void expect_rejected(const std::string& command, const fs::path& file, const std::vector<std::string>& fragments,
                       const std::string& options = "") {
    const auto out = dir / "out";
    const auto r = legacy::run_propopt(command + " " + legacy::quoted(file) + " " + options + " --out " + legacy::quoted(out));
    EXPECT_EQ(r.exit_code, kExitInput) << r.output;
    for (const auto& f : fragments) EXPECT_NE(r.output.find(f), std::string::npos) << "no '" << f << "' in: " << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out / "result.json")) << "a rejected input must write nothing";
  }
  // The options a subcommand requires besides its file.
  static std::string options_of(const std::string& command) { return command == "optimize" ? "--objective max-CT" : ""; }
  void expect_option_rejected(const std::string& arguments, const std::vector<std::string>& fragments) {
    const auto r = legacy::run_propopt(arguments + " --out " + legacy::quoted(dir / "out"));
    EXPECT_EQ(r.exit_code, kExitInput) << r.output;
    for (const auto& f : fragments) EXPECT_NE(r.output.find(f), std::string::npos) << "no '" << f << "' in: " << r.output;
  }
};

// 150,000 nested brackets overflowed the stack in a recursive copy: refused while parsing.
TEST_F(BadInput, DeepNestingIsRefusedWhileParsing) {
  const std::string deep = std::string(150000, '[') + std::string(150000, ']');
  const auto file = write("deep.json", edited(coupled_case(), "{", "{\"notes\": " + deep + ","));
  for (const char* command : {"analyze", "sweep", "optimize"})
    expect_rejected(command, file, {file.string(), "notes[0]", "nested deeper than 64 levels"}, options_of(command));
}

// muparser aborted (its error is no std::exception) on a name over 100 characters.
TEST_F(BadInput, LongVariableNameIsRefusedByLength) {
  const auto file = write("p.json", edited(problem(), "\"x1\"", "\"" + std::string(101, 'x') + "\""));
  expect_rejected("conmin", file, {"variables[0].name", "101 characters", "limit of 64"});
}

// 1e999 is beyond double: nlohmann's out_of_range was an internal error (exit 1).
TEST_F(BadInput, NumberBeyondDoubleInACaseFileNamesTheKey) {
  const auto file = write("c.json", edited(coupled_case(), "777", "1e999"));
  expect_rejected("analyze", file, {"operating.rpm", "beyond the range of a double"});
}

TEST_F(BadInput, NumberBeyondDoubleInAProblemFileNamesTheKey) {
  const auto file = write("p.json", edited(problem(), "\"ITMAX\": 100", "\"ITMAX\": 1e999"));
  expect_rejected("conmin", file, {"options.ITMAX", "beyond the range of a double"});
}

// The range parser converted a huge step count to an integer (undefined behaviour) and so
// bypassed its limit: the count is checked as a double first.
TEST_F(BadInput, HugeRangeIsRefusedBeforeConversion) {
  expect_option_rejected("sweep --theta=-1e308:1:5", {"--theta", "-1e308:1:5", "limit of 100000"});
}

TEST_F(BadInput, SubnormalStepIsRefusedBeforeConversion) {
  expect_option_rejected("sweep --theta 0:1:1e-320", {"--theta", "0:1:1e-320", "limit of 100000"});
}

// N3 = 1e9 asked CONMIN for tens of GB: refused from the bytes its arrays need.
TEST_F(BadInput, ConminArrayDimensionIsRefusedByBytes) {
  const auto file = write("p.json", edited(problem(), "\"ITMAX\": 100", "\"ITMAX\": 100, \"N3\": 1e9"));
  expect_rejected("conmin", file, {"N1..N5", "NDV = 3", "GB of memory", "limit 1.07 GB", "--allow-large"});
}

// The same dimensions in a case's optimization block reached CONMIN through `propopt optimize`.
TEST_F(BadInput, ConminArrayDimensionOfACaseIsRefusedByBytes) {
  json c = coupled_json();
  c["optimization"] = {{"conmin", {{"N3", 1e9}}}};
  expect_rejected("optimize", write("c.json", c.dump()), {"optimization.conmin.N1..N5", "GB of memory"},
                  options_of("optimize"));
  c["optimization"] = {{"conmin", {{"N3", 1.5e300}}}};
  expect_rejected("optimize", write("c.json", c.dump()), {"optimization.conmin.N3", "got 1.5e+300"}, options_of("optimize"));
}

// NDV = 10^4 ran for minutes: its (NDV+2) x (N3+1) array A alone is 1.6 GB.
TEST_F(BadInput, TenThousandDesignVariablesAreRefusedByBytes) {
  json p = json::parse(problem(), nullptr, true, true);
  p["variables"] = json::array();
  for (int i = 0; i < 10000; ++i) p["variables"].push_back({{"name", "v" + std::to_string(i)}, {"initial", 1.0}});
  p["objective"] = {{"expression", "v0^2"}};
  p.erase("constraints");
  p["options"] = {{"IPRINT", 0}};
  expect_rejected("conmin", write("p.json", p.dump()), {"NDV = 10000", "GB of memory", "--allow-large"});
}

// A 1000 x 40 plate mesh took 5.4 GB and 89 s, though within the element-count limit.
TEST_F(BadInput, LargePlateMeshIsRefusedByBandBytes) {
  const auto wide = write("wide.json", edited(edited(plate_case(), "\"span_elements\": 40", "\"span_elements\": 1000"),
                                              "\"chord_elements\": 4", "\"chord_elements\": 40"));
  expect_rejected("plate", wide, {"1000 x 40", "5.35 GB"});
}

// The coupled blade's mesh is analysis.elements x structure.chord_elements, each within range.
TEST_F(BadInput, LargeBladeMeshIsRefusedByBandBytes) {
  json c = coupled_json();
  c["analysis"]["elements"] = 10000;
  c["structure"] = {{"chord_elements", 16}};
  expect_rejected("analyze", write("c.json", c.dump()),
                  {"analysis.elements x structure.chord_elements", "10000 x 16", "9.11 GB", "limit 1.07 GB", "--allow-large"});
}

// Every subcommand that reads a coupled case takes --allow-large, and it lets the blade mesh
// through as it does the plate's: the estimate is printed and the run goes on to the next check
// (here the command-line override --rpm 0.5, below its range, so nothing large is allocated).
// Without the flag the same case is refused by the budget before the override is looked at.
TEST_F(BadInput, LargeBladeMeshRunsWithAllowLargeInEveryCaseSubcommand) {
  json c = coupled_json();
  c["analysis"]["elements"] = 10000;
  c["structure"] = {{"chord_elements", 16}};
  const auto file = write("c.json", c.dump());
  for (const std::string command : {"analyze", "sweep", "optimize", "reproduce", "study sensitivity"}) {
    SCOPED_TRACE(command);
    const std::string options = options_of(command) + " --rpm 0.5";
    expect_rejected(command, file, {"the band stiffness matrix would need 9.11 GB", "limit 1.07 GB", "--allow-large"},
                    options);
    expect_rejected(command, file,
                    {"--allow-large: the blade mesh of analysis.elements x structure.chord_elements = 10000 x 16",
                     "needs about 9.11 GB", "command-line override", "operating.rpm"},
                    options + " --allow-large");
  }
}

// /dev/zero as the section table was read for 2 GB before the complaint.
TEST_F(BadInput, DeviceAsTableIsRefusedWithoutReading) {
  json c = json::parse(bem_case());
  c["airfoil"]["table"] = "/dev/zero";
  const auto file = write("bem.json", c.dump());
  expect_rejected("bem", file, {"airfoil table '/dev/zero'", "not a regular file"}, "--no-plot");
}

// rpm 1e-150 wrote C_T = -nan with exit 0: the range is checked, and a NaN would be exit 3.
TEST_F(BadInput, TinyRpmIsOutOfRange) {
  const auto file = write("bem.json", edited(bem_case(), "777", "1e-150"));
  expect_rejected("bem", file, {"operating.rpm", "[1, 1e+06)", "1e-150"}, "--no-plot");
}

// The last duplicate won silently.
TEST_F(BadInput, DuplicateKeyIsAnError) {
  const auto file = write("c.json", edited(coupled_case(), "\"rpm\": 777", "\"rpm\": 777, \"rpm\": 2000"));
  expect_rejected("analyze", file, {"operating.rpm", "appears twice"});
  const auto plate = write("plate.json", edited(plate_case(), "\"boundary\"", "\"load\": {\"pressure\": 1}, \"boundary\""));
  expect_rejected("plate", plate, {"load", "appears twice"});
}

// The plate reader stopped after the first document.
TEST_F(BadInput, TrailingContentIsAnError) {
  expect_rejected("plate", write("plate.json", plate_case() + "\n{}\n"), {"not valid JSON", "expected end of input"});
  expect_rejected("plate", write("junk.json", plate_case() + " junk"), {"not valid JSON"});
}

// "x1\u0000+1" evaluated as x1: muparser reads up to the NUL.
TEST_F(BadInput, NulInsideAnExpressionIsAnError) {
  const auto file = write("p.json", edited(problem(), "\"-x1*x2*x3\"", "\"x1\\u0000+1\""));
  expect_rejected("conmin", file, {"objective.expression", "NUL"});
}

// muparser reads "x1, x1^2" as two expressions and returned the last.
TEST_F(BadInput, CommaSeparatedExpressionsAreAnError) {
  const auto file = write("p.json", edited(problem(), "\"-x1*x2*x3\"", "\"x1, x1^2\""));
  expect_rejected("conmin", file, {"objective.expression", "2 comma-separated expressions"});
}

// `--tables ,` ran no table at all.
TEST_F(BadInput, EmptyItemInACommaListIsAnError) {
  expect_option_rejected("reproduce --tables ,", {"--tables", "is empty"});
  expect_option_rejected("reproduce --variants proxy,,calibrated", {"--variants", "item 2", "is empty"});
}

// A folder as the case file was exit 1 in some subcommands and 2 in others: now one message.
TEST_F(BadInput, FolderAsCaseFileIsTheSameErrorEverywhere) {
  for (const char* command : {"plate", "bem", "analyze", "sweep", "optimize", "conmin"})
    expect_rejected(command, dir.path(), {"'" + dir.path().string() + "' is a folder, not a file"}, options_of(command));
}

// diameter 1e300 gave "non-positive Jacobian" without naming the field.
TEST_F(BadInput, HugeDiameterNamesTheField) {
  const auto file = write("bem.json", edited(bem_case(), "3.048", "1e300"));
  expect_rejected("bem", file, {"propeller.diameter (m)", "(0, 100]", "1e+300"}, "--no-plot");
  expect_rejected("analyze", write("c.json", edited(coupled_case(), "3.048", "1e300")), {"propeller.diameter"});
}

// A plate 1e300 long reported a non-positive Jacobian without naming the field.
TEST_F(BadInput, HugePlateLengthNamesTheField) {
  const auto file = write("plate.json", edited(plate_case(), "\"length\": 1.0", "\"length\": 1e300"));
  expect_rejected("plate", file, {"geometry.length must be in (0, 1000] (got 1e+300)"});
}

// A tiny E11 was blamed on nu12 (whose bound depends on E11/E22), with the number in 300 digits.
TEST_F(BadInput, TinyE11IsBlamedOnE11) {
  const auto file = write("plate.json", edited(plate_case(), "153e9", "1e-300"));
  expect_rejected("plate", file, {"material.E11 / material.E22", "[0.0001, 10000]"});
  const auto coupled = write("c.json", edited(coupled_case(), "153000000000.0", "1e-300"));
  expect_rejected("analyze", coupled, {"material.E11 / material.E22"});
}

// Huge numbers are echoed in a short form, never with hundreds of digits.
TEST_F(BadInput, HugeNumbersAreEchoedShort) {
  const auto r = legacy::run_propopt("analyze --values 1e300 --out " + legacy::quoted(dir / "out"));
  EXPECT_EQ(r.exit_code, kExitInput) << r.output;
  EXPECT_NE(r.output.find("1e+300"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("00000000000000000000"), std::string::npos) << r.output;
  const auto j = legacy::run_propopt("analyze --J 1e300 --out " + legacy::quoted(dir / "out"));
  EXPECT_EQ(j.exit_code, kExitInput) << j.output;
  EXPECT_NE(j.output.find("--J must be in (0, 5] (got 1e+300)"), std::string::npos) << j.output;
}

// A case's optimization.conmin N1..N5 beyond the budget run with `optimize --allow-large` as a
// problem file's do with `conmin --allow-large`: the estimate, then CONMIN's own check (N4 >= N3).
TEST_F(BadInput, ConminArrayDimensionOfACaseRunsWithAllowLarge) {
  json c = coupled_json();
  c["optimization"] = {{"conmin", {{"N3", 1e9}, {"N4", 5}}}};
  const auto file = write("c.json", c.dump());
  expect_rejected("optimize", file, {"optimization.conmin.N1..N5", "would need 48 GB", "limit 1.07 GB", "--allow-large"},
                  options_of("optimize"));
  expect_rejected("optimize", file, {"--allow-large: optimization.conmin.N1..N5", "needs about 48 GB", "N4 must be >="},
                  options_of("optimize") + " --allow-large");
}

// --allow-large lifts the memory budget: the estimate is printed and the run proceeds to the
// next check (here CONMIN's own: N4 must be >= N3, so nothing large is allocated).
TEST_F(BadInput, AllowLargePrintsTheEstimate) {
  const auto file = write("p.json", edited(problem(), "\"ITMAX\": 100", "\"ITMAX\": 100, \"N3\": 1e9, \"N4\": 5"));
  const auto r = legacy::run_propopt("conmin " + legacy::quoted(file) + " --allow-large --out " + legacy::quoted(dir / "out"));
  EXPECT_NE(r.output.find("--allow-large: CONMIN's work arrays"), std::string::npos) << r.output;
  EXPECT_NE(r.exit_code, 0) << r.output;
}

// ITMAX = ITRM = 1e9 kept a trace and history outside the budget (1.4 GB after 9.5 s):
// the records CONMIN's run keeps grow with the iterations, so ITMAX counts in the budget.
TEST_F(BadInput, HugeIterationLimitIsRefusedByTheBytesOfItsRecords) {
  const auto file = write("p.json", edited(problem(), "\"ITMAX\": 100", "\"ITMAX\": 1e9, \"ITRM\": 1e9"));
  expect_rejected("conmin", file, {"options.ITMAX = 1000000000 iterations", "trace, history and report", "limit 1.07 GB",
                                   "--allow-large"});
}

// 10000 x 4 blade elements passed the band-matrix check (756 MB) but took 1.78 GB and
// minutes of load basis: the coupled analysis holds two factored models and the mesh's data.
TEST_F(BadInput, LargeBladeIsRefusedByTheBytesOfTheWholeAnalysis) {
  json c = coupled_json();
  c["analysis"]["elements"] = 10000;
  expect_rejected("analyze", write("c.json", c.dump()),
                  {"10000 x 4", "the coupled analysis", "would need 1.77 GB", "limit 1.07 GB", "--allow-large"});
}

// A newline in --laminate passed the parser (whitespace) and broke the picture's script
// (exit 4, "invalid command"): bad input, named.
TEST_F(BadInput, ControlCharacterInTheLaminateOptionIsNamed) {
  const auto r = legacy::run_propopt("analyze --laminate \"$(printf '[0/90/\\n30]s')\" --out " + legacy::quoted(dir / "out"));
  EXPECT_EQ(r.exit_code, kExitInput) << r.output;
  EXPECT_NE(r.output.find("--laminate contains a control character"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[0/90/\\n30]s"), std::string::npos) << "the newline shown escaped: " << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// /proc/self/mem is a "regular file" whose read fails (EIO): that was an internal error.
TEST_F(BadInput, UnreadableSpecialFileIsAnInputError) {
  expect_rejected("analyze", "/proc/self/mem", {"case file '/proc/self/mem' cannot be read: Input/output error"});
}

// "16.8 MB, more than the limit of 16.8 MB": one byte over is shown in bytes.
TEST_F(BadInput, OneByteOverTheFileLimitShowsTwoDifferentSizes) {
  const auto file = dir / "big.json";
  std::ofstream(file) << "{}";
  fs::resize_file(file, (std::uintmax_t{16} << 20) + 1);  // sparse: nothing is written
  expect_rejected("analyze", file, {"has 16777217 bytes, more than the limit of 16777216 bytes"});
}

// A problem name with terminal escape sequences (a window title, a screen clear) was
// printed raw: every user string reaches the terminal with its control characters escaped.
TEST_F(BadInput, EscapeSequencesInAProblemNameAreNotSentToTheTerminal) {
  const auto file = write("p.json", edited(problem(), "\"name\": \"tp37\"", "\"name\": \"tp\\u001b]0;pwned\\u0007\\u001b[2J37\""));
  const auto r = legacy::run_propopt("conmin " + legacy::quoted(file) + " --out " + legacy::quoted(dir / "out"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find('\x1b'), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\x07'), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("propopt conmin: tp\\x1b]0;pwned\\x07\\x1b[2J37: "), std::string::npos) << r.output;
}

// --modes is a size too: 10000 modes of a 200 x 40 plate (within the mesh limits) ask
// the Lanczos iteration for 32.4 GB (its basis and projected matrix).
TEST_F(BadInput, ManyModesOfALargePlateAreRefusedByTheBytesOfTheirBasis) {
  const auto wide = write("wide.json", edited(edited(plate_case(), "\"span_elements\": 40", "\"span_elements\": 200"),
                                              "\"chord_elements\": 4", "\"chord_elements\": 40"));
  expect_rejected("plate", wide, {"--modes 10000 of the 200 x 40 mesh: the Lanczos basis", "would need 32.4 GB", "--allow-large"},
                  "--modes 10000");
}

}  // namespace
