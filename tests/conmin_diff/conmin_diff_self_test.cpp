// conmin_diff's property: every file compared with itself is the same (every printout and trace
// under reference/ and tests/conmin/extra-legacy/, the fuzz seed corpus and its regressions,
// with and without the driver's lines and the verdict); and every line of the legacy printouts
// is one CONMIN writes (none is taken for a driver's line).
#include <conmin_diff/conmin_diff.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> files_under(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(e.path());
  return out;
}

bool is_input(const std::string& text) {
  try {
    (void)conmin_diff::detect_kind(text, "A");
    return true;
  } catch (const conmin_diff::InputError&) {
    return false;
  }
}

/// Expects `text` compared with itself to be the same, with the driver's lines and the verdict
/// compared and left out.
void expect_same_as_itself(const std::string& text, const std::string& name) {
  for (const bool flags : {false, true}) {
    try {
      const auto c = conmin_diff::compare(text, text, {}, {flags, flags});
      EXPECT_TRUE(c.same()) << name << "\n" << conmin_diff::describe(c);
      EXPECT_TRUE(c.truncated.empty()) << name << ": " << c.truncated;
    } catch (const conmin_diff::InputError& e) {
      // A malformed trace row is bad input on both sides alike: exit 2, never "differ".
      SUCCEED() << name << ": " << e.what();
    }
  }
}

const fs::path kSource = PROPOPT_SOURCE_DIR;

TEST(ConminDiffSelf, EveryReferencePrintoutAndTraceIsTheSameAsItself) {
  std::size_t printouts = 0, traces = 0;
  for (const auto& dir : {kSource / "reference", kSource / "tests/conmin/extra-legacy"})
    for (const auto& path : files_under(dir)) {
      const std::string text = read(path);
      if (!is_input(text)) continue;
      (conmin_diff::detect_kind(text, "A") == conmin_diff::InputKind::trace ? traces : printouts)++;
      expect_same_as_itself(text, path.string());
    }
  // reference/conmin-legacy: 34 printouts at IPRINT 1, 2 and 5 and 28 traces; extra-legacy adds
  // the traces of its generated problems.
  EXPECT_GE(printouts, 34u);
  EXPECT_GE(traces, 28u);
}

TEST(ConminDiffSelf, EveryFuzzSeedAndRegressionIsTheSameAsItself) {
  // The conmin_diff seed corpus (tests/fuzz/seed_corpora.cmake, written at build time) holds
  // "A --8<-- B" pairs of printout excerpts and trace heads: each half against itself.
  const std::string separator = "\n--8<--\n";
  std::size_t seeds = 0;
  for (const auto& dir : {fs::path(CONMIN_DIFF_CORPUS), kSource / "tests/fuzz/regressions/conmin_diff"})
    for (const auto& path : files_under(dir)) {
      const std::string text = read(path);
      const auto cut = text.find(separator);
      expect_same_as_itself(text.substr(0, cut), path.string() + " (A)");
      if (cut != std::string::npos)
        expect_same_as_itself(text.substr(cut + separator.size()), path.string() + " (B)");
      ++seeds;
    }
  EXPECT_GE(seeds, 70u);  // 76 seeds and 2 regressions when this test was written
}

TEST(ConminDiffSelf, EveryLineOfTheLegacyPrintoutsIsCONMINs) {
  // The catalogue of CONMIN's line layouts (tools/conmin_diff/src/printout_lines.cpp) knows every
  // line of the legacy printouts (IPRINT 1, 2 and 5, constrained and unconstrained, with and
  // without bounds and scaling): none of them is taken for the driver's.
  std::size_t printouts = 0;
  for (const auto& path : files_under(kSource / "reference/conmin-legacy")) {
    if (path.filename().string().rfind("legacy-output", 0) != 0) continue;
    const std::string text = read(path);
    const auto c = conmin_diff::compare(text, text, conmin_diff::Tolerance{});
    EXPECT_EQ(c.driver_a.count, 0u) << path << ": first at line " << c.driver_a.first_line;
    ++printouts;
  }
  EXPECT_EQ(printouts, 34u);
}

}  // namespace
