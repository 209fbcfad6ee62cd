// A problem file or an --out path is data, never code: `propopt conmin P --plot` with a command
// planted in the problem's name or in the output folder's name draws its pictures and runs
// nothing. The payloads are those of the audit that once ran them through gnuplot: a backquoted
// command, a closing double quote followed by system(), a newline followed by gnuplot's shell
// escape `!`, a single quote closing the string early.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace fs = std::filesystem;

namespace {

// Each payload touches `canary` (an absolute path) if anything runs it.
std::vector<std::string> payloads(const fs::path& canary) {
  const std::string c = canary.string();
  return {"x `touch " + c + "`", "x\"; system(\"touch " + c + "\"); \"", "x\n!touch " + c + "\n",
          "x'; system('touch " + c + "'); '", "x\\\" . system(\"touch " + c + "\") . \"\\"};
}

// HS21 (Hock & Schittkowski problem 21), two variables and one constraint: both pictures are drawn.
nlohmann::json hs21(const std::string& name) {
  return {{"name", name},
          {"variables", {{{"name", "x1"}, {"initial", -1.0}, {"lower", 2.0}, {"upper", 50.0}},
                         {{"name", "x2"}, {"initial", -1.0}, {"lower", -50.0}, {"upper", 50.0}}}},
          {"objective", {{"expression", "0.01*x1^2 + x2^2 - 100"}}},
          {"constraints", {{{"expression", "1 - x1 + 0.1*x2"}}}}};
}

bool gnuplot_installed() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

void expect_pictures(const fs::path& out) {
  EXPECT_TRUE(fs::exists(out / "path.png")) << out;
  EXPECT_TRUE(fs::exists(out / "convergence.png")) << out;
}

}  // namespace

TEST(HostileStrings, ACommandInTheProblemNameDoesNotRunAndThePicturesDraw) {
  if (!gnuplot_installed()) GTEST_SKIP() << "gnuplot not installed: no picture is drawn, so no script runs";
  const legacy::TempDir dir("propopt_hostile_name");
  const fs::path canary = dir / "canary";
  int k = 0;
  for (const auto& name : payloads(canary)) {
    SCOPED_TRACE(name);
    const fs::path problem = dir / ("p" + std::to_string(k) + ".json"), out = dir / ("o" + std::to_string(k++));
    std::ofstream(problem) << hs21(name).dump(2);
    const auto r = legacy::run_propopt("conmin " + legacy::quoted(problem) + " --plot --out " + legacy::quoted(out));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_FALSE(fs::exists(canary));
    expect_pictures(out);
  }
}

// A newline in --out once split the plot driver's `cd '...'` line, and gnuplot ran the next line.
TEST(HostileStrings, ACommandInTheOutputFolderDoesNotRunAndThePicturesDraw) {
  if (!gnuplot_installed()) GTEST_SKIP() << "gnuplot not installed: no picture is drawn, so no script runs";
  const legacy::TempDir dir("propopt_hostile_out");
  const fs::path problem = dir / "hs21.json";
  std::ofstream(problem) << hs21("HS21").dump(2);
  int k = 0;
  for (const std::string& tail : {std::string("o\n!touch canary\n"), std::string("o`touch canary`'\""),
                                  std::string("o'\n!touch canary\n'")}) {
    SCOPED_TRACE(tail);
    const fs::path out = dir / ("run" + std::to_string(k++)) / tail;
    const auto r = legacy::run_propopt("conmin " + legacy::quoted(problem) + " --plot --out " + legacy::quoted(out));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    for (const fs::path& d : {dir.path(), out, out.parent_path(), fs::current_path()})
      EXPECT_FALSE(fs::exists(d / "canary")) << d;
    expect_pictures(out);
  }
}
